#include "ndrl/train/fitted_models.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "ndrl/core/config.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/normalizer.hpp"
#include "ndrl/train/early_stopper.hpp"
#include "ndrl/train/elbo.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::train {

void DataConfig::validate(const std::string& prefix) const {
  require(window >= 2, join_field(prefix, "window"), window, "must be >= 2 states");
  require(train_windows >= 1, join_field(prefix, "train_windows"), train_windows, "must be >= 1");
  require(val_windows >= 1, join_field(prefix, "val_windows"), val_windows, "must be >= 1");
  require(gan_windows >= 1, join_field(prefix, "gan_windows"), gan_windows, "must be >= 1");
  require(warmup_train_steps >= window, join_field(prefix, "warmup_train_steps"), warmup_train_steps,
          "must be >= data.window");
  require(warmup_val_steps >= window, join_field(prefix, "warmup_val_steps"), warmup_val_steps, "must be >= data.window");
}

void OptimConfig::validate(const std::string& prefix) const {
  require(lr > 0, join_field(prefix, "lr"), lr, "must be > 0");
  require(weight_decay >= 0, join_field(prefix, "weight_decay"), weight_decay, "must be >= 0");
}

void FitModelConfig::validate() const {
  require(max_updates >= 0, "max_updates", max_updates, "must be >= 0 (0: the paper's budget)");
  data.validate("data");
  ode.validate("ode");
  ode_optim.validate("ode_optim");
  ode_fit.validate("ode_fit");
  sde.validate("sde");
  critic.validate("critic");
  wgan.validate("wgan");
  lode.validate("lode");
  lsde.validate("lsde");
  ens.validate("ens");
  ens_fit.validate("ens_fit");
}

namespace {

// envs-and-cartpole.md §4-5: the CartPole sizes and schedules.
FitModelConfig cartpole_defaults() {
  FitModelConfig c;
  c.protocol = FitProtocol::cartpole;
  c.data.window = 20;
  c.ode.width = 100;
  c.ode.n_hidden = 4;
  c.ode_optim = {8e-4, 0.0};
  c.ode_fit.batch = 256;
  c.ode_fit.max_epochs = 500;
  c.ode_fit.val_every = 50;
  c.ode_fit.early_stopping = false;
  c.sde.width = 32;
  c.sde.n_hidden = 2;
  c.sde.activation = nn::Activation::leaky_relu;
  c.sde.clip = false;
  c.critic.hidden.assign(5, 100);
  c.critic.activation = nn::Activation::leaky_relu;
  c.critic.layer_norm = false;
  c.critic.tanh_output = true;
  c.critic.include_actions = true;
  c.wgan.iterations = 8000;
  c.wgan.batch = 256;
  c.wgan.critic_lr = 8e-5;
  c.ens_fit.batch = 256;
  c.data.ensemble_transitions = 512000;
  return c;
}

// mujoco-pipeline.md §2-3, first round (outer epoch 0).
FitModelConfig mujoco_defaults() {
  FitModelConfig c;
  c.protocol = FitProtocol::mujoco;
  c.data.window = 10;
  c.ode_optim = {1e-3, 1e-3};
  c.ode_fit.batch = 128;
  c.ode_fit.max_epochs = 500;
  c.ens_fit.batch = 128;
  c.data.ensemble_transitions = 5000;
  return c;
}

struct Data {
  WindowSet train, val, gan;  // raw
  nn::Standardizer standardizer;
};

Data collect_cartpole(envs::Env& env, const FitModelConfig& c, Rng& rng) {
  Data d;
  const int T = c.data.window;
  d.train = collect_random_windows(env, c.data.train_windows, T, rng);
  d.val = collect_random_windows(env, c.data.val_windows, T, rng);
  if (trained_as_gan(c.model)) d.gan = collect_random_windows(env, c.data.gan_windows, T, rng);
  d.standardizer = window_standardizer(d.train);
  return d;
}

Data collect_mujoco(envs::Env& env, const FitModelConfig& c, Rng& rng) {
  const auto& spec = env.spec();
  const int T = c.data.window;
  const int capacity = c.data.warmup_train_steps + c.data.warmup_val_steps;
  WindowBuffer train_buf(capacity, T, spec.obs_dim, spec.act_dim), val_buf(capacity, T, spec.obs_dim, spec.act_dim);
  nn::RunningNormalizer stats(spec.obs_dim);
  warm_up(env, c.data.warmup_train_steps, 0.0, T, stats, train_buf, val_buf, rng);
  warm_up(env, c.data.warmup_val_steps, 1.0, T, stats, train_buf, val_buf, rng);
  if (train_buf.size() == 0 || val_buf.size() == 0)
    throw BadInput("the warm-up gave " + std::to_string(train_buf.size()) + " train and " +
                   std::to_string(val_buf.size()) + " validation windows; raise data.warmup_*_steps");
  Data d;
  d.train = train_buf.all();
  d.val = val_buf.all();
  d.standardizer = stats.snapshot(spec.act_dim);
  return d;
}

int capped(int budget, int max_updates) { return max_updates > 0 ? std::min(budget, max_updates) : budget; }


}  // namespace

