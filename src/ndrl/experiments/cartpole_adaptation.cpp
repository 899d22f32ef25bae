#include "ndrl/experiments/cartpole_adaptation.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ndrl/agents/batch_evaluation.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/dynamics/critic.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::experiments {

using agents::BatchPolicy;
using agents::TransitionFn;

void TargetDataConfig::validate(const std::string& prefix) const {
  require(windows >= 1, join_field(prefix, "windows"), windows, "must be >= 1");
  require(window >= 2, join_field(prefix, "window"), window, "must be >= 2 states");
  require(val_windows >= 1, join_field(prefix, "val_windows"), val_windows, "must be >= 1");
  require(ensemble_transitions >= 10, join_field(prefix, "ensemble_transitions"), ensemble_transitions, "must be >= 10");
}

void DataEfficiencyConfig::validate(const std::string& prefix) const {
  require(pole_length > 0, join_field(prefix, "pole_length"), pole_length, "must be > 0");
  require(large_windows >= 1, join_field(prefix, "large_windows"), large_windows, "must be >= 1");
}

namespace {
bool has(const std::vector<AdaptPolicy>& v, AdaptPolicy x) { return std::find(v.begin(), v.end(), x) != v.end(); }
}  // namespace

void CartpoleAdaptationConfig::validate() const {
  fit.validate();
  const bool needs_sde = has(policies, AdaptPolicy::sde);
  if (needs_sde)
    require(fit.model == train::ModelKind::sde, "model", enum_name(fit.model), "must be sde when policies include sde");
  else
    require(fit.model == train::ModelKind::ode || fit.model == train::ModelKind::sde, "model", enum_name(fit.model),
            "must be ode, or sde (the N-ODE with an N-SDE, as a stochastic run's sources are saved)");
  const auto target = envs::make_env(target_env, target_env_options, 0);
  require(target->spec().family == envs::Family::cartpole, "target_env", target_env, "must be a CartPole env with a pole_length");
  require(!pole_lengths.empty(), "pole_lengths", "[]", "must name at least one pole length");
  for (double L : pole_lengths) require(L > 0 && L <= 10, "pole_lengths", L, "must be in (0, 10]");
  require(!policies.empty(), "policies", "[]", "must name at least one of source, ode, sde, ens, scratch");
  sac.validate("sac");
  source_loop.validate("source_loop");
  require(scratch_transitions > sac.batch, "scratch_transitions", scratch_transitions, "must exceed sac.batch");
  target_data.validate("target_data");
  remap.validate("remap", target->spec().obs_dim);
  remap_optim.validate("remap_optim");
  remap_fit.validate("remap_fit");
  remap_wgan.validate("remap_wgan");
  ens_adapt_fit.validate("ens_adapt_fit");
  require(target_data.ensemble_transitions * ens_adapt_fit.holdout_ratio >= 1, "target_data.ensemble_transitions",
          target_data.ensemble_transitions, "leaves no holdout row at ens_adapt_fit.holdout_ratio");
  inverse.validate("inverse");
  require(eval_episodes >= 1, "eval_episodes", eval_episodes, "must be >= 1");
  data_efficiency.validate("data_efficiency");
}

namespace {

std::vector<double> pole_length_grid(double first, double last) {
  std::vector<double> out;
  for (int i = 0; first + 0.2 * i <= last + 1e-9; ++i) out.push_back(std::round((first + 0.2 * i) * 10.0) / 10.0);
  return out;
}

std::string length_tag(double L) {
  std::ostringstream s;
  s << std::setprecision(6) << L;
  return s.str();
}


// Raw (obs, action) -> raw next obs through a state-space model's deterministic step.
TransitionFn deterministic_step(std::shared_ptr<dynamics::NeuralOde> model) {
  return [model](const at::Tensor& obs, const at::Tensor& action) {
    const auto st = model->standardizer();
    return st.obs_from_model(model->next(st.obs_to_model(obs), st.act_to_model(action)));
  };
}

// WGAN-GP iterations between the SDE-drift remap's logged training rollout errors.
constexpr int kDriftTraceEvery = 200;

void freeze(torch::nn::Module& m) {
  for (auto& p : m.parameters()) p.requires_grad_(false);
}

// What every cell of one run shares: the source env's models and policy.
struct Sources {
  std::unique_ptr<train::FittedModels> models;    // ode, and the sde on it when needed
  std::unique_ptr<train::FittedModels> ensemble;  // when ens is among the policies
  std::unique_ptr<agents::Sac> policy;
};

// The target env's windows at one pole length: train (the 2k transitions), validation, and the
// target model's statistics.
struct TargetData {
  train::WindowSet train, val;  // raw
  nn::Standardizer stats;
};

class Adaptation {
 public:
  Adaptation(const CartpoleAdaptationConfig& c, Sources& sources, const envs::EnvSpec& spec)
      : c_(c), sources_(sources), spec_(spec), dims_{spec.obs_dim, spec.act_dim, spec.dt_s} {}