FitModelConfig fit_model_defaults(const std::string& env_name, const YAML::Node& env_options) {
  const auto env = envs::make_env(env_name, env_options, 0);
  FitModelConfig config = env->spec().family == envs::Family::cartpole ? cartpole_defaults() : mujoco_defaults();
  config.env = env_name;
  return config;
}

FittedModels::FittedModels(const FitModelConfig& config, const envs::EnvSpec& spec) : config_(config), spec_(spec) {
  config_.validate();
  const FitModelConfig& c = config_;
  auto init_gen = nn::make_generator(Rng::derive(c.seed, "fit.init").next_u64());
  const dynamics::ModelDims dims{spec.obs_dim, spec.act_dim, spec.dt_s};
  const auto ode_options = torch::optim::AdamOptions(c.ode_optim.lr).weight_decay(c.ode_optim.weight_decay);
  const auto betas = std::make_tuple(c.wgan.beta1, c.wgan.beta2);
  std::vector<at::Tensor> generator_params;
  if (c.model == ModelKind::ode || c.model == ModelKind::sde) {
    ode = std::make_shared<dynamics::NeuralOde>(dims, c.ode);
    nn::init_default(*ode, init_gen);
    ode_opt_ = std::make_unique<torch::optim::Adam>(ode->parameters(), ode_options);
    top = ode;
    if (c.model == ModelKind::sde) {
      sde = std::make_shared<dynamics::NeuralSde>(ode, c.sde);
      sde->init_generator(init_gen);  // the drift is initialised above
      generator_params = sde->generator_parameters();
      top = sde;
    }
  } else if (c.model == ModelKind::lode || c.model == ModelKind::lsde) {
    lode = std::make_shared<dynamics::LatentOde>(dims, c.lode);
    nn::init_default(*lode, init_gen);
    ode_opt_ = std::make_unique<torch::optim::Adam>(lode->parameters(), ode_options);
    top = lode;
    if (c.model == ModelKind::lsde) {
      lsde = std::make_shared<dynamics::LatentSde>(lode, c.lsde);
      lsde->init_generator(init_gen);
      generator_params = lsde->generator_parameters();
      top = lsde;
    }
  } else {
    ens = std::make_shared<dynamics::GaussianEnsemble>(dims, c.ens, init_gen);
    auto fit_config = c.ens_fit;
    if (c.max_updates > 0) {  // --steps caps the updates: epochs of ceil(n_train / batch) batches
      const double n_train = c.data.ensemble_transitions * (1 - c.ens_fit.holdout_ratio);
      const int per_epoch = std::max(1, static_cast<int>(std::ceil(n_train / c.ens_fit.batch)));
      fit_config.max_epochs = std::max(1, c.max_updates / per_epoch);
    }
    ens_trainer_ = std::make_unique<EnsembleTrainer>(*ens, fit_config);
    checkpoint_.add("ensemble_optimizer", ens_trainer_->optimizer());
    top = ens;
  }
  if (ode_opt_) checkpoint_.add("ode_optimizer", *ode_opt_);
  if (!generator_params.empty()) {
    critic_ = std::make_unique<dynamics::WganCritic>(spec.obs_dim, spec.act_dim, c.data.window, c.critic);
    nn::init_default(**critic_, init_gen);
    g_opt_ = std::make_unique<torch::optim::Adam>(generator_params, torch::optim::AdamOptions(c.wgan.generator_lr).betas(betas));
    d_opt_ = std::make_unique<torch::optim::Adam>((*critic_)->parameters(),
                                                  torch::optim::AdamOptions(c.wgan.critic_lr).betas(betas));
    checkpoint_.add("critic", **critic_);
    checkpoint_.add("generator_optimizer", *g_opt_);
    checkpoint_.add("critic_optimizer", *d_opt_);
  }
  checkpoint_.add("model", *top);
}

std::vector<std::shared_ptr<dynamics::TransitionModel>> FittedModels::parts() const {
  std::vector<std::shared_ptr<dynamics::TransitionModel>> out{top};
  for (const std::shared_ptr<dynamics::TransitionModel>& m :
       std::initializer_list<std::shared_ptr<dynamics::TransitionModel>>{ode, sde, lode, lsde, ens})
    if (m && m != top) out.push_back(m);
  return out;
}

void FittedModels::throw_missing_part() const {
  throw Error(ExitCode::failure, std::string("fitted models: a fit of model ") + enum_name(config_.model) +
                                     " holds no model of the class asked for");
}

FittedModels::~FittedModels() = default;

void FittedModels::fit(envs::Env& env, MetricsLog& metrics, const std::filesystem::path& resume_file) {
  const FitModelConfig& c = config_;
  auto log = logger();
  Rng data_rng = Rng::derive(c.seed, "fit.data");
  auto train_gen = nn::make_generator(Rng::derive(c.seed, "fit.train").next_u64());
  std::unique_ptr<FitResume> resume;
  if (!resume_file.empty()) {
    resume = std::make_unique<FitResume>(resume_file, checkpoint_);
    if (std::filesystem::exists(resume_file)) log->info("continuing the fit saved in {}", resume_file.string());
  }

  if (ens) {  // MBPO-style: transitions from one continuous random-policy sampler
    // The env is reseeded from the config: an experiment that fitted other models on the same
    // env object first, or loaded them from a checkpoint, gets the same ensemble data either way.
    env.reset(Rng::derive(c.seed, "fit.ens.env").next_u64());
    const auto t = collect_random_transitions(env, c.data.ensemble_transitions, data_rng);
    const auto data = dynamics::make_ensemble_data(t.obs, t.actions, t.rewards, t.next_obs);
    const auto report = ens_trainer_->fit(data, train_gen, &metrics, "ensemble", 0, resume.get());
    log->info("ensemble: {} transitions, {} epochs, {} updates, train loss {:.5g}", data.size(), report.epochs,
              report.updates, report.last_train_loss);
    return;
  }

  const Data data = c.protocol == FitProtocol::cartpole ? collect_cartpole(env, c, data_rng) : collect_mujoco(env, c, data_rng);
  log->info("data: {} train, {} validation windows of {} states", data.train.size(), data.val.size(), c.data.window);
  train_round(data.train, data.val, data.gan, data.standardizer, 0, metrics, train_gen, resume.get());
}