  YAML::Node target_options(double L) const {
    YAML::Node n = c_.target_env_options && c_.target_env_options.IsMap() ? YAML::Clone(c_.target_env_options) : YAML::Node();
    n["pole_length"] = L;
    return n;
  }
  std::unique_ptr<envs::Env> target_env(double L, std::uint64_t seed) const {
    return envs::make_env(c_.target_env, target_options(L), seed);
  }

  TargetData target_data(double L) const {
    const std::string tag = "L=" + length_tag(L) + "/data";
    auto env = target_env(L, Rng::derive_seed(c_.fit.seed, tag + "/env"));
    Rng rng = Rng::derive(c_.fit.seed, tag);
    TargetData d;
    d.train = train::collect_random_windows(*env, c_.target_data.windows, c_.target_data.window, rng);
    d.val = train::collect_random_windows(*env, c_.target_data.val_windows, c_.target_data.window, rng);
    d.stats = c_.target_stats == TargetStats::target ? train::window_standardizer(d.train) : sources_.models->get<dynamics::NeuralOde>()->standardizer();
    return d;
  }

  // The source drift under a new remap, in the target statistics (spec §9.2).
  std::shared_ptr<dynamics::NeuralOde> augmented_ode(const TargetData& d, at::Generator& gen,
                                                     std::vector<at::Tensor>& remap_params) const {
    const auto& source = *sources_.models->get<dynamics::NeuralOde>();
    auto m = std::make_shared<dynamics::NeuralOde>(dims_, source.config());
    nn::copy_state(*m, source);
    m->set_standardizer(d.stats);
    remap_params = m->add_remap(c_.remap, gen);
    return m;
  }

  // ODE: the remap trained by the multi-step rollout MSE on the target windows.
  std::shared_ptr<dynamics::NeuralOde> fit_augmented_ode(const TargetData& d, const std::string& cell,
                                                         MetricsLog& metrics, int* updates = nullptr) const {
    auto gen = nn::make_generator(Rng::derive_seed(c_.fit.seed, cell + "/train"));
    std::vector<at::Tensor> params;
    auto m = augmented_ode(d, gen, params);
    torch::optim::Adam opt(params, torch::optim::AdamOptions(c_.remap_optim.lr).weight_decay(c_.remap_optim.weight_decay));
    const auto report = train::fit_windows(*m, opt, train::rollout_mse_loss(*m), train::to_model(d.train, d.stats),
                                           train::to_model(d.val, d.stats), capped(c_.remap_fit), 1, gen, &metrics,
                                           cell + "/remap");
    logger()->info("{}: remap {} updates, train {:.5g}, validation {:.5g}", cell, report.updates, report.last_train,
                   report.last_val);
    if (updates) *updates = report.updates;
    freeze(*m);
    return m;
  }