void FittedModels::train_round(const WindowSet& train_raw, const WindowSet& val_raw,
                               const WindowSet& gan_raw, const nn::Standardizer& stats, int epoch,
                               MetricsLog& metrics, at::Generator& gen, FitResume* resume) {
  const FitModelConfig& c = config_;
  auto log = logger();
  require(!ens, "model", "ens", "trains through EnsembleTrainer, not in window rounds");
  top->set_standardizer(stats);
  if (ode) ode->set_standardizer(stats);
  if (lode) lode->set_standardizer(stats);
  const auto train_w = to_model(train_raw, stats);
  const auto val_w = to_model(val_raw, stats);

  FitConfig fit = c.ode_fit;
  if (c.max_updates > 0) fit.max_updates = fit.max_updates > 0 ? std::min(fit.max_updates, c.max_updates) : c.max_updates;
  const int patience = fit.early_stopping ? ode_patience(epoch) : 1;
  torch::nn::Module& drift = ode ? static_cast<torch::nn::Module&>(*ode) : static_cast<torch::nn::Module&>(*lode);
  const LossFn loss = ode ? rollout_mse_loss(*ode) : elbo_loss(*lode, gen);
  const auto report = fit_windows(drift, *ode_opt_, loss, train_w, val_w, fit, patience, gen, &metrics,
                                         ode ? "ode" : "lode", model_epochs_, resume);
  model_epochs_ += report.epochs;
  log->info("{}: {} model epochs, {} updates, stop: {}, train {:.6g}, validation {:.6g}", ode ? "ode" : "lode",
            report.epochs, report.updates, report.stop_reason, report.last_train, report.last_val);
  if (!sde && !lsde) return;

  const WindowSet gan_w = gan_raw.size() > 0 ? to_model(gan_raw, stats) : train_w;
  for (auto& p : drift.parameters()) p.requires_grad_(false);  // the drift is frozen for the GAN
  fit_gan(*top, train_w, gan_w, epoch == 0 ? c.wgan.iterations : c.wgan.later_iterations, metrics, gen);
  for (auto& p : drift.parameters()) p.requires_grad_(true);
}

void FittedModels::fit_gan(dynamics::TransitionModel& model, const WindowSet& train_w,
                           const WindowSet& gan_w, int iterations_budget, MetricsLog& metrics, at::Generator& gen) {
  const FitModelConfig& c = config_;
  const bool clip = sde ? c.sde.clip : c.lsde.clip;
  if (clip) {  // the per-feature range of the normalised training observations
    const auto flat = train_w.obs.reshape({-1, spec_.obs_dim});
    const auto low = std::get<0>(flat.min(0)), high = std::get<0>(flat.max(0));
    if (sde) sde->set_clip_bounds(low, high);
    if (lsde) lsde->set_clip_bounds(low, high);
  }
  // CartPole: an endlessly reshuffled pass over a separate GAN dataset; MuJoCo: a random
  // batch without replacement from the training windows.
  const BatchSource source =
      c.protocol == FitProtocol::mujoco ? random_batches(gan_w, gen) : reshuffled_batches(gan_w, gen);
  const int iterations = capped(iterations_budget, c.max_updates);
  const auto gan =
      train_wgan(model, *critic_, *g_opt_, *d_opt_, source, iterations, c.wgan, gen, &metrics, "gan", gan_iterations_);
  gan_iterations_ += gan.iterations;
  logger()->info("gan: {} iterations, critic {:.5g}, generator {:.5g}, gp {:.4g}, W {:.5g}", gan.iterations,
                 gan.critic_loss, gan.generator_loss, gan.gradient_penalty, gan.w_distance);
}

void fit_or_load(FittedModels& models, envs::Env& env, const nn::ResumeDir& steps, const std::string& step,
                 MetricsLog& metrics, const std::filesystem::path& metrics_file, bool another_run) {
  const auto file = steps.file(step);
  if (steps.done(step)) {
    steps.restore(step, models.checkpoint(), another_run ? nullptr : &metrics, metrics_file);
    logger()->info("reusing the trained models in {}", file.string());
    return;
  }
  if (another_run) throw BadInput("trained models '" + file.string() + "' do not exist");
  const Activity fitting("fitting " + file.filename().string());
  const auto partial = file.string() + ".partial";
  models.fit(env, metrics, partial);
  steps.save(step, models.checkpoint(), metrics, metrics_file);
  std::filesystem::remove(partial);
}

}  // namespace ndrl::train