  // SDE: the same remap structure under the frozen source diffusion, trained by WGAN-GP against
  // a fresh critic; only the adapted drift is used afterwards.
  std::shared_ptr<dynamics::NeuralOde> fit_augmented_sde_drift(const TargetData& d, const std::string& cell,
                                                               MetricsLog& metrics) const {
    auto gen = nn::make_generator(Rng::derive_seed(c_.fit.seed, cell + "/train"));
    std::vector<at::Tensor> params;
    auto m = augmented_ode(d, gen, params);
    const auto& source_sde = *sources_.models->get<dynamics::NeuralSde>();
    auto sde = std::make_shared<dynamics::NeuralSde>(m, source_sde.config());
    // The source diffusion and drift field (the remap has no source counterpart); the copy also
    // brings the source statistics into both modules, so the target ones are set again after it.
    nn::copy_state(*sde, source_sde);
    sde->set_standardizer(d.stats);
    m->set_standardizer(d.stats);
    freeze(*sde);
    for (auto& p : params) p.requires_grad_(true);
    dynamics::WganCritic critic(spec_.obs_dim, spec_.act_dim, c_.target_data.window, c_.fit.critic);
    nn::init_default(*critic, gen);
    const auto betas = std::make_tuple(c_.remap_wgan.beta1, c_.remap_wgan.beta2);
    torch::optim::Adam g_opt(params, torch::optim::AdamOptions(c_.remap_wgan.generator_lr).betas(betas));
    torch::optim::Adam d_opt(critic->parameters(), torch::optim::AdamOptions(c_.remap_wgan.critic_lr).betas(betas));
    const int iterations = c_.fit.max_updates > 0 ? std::min(c_.remap_wgan.iterations, c_.fit.max_updates)
                                                  : c_.remap_wgan.iterations;
    // The adapted drift's rollout MSE on the training windows along the fit (no random draws,
    // so the WGAN's trajectory is unchanged): shows when an adversarial fit spoils the drift.
    const auto trace = [&](int done) {
      if (done % kDriftTraceEvery == 0 || done == iterations)
        metrics.add(done, cell + "/remap", "train_drift_rollout_mse", rollout_errors(*m, d.train).first);
    };
    const auto report = train::train_wgan(*sde, critic, g_opt, d_opt,
                                          train::reshuffled_batches(train::to_model(d.train, d.stats), gen), iterations,
                                          c_.remap_wgan, gen, &metrics, cell + "/gan", 0, 10, trace);
    freeze(*m);
    // The adapted drift alone on the target validation windows: the number the ODE remap's
    // "validation" reports, so a remap the adversarial fit has spoiled shows in the log.
    const auto [val_mse, val_mse_raw] = rollout_errors(*m, d.val);
    metrics.add(report.iterations, cell + "/remap", "drift_val_rollout_mse", val_mse);
    logger()->info("{}: remap {} WGAN-GP iterations, W {:.5g}, drift validation rollout MSE {:.5g} (raw units {:.5g})",
                   cell, report.iterations, report.w_distance, val_mse, val_mse_raw);
    return m;
  }

  // Ensemble: the source weights with only the output layer trained on the target transitions;
  // the scaler refit and the elites re-selected.
  std::shared_ptr<dynamics::GaussianEnsemble> fit_augmented_ensemble(double L, const std::string& cell,
                                                                     MetricsLog& metrics) const {
    const auto& source = *sources_.ensemble->get<dynamics::GaussianEnsemble>();
    auto gen = nn::make_generator(Rng::derive_seed(c_.fit.seed, cell + "/train"));
    auto m = std::make_shared<dynamics::GaussianEnsemble>(dims_, source.config(), gen);
    nn::copy_state(*m, source);
    m->freeze_except_output_layer();
    auto fit = c_.ens_adapt_fit;
    if (c_.fit.max_updates > 0 && fit.max_epochs == 0) fit.max_epochs = std::max(1, c_.fit.max_updates / 10);
    train::EnsembleTrainer trainer(*m, fit);
    auto env = target_env(L, Rng::derive_seed(c_.fit.seed, cell + "/data.env"));
    Rng rng = Rng::derive(c_.fit.seed, cell + "/data");
    const auto t = train::collect_random_transitions(*env, c_.target_data.ensemble_transitions, rng);
    const auto report = trainer.fit(dynamics::make_ensemble_data(t.obs, t.actions, t.rewards, t.next_obs), gen, &metrics,
                                    cell + "/ensemble");
    logger()->info("{}: ensemble output layers {} epochs on {} transitions", cell, report.epochs, report.n_train);
    freeze(*m);
    return m;
  }

  // Trains the inverse model in the target env at L and returns the adapted policy.
  BatchPolicy adapt(double L, const std::string& cell, const TransitionFn& source_model,
                    const TransitionFn& target_model, MetricsLog& metrics) const {
    agents::InverseDynamics inverse(spec_.obs_dim, spec_.act_dim, c_.inverse, Rng::derive_seed(c_.fit.seed, cell + "/inverse.init"));
    torch::optim::Adam opt(inverse->parameters(), torch::optim::AdamOptions(c_.inverse.lr));
    auto env = target_env(L, Rng::derive_seed(c_.fit.seed, cell + "/inverse.env"));
    Rng rng = Rng::derive(c_.fit.seed, cell + "/inverse");
    const BatchPolicy source_policy = agents::deterministic_policy(*sources_.policy);
    const auto report = agents::train_inverse_dynamics(inverse, opt, *env, source_policy, source_model, target_model, rng,
                                                       &metrics, cell + "/inverse");
    logger()->info("{}: inverse model {} env steps ({} episodes), {} updates, loss {:.5g}, actions at +-1 {:.1f}%", cell,
                   report.env_steps, report.episodes, report.updates, report.last_loss,
                   100 * report.saturated_action_fraction);
    return agents::adapted_policy(inverse, source_policy, source_model);
  }

  TransitionFn source_ode_step() const { return deterministic_step(sources_.models->get<dynamics::NeuralOde>()); }
  TransitionFn source_ensemble_step(const std::string& cell) const {
    auto model = sources_.ensemble->get<dynamics::GaussianEnsemble>();
    auto gen = nn::make_generator(Rng::derive_seed(c_.fit.seed, cell + "/source.elites"));
    return [model, gen](const at::Tensor& obs, const at::Tensor& action) mutable {
      return model->random_elite_mean(obs, action, gen).next_obs;
    };
  }

  // The SAC of the scratch baseline: trained in the target env on the target budget
  // (envs-and-cartpole.md §9.7; the first episode random).
  BatchPolicy scratch_policy(double L, const std::string& cell, MetricsLog& metrics,
                             std::unique_ptr<agents::Sac>& agent) const {
    agent = std::make_unique<agents::Sac>(agents::SacDims::from_env(spec_), c_.sac, Rng::derive_seed(c_.fit.seed, cell + "/sac.init"));
    agents::SacCartPoleLoopConfig loop;
    loop.n_episodes = std::numeric_limits<int>::max() - 1;
    loop.max_env_steps = c_.scratch_transitions;
    loop.random_episodes = 1;
    loop.monitor_every = 0;
    loop.final_eval_episodes = 0;
    loop.seed = Rng::derive_seed(c_.fit.seed, cell + "/sac.loop");
    auto env = target_env(L, Rng::derive_seed(c_.fit.seed, cell + "/sac.env"));
    MetricsLog m;
    const auto r = agents::train_sac_cartpole(*agent, *env, *env, loop, &m, cell + " scratch SAC");
    for (const auto& row : m.rows()) metrics.add(row.step, cell + "/" + row.phase, row.metric, row.value);
    logger()->info("{}: scratch SAC {} transitions, {} updates", cell, r.env_steps, r.updates);
    return agents::deterministic_policy(*agent);
  }

  agents::PolicyEvaluation evaluate(const BatchPolicy& policy, double L) const {
    const std::uint64_t base = Rng::derive_seed(c_.fit.seed, "L=" + length_tag(L) + "/eval");  // the same episodes for every policy
    return agents::evaluate_batched(
        policy, [&](int e) { return target_env(L, Rng::derive_seed(base, std::to_string(e))); }, c_.eval_episodes);
  }

  // One (pole length, policy) cell: its row of adaptation.csv.
  std::string run_cell(double L, AdaptPolicy policy, MetricsLog& metrics) const {
    const std::string cell = "L=" + length_tag(L) + "/" + enum_name(policy);
    BatchPolicy pi;
    std::unique_ptr<agents::Sac> scratch;
    if (policy == AdaptPolicy::source) {
      pi = agents::deterministic_policy(*sources_.policy);
    } else if (policy == AdaptPolicy::scratch) {
      pi = scratch_policy(L, cell, metrics, scratch);
    } else if (policy == AdaptPolicy::ens) {
      const auto target = fit_augmented_ensemble(L, cell, metrics);
      const TransitionFn target_step = [target](const at::Tensor& obs, const at::Tensor& action) {
        return target->mean_of_elites(obs, action).next_obs;
      };
      pi = adapt(L, cell, source_ensemble_step(cell), target_step, metrics);
    } else {
      const TargetData d = target_data(L);
      const auto target = policy == AdaptPolicy::ode ? fit_augmented_ode(d, cell, metrics) : fit_augmented_sde_drift(d, cell, metrics);
      pi = adapt(L, cell, source_ode_step(), deterministic_step(target), metrics);
    }
    const auto e = evaluate(pi, L);
    logger()->info("{}: return {:.1f} +- {:.1f} over {} episodes", cell, e.mean_return, e.std_return, e.returns.size());
    return csv_row(enum_name(c_.setting), length_tag(L), enum_name(policy), c_.fit.seed, e.mean_return, e.std_return, e.returns.size(),
                   e.mean_length);
  }

  // The rollout MSE of `model` on raw windows, in the model's coordinates and in raw units.
  static std::pair<double, double> rollout_errors(dynamics::NeuralOde& model, const train::WindowSet& raw) {
    torch::NoGradGuard no_grad;
    const auto st = model.standardizer();
    const auto m = train::to_model(raw, st);
    const auto pred = model.rollout(m.obs.select(1, 0), m.actions, raw.length(), c10::nullopt);  // [N, T, S]
    return {torch::mse_loss(pred, m.obs).item<double>(), torch::mse_loss(st.obs_from_model(pred), raw.obs).item<double>()};
  }

  // Spec §12 item 5 at one pole length: rows of data_efficiency.csv.
  std::string data_efficiency(MetricsLog& metrics) const {
    const double L = c_.data_efficiency.pole_length;
    const std::string tag = "L=" + length_tag(L);
    const TargetData d = target_data(L);
    std::string rows;
    auto row = [&](const std::string& model, const train::WindowSet& train_w, int updates, dynamics::NeuralOde& m) {
      const auto [model_mse, raw_mse] = rollout_errors(m, d.val);
      logger()->info("data efficiency {}: {} on {} transitions, validation rollout MSE {:.5g} (raw units {:.5g})", tag,
                     model, train_w.size() * train_w.length(), model_mse, raw_mse);
      rows += csv_row(length_tag(L), model, train_w.size(), train_w.size() * train_w.length(), updates, model_mse, raw_mse);
    };
    // The augmented model exactly as the ode cell at this length trains it (its losses are
    // that cell's, not logged twice).
    MetricsLog cell_metrics;
    int augmented_updates = 0;
    auto augmented = fit_augmented_ode(d, tag + "/ode", cell_metrics, &augmented_updates);
    row("augmented", d.train, augmented_updates, *augmented);
    // N-ODEs from scratch on the same 2k and on far more target data (the source protocol).
    auto scratch = [&](const std::string& name, const train::WindowSet& train_w, const train::FitConfig& fit) {
      auto gen = nn::make_generator(Rng::derive_seed(c_.fit.seed, tag + "/" + name));
      auto m = std::make_shared<dynamics::NeuralOde>(dims_, c_.fit.ode);
      nn::init_default(*m, gen);
      const auto stats = train::window_standardizer(train_w);
      m->set_standardizer(stats);
      torch::optim::Adam opt(m->parameters(),
                             torch::optim::AdamOptions(c_.fit.ode_optim.lr).weight_decay(c_.fit.ode_optim.weight_decay));
      const auto report = train::fit_windows(*m, opt, train::rollout_mse_loss(*m), train::to_model(train_w, stats),
                                             train::to_model(d.val, stats), capped(fit), 1, gen, &metrics, tag + "/" + name);
      row(name, train_w, report.updates, *m);
    };
    scratch("scratch-small", d.train, c_.remap_fit);
    auto env = target_env(L, Rng::derive_seed(c_.fit.seed, tag + "/large.env"));
    Rng rng = Rng::derive(c_.fit.seed, tag + "/large");
    scratch("scratch-large", train::collect_random_windows(*env, c_.data_efficiency.large_windows, c_.target_data.window, rng),
            c_.fit.ode_fit);
    return rows;
  }

 private:
  train::FitConfig capped(train::FitConfig f) const {
    f.early_stopping = false;
    if (c_.fit.max_updates > 0) f.max_updates = f.max_updates > 0 ? std::min(f.max_updates, c_.fit.max_updates) : c_.fit.max_updates;
    return f;
  }

  const CartpoleAdaptationConfig& c_;
  Sources& sources_;
  envs::EnvSpec spec_;
  dynamics::ModelDims dims_;
};

// The source models' kind (ode or sde) of the run directory named by sources_from, from its
// config.yaml; ode when there is none (or no run is reused).
train::ModelKind source_run_model(const std::string& sources_from) {
  if (sources_from.empty()) return train::ModelKind::ode;
  const auto file = std::filesystem::path(sources_from) / "config.yaml";
  if (!std::filesystem::is_regular_file(file)) return train::ModelKind::ode;
  YAML::Node config;
  try {
    config = load_yaml_file(file);
  } catch (const BadInput& e) {
    throw BadInput(std::string("sources_from: ") + e.what() + "; name a run directory that cartpole-adaptation wrote");
  }
  const bool sde = config.IsMap() && config["model"] && config["model"].IsScalar() &&
                   config["model"].Scalar() == enum_name(train::ModelKind::sde);
  return sde ? train::ModelKind::sde : train::ModelKind::ode;
}

// The keys read before the rest: the setting chooses the defaults, and a model the config names
// overrides the one the policies imply.
struct HeadKeys {
  AdaptSetting setting;
  std::string model;  // empty: not given

  template <class V>
  void fields(V& v) {
    v("setting", setting);
    v("model", model);
  }
};

}  // namespace

CartpoleAdaptationConfig resolve_cartpole_adaptation_config(const YAML::Node& yaml_in) {
  const YAML::Node yaml = expand_env_maps(yaml_in);
  CartpoleAdaptationConfig c;
  HeadKeys head{c.setting, ""};
  ConfigReader::read_some(yaml, "", head);
  c.setting = head.setting;
  const bool stochastic = c.setting == AdaptSetting::stochastic;
  const auto keys = read_env_keys(yaml, stochastic ? "stoch-cartpole-f10s2" : "det-cartpole");
  c.fit = train::fit_model_defaults(keys.env, keys.env_options);
  c.target_env = stochastic ? "stoch-cartpole-varlen" : "det-cartpole-varlen";
  c.pole_lengths = pole_length_grid(1.0, stochastic ? 3.8 : 3.2);
  using P = AdaptPolicy;
  c.policies = stochastic ? std::vector<P>{P::source, P::ode, P::sde, P::ens, P::scratch}
                          : std::vector<P>{P::source, P::ode, P::ens, P::scratch};
  // envs-and-cartpole.md §9.2: the remap's MSE fit (lr 8e-4, batch 256, 500 epochs, validation
  // logged every 50) and its WGAN-GP (8,000 iterations, G 8e-4, D 8e-5, batch 256).
  c.remap_fit.batch = 256;
  c.remap_fit.max_epochs = 500;
  c.remap_fit.val_every = 50;
  c.remap_fit.early_stopping = false;
  c.remap_wgan = c.fit.wgan;
  c.ens_adapt_fit = c.fit.ens_fit;
  ConfigReader::read(yaml, "", c);
  const bool needs_sde = has(c.policies, AdaptPolicy::sde);
  // Reused sources are loaded as they were saved: a stochastic run's source-models.pt holds the
  // N-ODE and the N-SDE, whichever policies this run evaluates.
  if (head.model.empty()) c.fit.model = needs_sde ? train::ModelKind::sde : source_run_model(c.sources_from);
  c.source_loop.seed = c.fit.seed;
  c.validate();
  return c;
}

void run_cartpole_adaptation(const CartpoleAdaptationConfig& c, const std::filesystem::path& out) {
  c.validate();
  const RunDir dir = RunDir::open(out, resolved_yaml_text(c), config_reresolver("cartpole-adaptation"));
  const Activity in_run(out.string());  // for the message of an interrupt
  log_to_file(dir.file("log.txt"));
  auto log = logger();
  log->info("cartpole-adaptation ({}) from {} to {} at {} pole lengths (seed {}) into {}", enum_name(c.setting), c.fit.env,
            c.target_env, c.pole_lengths.size(), c.fit.seed, out.string());
  auto env = envs::make_env(c.fit.env, c.fit.env_options, c.fit.seed);
  const auto& spec = env->spec();
  // The run's steps (nn/resume.hpp): the source models and policy (or another run's, reused),
  // then one step per cell.
  const nn::ResumeDir steps(dir.checkpoints());

  // The source models and policy, each checkpointed when done (or reused from sources_from).
  const bool reuse = !c.sources_from.empty();
  const nn::ResumeDir source_steps(reuse ? std::filesystem::path(c.sources_from) / "checkpoints" : dir.checkpoints());
  // Their metrics: each finished source saves them, and a rerun takes them from there.
  const auto source_metrics_file = dir.checkpoints() / "source-metrics.csv";
  MetricsLog source_metrics;
  Sources sources;
  const bool needs_models = has(c.policies, AdaptPolicy::ode) || has(c.policies, AdaptPolicy::sde);
  const bool needs_ensemble = has(c.policies, AdaptPolicy::ens);
  auto cell_step = [&](double L, AdaptPolicy policy) {
    return "cells/L" + length_tag(L) + "-" + enum_name(policy);
  };
  const std::string efficiency_step = "cells/data-efficiency";
  const bool measures_efficiency = c.data_efficiency.enabled && needs_models;
  // A step done, in this build's format or an older one's <step>.csv.
  auto step_done = [&](const std::string& step) {
    return steps.done(step) || std::filesystem::exists(dir.checkpoints() / (step + ".csv"));
  };
  // The stages, for the run's ETA: the sources this run makes, each cell, the data efficiency.
  std::vector<bool> stage_done;
  if (!reuse) {
    if (needs_models) stage_done.push_back(source_steps.done("source-models"));
    if (needs_ensemble) stage_done.push_back(source_steps.done("source-ensemble"));
    stage_done.push_back(source_steps.done("sac-source"));
  }
  for (double L : c.pole_lengths)
    for (const AdaptPolicy p : c.policies) stage_done.push_back(step_done(cell_step(L, p)));
  if (measures_efficiency) stage_done.push_back(step_done(efficiency_step));
  progress::Stages stages(stage_done);
  auto fit_source = [&](train::FittedModels& models, const std::string& step) {
    const bool fitted = reuse || source_steps.done(step);
    train::fit_or_load(models, *env, source_steps, step, source_metrics, source_metrics_file, reuse);
    if (!fitted) stages.finished();
  };
  if (needs_models) {
    sources.models = std::make_unique<train::FittedModels>(c.fit, spec);
    fit_source(*sources.models, "source-models");
  }
  if (needs_ensemble) {
    train::FitModelConfig ens_config = c.fit;
    ens_config.model = train::ModelKind::ens;
    sources.ensemble = std::make_unique<train::FittedModels>(ens_config, spec);
    fit_source(*sources.ensemble, "source-ensemble");
  }
  sources.policy = std::make_unique<agents::Sac>(agents::SacDims::from_env(spec), c.sac, Rng::derive_seed(c.fit.seed, "source.sac.init"));
  const auto policy_file = source_steps.file("sac-source");
  if (source_steps.done("sac-source")) {
    sources.policy->load(policy_file);  // checked against this run's sizes first
    nn::Checkpoint none;
    if (!reuse) source_steps.restore("sac-source", none, &source_metrics, source_metrics_file);
    log->info("reusing the source policy in {}", policy_file.string());
  } else {
    if (reuse) throw BadInput("source policy '" + policy_file.string() + "' does not exist");
    const Activity training("source policy");
    auto train_env = envs::make_env(c.fit.env, c.fit.env_options, Rng::derive_seed(c.fit.seed, "source.sac.env"));
    auto eval_env = envs::make_env(c.fit.env, c.fit.env_options, Rng::derive_seed(c.fit.seed, "source.sac.eval"));
    auto loop = c.source_loop;
    loop.seed = Rng::derive_seed(c.fit.seed, "source.sac.loop");
    MetricsLog m;
    const auto r = agents::train_sac_cartpole(*sources.policy, *train_env, *eval_env, loop, &m, "source SAC");
    for (const auto& row : m.rows()) source_metrics.add(row.step, "source-sac." + row.phase, row.metric, row.value);
    nn::Checkpoint step;
    sources.policy->add_to(step, "sac");  // as Sac::save, with the metrics
    source_steps.save("sac-source", step, source_metrics, source_metrics_file);
    stages.finished();
    log->info("source policy: {} episodes, {} steps, source-env return {:.1f} +- {:.1f}", r.episodes, r.env_steps,
              r.final_eval.mean_return, r.final_eval.std_return);
  }

  // The cells: a step each, holding its result rows and its own metrics.
  const Adaptation adaptation(c, sources, spec);
  // A finished cell's rows and metrics: from its step, or from the <step>.csv (rows, written
  // last) and <step>.metrics.csv files of an older build. False when the cell has not finished.
  auto finished = [&](const std::string& step, std::string& rows, MetricsLog& metrics) {
    if (steps.done(step)) {
      nn::Checkpoint result;
      result.add("rows", rows);
      steps.restore(step, result, &metrics);
      return true;
    }
    const auto older = dir.checkpoints() / (step + ".csv"), older_metrics = dir.checkpoints() / (step + ".metrics.csv");
    if (!std::filesystem::exists(older)) return false;
    rows = read_file(older);
    metrics = std::filesystem::exists(older_metrics) ? MetricsLog::read(older_metrics) : MetricsLog();
    return true;
  };
  auto save_cell = [&](const std::string& step, std::string rows, const MetricsLog& metrics) {
    nn::Checkpoint result;
    result.add("rows", rows);
    steps.save(step, result, metrics);
  };
  auto write_metrics = [&] {
    MetricsLog all = source_metrics;
    auto add = [&](const std::string& step) {
      std::string rows;
      MetricsLog part;
      if (!finished(step, rows, part)) return;
      for (const auto& row : part.rows()) all.add(row.step, row.phase, row.metric, row.value);
    };
    for (double L : c.pole_lengths)
      for (const auto& p : c.policies) add(cell_step(L, p));
    add(efficiency_step);
    all.write(dir.file("metrics.csv"));
  };
  std::string table = "setting,pole_length,policy,seed,mean_return,std_return,episodes,mean_length\n";
  int done = 0, total = static_cast<int>(c.pole_lengths.size() * c.policies.size());
  for (double L : c.pole_lengths) {
    for (const AdaptPolicy policy : c.policies) {
      const auto step = cell_step(L, policy);
      std::string row;
      MetricsLog m;
      if (!finished(step, row, m)) {
        const Activity in_cell("cell L=" + length_tag(L) + "/" + enum_name(policy));
        m = MetricsLog();
        row = adaptation.run_cell(L, policy, m);
        save_cell(step, row, m);
        write_metrics();
        stages.finished();
      }
      table += row;
      ++done;
      log->info("cell {}/{} done (L = {}, {})", done, total, length_tag(L), enum_name(policy));
    }
  }
  write_file_atomic(dir.file("adaptation.csv"), table);
  if (measures_efficiency) {
    std::string rows;
    MetricsLog m;
    if (!finished(efficiency_step, rows, m)) {
      const Activity measuring("data efficiency");
      m = MetricsLog();
      rows = adaptation.data_efficiency(m);
      save_cell(efficiency_step, rows, m);
      stages.finished();
    }
    write_file_atomic(dir.file("data_efficiency.csv"),
                      "pole_length,model,train_windows,train_transitions,updates,val_mse_model,val_mse_raw\n" + rows);
  }
  write_metrics();
  log->info("wrote {}", dir.file("adaptation.csv").string());
}

}  // namespace ndrl::experiments
