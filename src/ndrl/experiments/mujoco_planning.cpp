#include "ndrl/experiments/mujoco_planning.hpp"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include "ndrl/agents/batch_evaluation.hpp"
#include "ndrl/agents/replay_buffer.hpp"
#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/envs/tensor_io.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/normalizer.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::experiments {

void MujocoPlanningConfig::validate() const {
  require_one_of("method", method, {"sac", "ode", "sde", "lode", "lsde", "mbpo"});
  fit.validate();
  const auto env = envs::make_env(fit.env, fit.env_options, 0);
  require(env->spec().family != "cartpole", "env", fit.env, "must be a MuJoCo env (swimmer, hopper or walker2d settings)");
  if (threads != "auto") resolve_threads(threads);
  require(epochs >= 1, "epochs", epochs, "must be >= 1");
  require(epoch_length >= 1, "epoch_length", epoch_length, "must be >= 1");
  require(max_episode_steps >= 1, "max_episode_steps", max_episode_steps, "must be >= 1");
  require(val_ratio >= 0 && val_ratio <= 1, "val_ratio", val_ratio, "must be in [0, 1]");
  require(model_buffer_capacity >= 1, "model_buffer_capacity", model_buffer_capacity, "must be >= 1");
  require(eval_episodes >= 1, "eval_episodes", eval_episodes, "must be >= 1");
  planning.validate("planning");
  sac.validate("sac");
  mbpo.validate("mbpo");
}

MujocoPlanningConfig resolve_mujoco_planning_config(const YAML::Node& yaml_in) {
  YAML::Node yaml = yaml_in ? YAML::Clone(yaml_in) : YAML::Node(YAML::NodeType::Map);
  // env: NAME, or env: {name: NAME, option: value, ...} (so that env.fluid_density=1 overrides).
  if (yaml["env"] && yaml["env"].IsMap()) {
    YAML::Node env = yaml["env"];
    if (!env["name"] || !env["name"].IsScalar()) throw BadInput("env: a map must name the env (env.name)");
    YAML::Node options = yaml["env_options"] && yaml["env_options"].IsMap() ? yaml["env_options"] : YAML::Node(YAML::NodeType::Map);
    for (const auto& item : env)
      if (item.first.Scalar() != "name") options[item.first.Scalar()] = item.second;
    yaml["env"] = env["name"].Scalar();
    yaml["env_options"] = options;
  }
  const std::string env_name = yaml["env"] && yaml["env"].IsScalar() ? yaml["env"].Scalar() : "hopper-gauss-wind";
  MujocoPlanningConfig c;
  c.fit = fit_model_defaults(env_name, yaml["env_options"]);
  const auto family = envs::make_env(env_name, yaml["env_options"], 0)->spec().family;
  if (family != "cartpole") {
    c.sac = agents::SacConfig::mujoco(family);
    c.planning.population = family == "swimmer" ? 1000 : 1700;
  }
  if (yaml["method"] && yaml["method"].IsScalar() && yaml["method"].Scalar() == "mbpo") c.sac.alpha = 0.2;
  ConfigReader::read(yaml, "", c);
  c.fit.model = c.method == "sac" ? "ode" : c.method == "mbpo" ? "ens" : c.method;  // sac builds no model
  c.validate();
  return c;
}

double energy_distance(const at::Tensor& x, const at::Tensor& y) {
  torch::NoGradGuard no_grad;
  const auto a = x.to(torch::kDouble), b = y.to(torch::kDouble);
  const double cross = torch::cdist(a, b).mean().item<double>();
  const double within_x = torch::cdist(a, a).mean().item<double>(), within_y = torch::cdist(b, b).mean().item<double>();
  return std::sqrt(std::max(0.0, 2.0 * cross - within_x - within_y));
}

namespace {

// Everything that changes while the experiment runs, with its checkpoint.
struct Progress {
  int epochs_done = 0;
  std::int64_t env_steps = 0;  // counted (the warm-up is not)
  std::int64_t sac_updates = 0;
  std::int64_t episodes = 0;
};

class PlanningRun {
 public:
  PlanningRun(const MujocoPlanningConfig& c, const RunDir& dir)
      : c_(c),
        dir_(dir),
        seed_(c.fit.seed),
        env_(envs::make_env(c.fit.env, c.fit.env_options, seed_)),
        spec_(env_->spec()),
        stats_(spec_.obs_dim),
        train_buf_(c.model_buffer_capacity, c.fit.data.window, spec_.obs_dim, spec_.act_dim),
        val_buf_(c.model_buffer_capacity, c.fit.data.window, spec_.obs_dim, spec_.act_dim),
        replay_(c.method == "mbpo" ? c.mbpo.env_pool_capacity : c.sac.buffer_capacity, spec_.obs_dim, spec_.act_dim),
        agent_(agents::SacDims::from_env(spec_), c.sac, Rng::derive_seed(seed_, "sac.init")),
        task_(spec_, envs::TaskOptions{}) {
    if (c.method != "sac") models_ = std::make_unique<FittedModels>(c.fit, spec_);
    if (c.planning_model()) planner_ = std::make_unique<agents::MpcPlanner>(c.planning, spec_);
  }

  // Algorithm 1: warm-up, then per epoch the model round and an epoch of MPC-driven (or
  // actor-driven) episodes with one SAC update per step, then an evaluation.
  void run() {
    auto log = logger();
    if (!load()) {
      const Activity warming("warm-up");
      if (mbpo()) explore(); else warm_up();
      save();
    }
    for (int i = progress_.epochs_done; i < c_.epochs; ++i) {
      const Activity in_epoch("epoch " + std::to_string(i + 1) + " of " + std::to_string(c_.epochs));
      const auto start = std::chrono::steady_clock::now();
      auto gen = nn::make_generator(Rng::derive_seed(seed_, "epoch." + std::to_string(i) + ".torch"));
      Rng rng = Rng::derive(seed_, "epoch." + std::to_string(i));
      if (planner_)
        models_->train_round(train_buf_.all(), val_buf_.all(), {}, stats_.snapshot(spec_.act_dim), i, metrics_, gen);
      auto model_s = seconds_since(start);
      if (mbpo()) model_s += run_mbpo_epoch(i, gen, rng); else run_epoch(i, gen, rng);
      const double mean_return = evaluate(i);
      if (planner_) write_predictions(gen);
      const double epoch_s = seconds_since(start);
      metrics_.add(progress_.env_steps, "time", "epoch_seconds", epoch_s);
      metrics_.add(progress_.env_steps, "time", "model_seconds", model_s);
      metrics_.add(progress_.env_steps, "time", "seconds_per_1000_steps", 1000.0 * (epoch_s - model_s) / c_.epoch_length);
      log->info("epoch {}/{}: {} env steps, eval return {:.1f} ({:.0f} s, of which model training {:.0f} s)", i + 1,
                c_.epochs, progress_.env_steps, mean_return, epoch_s, model_s);
      progress_.epochs_done = i + 1;
      save();
    }
  }

 private:
  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

  // mujoco-pipeline.md §1: 1500 + 1000 uniform-random steps into the model buffers (the
  // model-free SAC gets them as replay data instead).
  void warm_up() {
    Rng rng = Rng::derive(seed_, "warmup");
    env_->reset(Rng::derive_seed(seed_, "warmup.env"));
    const bool to_replay = c_.method == "sac";
    const train::StepCallback push = [&](const envs::Obs& o, const envs::Action& a, const envs::StepResult& r) {
      if (to_replay) replay_.push(o, a, r.reward, r.obs, r.terminated);
    };
    const int T = c_.fit.data.window;
    train::warm_up(*env_, c_.fit.data.warmup_train_steps, 0.0, T, stats_, train_buf_, val_buf_, rng, push);
    train::warm_up(*env_, c_.fit.data.warmup_val_steps, 1.0, T, stats_, train_buf_, val_buf_, rng, push);
    logger()->info("warm-up: {} train and {} validation windows, {} replay transitions", train_buf_.size(),
                   val_buf_.size(), replay_.size());
  }

  void run_epoch(int epoch, at::Generator& gen, Rng& rng) {
    dynamics::TransitionModel* model = planner_ ? models_->top.get() : nullptr;
    int steps = 0;
    bool first = true;
    while (steps < c_.epoch_length) {
      const int cap = std::min(c_.max_episode_steps, c_.epoch_length - steps);
      train::Episode ep;
      envs::Obs o = first ? env_->reset(Rng::derive_seed(seed_, "epoch." + std::to_string(epoch) + ".env")) : env_->reset();
      first = false;
      ep.obs.push_back(o);
      dynamics::ModelState state;
      double episode_return = 0.0;
      agents::SacLosses sums;
      int updates = 0;
      for (int t = 0; t < cap; ++t) {
        stats_.push(o);  // o_t, before it is normalised for this step
        const auto st = stats_.snapshot(spec_.act_dim);
        const auto s = st.obs_to_model(envs::obs_row(o));  // [1, S]
        at::Tensor a;
        if (model) {
          torch::NoGradGuard no_grad;
          if (t == 0) state = model->init(s, gen);  // latent: z_0 ~ N(0, I)
          state.obs = s;
          a = planner_->plan(*model, state, agent_, st, gen).action;
        } else {
          a = agent_.act(s, agents::ActMode::stochastic, gen);
        }
        const envs::Action action = envs::to_action(a);
        const auto r = env_->step(action);
        if (model) {
          torch::NoGradGuard no_grad;
          // Latent models: z_{t+1} = F(a_t, z_t, o_t), deterministic, from the real o_t; the
          // others hold the real observation (the next step sets it anyway).
          state = model->filter(state, s, a);
        }
        replay_.push(o, action, r.reward, r.obs, r.terminated);
        ep.actions.push_back(action);
        ep.obs.push_back(r.obs);
        episode_return += r.reward;
        o = r.obs;
        if (r.terminated || r.truncated) break;
        if (replay_.size() > c_.sac.batch) {
          auto batch = replay_.sample(c_.sac.batch, rng);
          batch.obs = st.obs_to_model(batch.obs);
          batch.next_obs = st.obs_to_model(batch.next_obs);
          const auto l = agent_.update(batch, gen);
          sums.critic_loss += l.critic_loss;
          sums.actor_loss += l.actor_loss;
          sums.entropy += l.entropy;
          ++updates;
        }
      }
      const int length = ep.length();
      steps += length;
      progress_.env_steps += length;
      progress_.sac_updates += updates;
      ++progress_.episodes;
      if (planner_) train::store_episode(ep, c_.fit.data.window, c_.val_ratio, /*tail_to_train=*/true, train_buf_, val_buf_, rng);
      const auto at = progress_.env_steps;
      if (planner_ && planner_->comparison().plans > 0) {
        const auto& c = planner_->comparison();
        metrics_.add(at, "plan", "bf16_same_choice", static_cast<double>(c.same_choice) / static_cast<double>(c.plans));
        metrics_.add(at, "plan", "bf16_value_lost", c.value_lost / static_cast<double>(c.plans));
        planner_->reset_comparison();
      }
      metrics_.add(at, "train", "episode_return", episode_return);
      metrics_.add(at, "train", "episode_length", length);
      metrics_.add(at, "train", "sac_updates", static_cast<double>(progress_.sac_updates));
      if (updates > 0) {
        metrics_.add(at, "sac", "critic_loss", sums.critic_loss / updates);
        metrics_.add(at, "sac", "actor_loss", sums.actor_loss / updates);
        metrics_.add(at, "sac", "entropy", sums.entropy / updates);
      }
    }
  }

  bool mbpo() const { return c_.method == "mbpo"; }

  // MBPO's env pool starts with the untrained actor's stochastic samples (spec §9.4), on raw
  // observations, episodes reset when done.
  void explore() {
    auto gen = nn::make_generator(Rng::derive_seed(seed_, "explore.torch"));
    envs::Obs o = env_->reset(Rng::derive_seed(seed_, "explore.env"));
    for (int t = 0; t < c_.mbpo.exploration_steps; ++t) {
      const auto a = envs::to_action(agent_.act(envs::obs_row(o), agents::ActMode::stochastic, gen));
      const auto r = env_->step(a);
      push_env_pool(o, a, r);
      o = r.terminated || r.truncated ? env_->reset() : r.obs;
    }
    logger()->info("exploration: {} transitions in the env pool", replay_.size());
  }

  void push_env_pool(const envs::Obs& o, const envs::Action& a, const envs::StepResult& r) {
    replay_.push(o, a, r.reward, r.obs, r.terminated || (c_.mbpo.truncation_is_terminal && r.truncated));
  }

  // One MBPO epoch (spec §9.2, §9.4): every retrain_every steps a refit of the ensemble on the
  // env pool and a rollout into the model pool; each real step a stochastic actor action and up
  // to updates_per_step SAC updates on mixed batches, throttled. Returns the seconds spent
  // fitting the ensemble (the epoch's model training; the rollouts count as stepping).
  double run_mbpo_epoch(int epoch, at::Generator& gen, Rng& rng) {
    double fit_s = 0.0;
    const int horizon = agents::rollout_horizon(c_.mbpo, epoch);
    const auto capacity = agents::model_pool_capacity(c_.mbpo, horizon, c_.epoch_length);
    if (!model_pool_) model_pool_ = std::make_unique<agents::ReplayBuffer>(capacity, spec_.obs_dim, spec_.act_dim);
    if (model_pool_->capacity() != capacity) model_pool_ = std::make_unique<agents::ReplayBuffer>(model_pool_->resized(capacity));
    envs::Obs o = env_->reset(Rng::derive_seed(seed_, "epoch." + std::to_string(epoch) + ".env"));
    std::int64_t epoch_updates = 0;
    double episode_return = 0.0;
    int episode_length = 0;
    for (int step = 0; step < c_.epoch_length; ++step) {
      if (step > 0 && step % c_.mbpo.retrain_every == 0) {
        const auto fit_start = std::chrono::steady_clock::now();
        const auto pool = replay_.state();
        const auto fit = models_->ensemble_trainer().fit(
            dynamics::make_ensemble_data(pool.obs, pool.action, pool.reward, pool.next_obs), gen);
        fit_s += seconds_since(fit_start);
        const auto rollout = agents::rollout_ensemble(*models_->ens, agent_, replay_, *model_pool_, task_, horizon,
                                                      c_.mbpo.rollout_batch, gen, rng);
        metrics_.add(progress_.env_steps, "mbpo", "ensemble_epochs", fit.epochs);
        metrics_.add(progress_.env_steps, "mbpo", "ensemble_holdout_mse",
                     fit.holdout_mse.empty() ? 0.0 : *std::min_element(fit.holdout_mse.begin(), fit.holdout_mse.end()));
        metrics_.add(progress_.env_steps, "mbpo", "rollout_transitions", static_cast<double>(rollout.transitions));
      }
      const auto a = envs::to_action(agent_.act(envs::obs_row(o), agents::ActMode::stochastic, gen));
      const auto r = env_->step(a);
      push_env_pool(o, a, r);
      ++progress_.env_steps;
      episode_return += r.reward;
      ++episode_length;
      if (replay_.size() > c_.mbpo.min_pool)
        for (int u = 0; u < c_.mbpo.updates_per_step; ++u) {
          if (epoch_updates > c_.mbpo.update_throttle * progress_.env_steps) break;
          agent_.update(agents::mixed_batch(replay_, *model_pool_, c_.sac.batch, c_.mbpo.real_ratio, rng), gen);
          ++epoch_updates;
          ++progress_.sac_updates;
        }
      if (r.terminated || r.truncated) {
        metrics_.add(progress_.env_steps, "train", "episode_return", episode_return);
        metrics_.add(progress_.env_steps, "train", "episode_length", episode_length);
        ++progress_.episodes;
        episode_return = 0.0;
        episode_length = 0;
        o = env_->reset();
      } else {
        o = r.obs;
      }
    }
    metrics_.add(progress_.env_steps, "train", "sac_updates", static_cast<double>(progress_.sac_updates));
    metrics_.add(progress_.env_steps, "mbpo", "rollout_horizon", horizon);
    return fit_s;
  }

  // mujoco-pipeline.md §8: the actor's mean action on observations normalised with the current
  // statistics (not updated; MBPO: raw), no planning; episodes run together, each in its own env.
  double evaluate(int epoch) {
    const auto st = mbpo() ? nn::Standardizer::identity(spec_.obs_dim, spec_.act_dim) : stats_.snapshot(spec_.act_dim);
    const std::uint64_t base = Rng::derive_seed(seed_, "eval." + std::to_string(epoch));
    const auto e = agents::evaluate_batched(
        [&](const at::Tensor& obs) { return agent_.act(st.obs_to_model(obs), agents::ActMode::deterministic); },
        [&](int k) { return envs::make_env(c_.fit.env, c_.fit.env_options, Rng::derive_seed(base, std::to_string(k))); },
        c_.eval_episodes);
    for (std::size_t k = 0; k < e.returns.size(); ++k)
      eval_rows_.push_back(csv_cells(progress_.env_steps, k, e.returns[k], e.lengths[k], seed_));
    metrics_.add(progress_.env_steps, "eval", "mean_return", e.mean_return);
    metrics_.add(progress_.env_steps, "eval", "std_return", e.std_return);
    return e.mean_return;
  }

  // Appendix B's comparison: the model's sampled open-loop predictions of validation windows
  // from their first state under their actions, against the real windows.
  void write_predictions(at::Generator& gen) {
    const auto val = val_buf_.all();
    if (val.size() == 0) return;
    const auto n = std::min<std::int64_t>(200, val.size());
    const auto st = stats_.snapshot(spec_.act_dim);
    const auto real = st.obs_to_model(val.obs.slice(0, 0, n));  // [n, T, S]
    at::Tensor pred;
    {
      torch::NoGradGuard no_grad;
      pred = models_->top->rollout(real.select(1, 0), val.actions.slice(0, 0, n), real.size(1), gen);
    }
    const int T = static_cast<int>(real.size(1)), S = spec_.obs_dim;
    std::string text = "source,window,fraction,t,energy_distance";
    for (int j = 0; j < S; ++j) text += ",obs_" + std::to_string(j);
    text += "\n";
    for (double fraction : {0.2, 0.6, 1.0}) {
      const int t = static_cast<int>(std::lround(fraction * (T - 1)));
      const auto r = real.select(1, t).contiguous(), p = pred.select(1, t).contiguous();
      const double energy = energy_distance(p, r);
      metrics_.add(progress_.env_steps, "prediction", "energy_distance_" + format_double(fraction), energy);
      for (const auto& [source, x] : {std::pair<const char*, at::Tensor>{"real", r}, {"model", p}})
        for (std::int64_t w = 0; w < n; ++w) {
          std::vector<float> values;
          for (int j = 0; j < S; ++j) values.push_back(x[w][j].item<float>());
          text += csv_row(source, w, fraction, t, energy, values);
        }
    }
    write_file_atomic(dir_.file("predictions.csv"), text);
  }

  std::filesystem::path checkpoint(const std::string& what, int epochs_done) const {
    return dir_.checkpoints() / (what + "-" + std::to_string(epochs_done) + ".pt");
  }

  void write_outputs() const {
    metrics_.write(dir_.file("metrics.csv"));
    std::string eval = "env_steps,episode,return,length,seed\n";
    for (const auto& row : eval_rows_) eval += row + "\n";
    write_file_atomic(dir_.file("eval.csv"), eval);
  }

  // The files first, then the state, then the manifest that names it: a crash at any point
  // leaves the previous manifest and its files intact.
  void save() {
    write_outputs();
    const int e = progress_.epochs_done;
    if (models_) models_->checkpoint().save(checkpoint("models", e));
    nn::Checkpoint state;
    agent_.add_to(state, "sac");
    auto replay = replay_.state();
    replay.add_to(state, "replay");
    auto train = train_buf_.state(), val = val_buf_.state();
    register_windows(state, "model_train", train);
    register_windows(state, "model_val", val);
    agents::ReplayBuffer::State pool;
    if (model_pool_) {
      pool = model_pool_->state();
      pool.add_to(state, "model_pool");
    }
    auto stats_mean = torch::tensor(stats_.raw_mean(), torch::kDouble), stats_m2 = torch::tensor(stats_.raw_m2(), torch::kDouble);
    auto counters = torch::tensor({static_cast<std::int64_t>(e), progress_.env_steps, progress_.sac_updates, progress_.episodes,
                                   stats_.count(), models_ ? models_->model_epochs() : 0,
                                   models_ ? models_->gan_iterations() : 0, static_cast<std::int64_t>(metrics_.size()),
                                   static_cast<std::int64_t>(eval_rows_.size())},
                                  torch::kLong);
    state.add("stats.mean", stats_mean);
    state.add("stats.m2", stats_m2);
    state.add("counters", counters);
    state.save(checkpoint("state", e));
    YAML::Node manifest(YAML::NodeType::Map);
    manifest["epochs_done"] = e;
    manifest["state"] = "state-" + std::to_string(e) + ".pt";
    if (models_) manifest["models"] = "models-" + std::to_string(e) + ".pt";
    manifest["model_pool"] = model_pool_ != nullptr;
    manifest["phase"] = e == c_.epochs ? "done" : "running";
    write_file_atomic(dir_.checkpoints() / "manifest.yaml", yaml_text(manifest));
    for (int old = 0; old < e; ++old)
      for (const char* what : {"state", "models"}) std::filesystem::remove(checkpoint(what, old));
  }

  bool load() {
    const auto manifest = dir_.checkpoints() / "manifest.yaml";
    if (!std::filesystem::exists(manifest)) return false;
    const YAML::Node m = load_yaml_file(manifest);
    if (!m.IsMap() || !m["epochs_done"] || !m["epochs_done"].IsScalar())
      throw BadInput("'" + manifest.string() + "' is empty or damaged (no epochs_done); remove " +
                     dir_.checkpoints().string() + " to start the run over");
    int e = 0;
    bool has_pool = false;
    try {
      e = ConfigReader::read_scalar<int>(m["epochs_done"], "epochs_done");
      has_pool = m["model_pool"] && ConfigReader::read_scalar<bool>(m["model_pool"], "model_pool");
    } catch (const BadInput& error) {
      throw BadInput("'" + manifest.string() + "': " + error.what() + "; remove " + dir_.checkpoints().string() +
                     " to start the run over");
    }
    if (models_) models_->checkpoint().load(checkpoint("models", e));
    nn::Checkpoint state;
    agent_.add_to(state, "sac");
    agents::ReplayBuffer::State replay;
    replay.add_to(state, "replay");
    train::WindowBuffer::State train, val;
    register_windows(state, "model_train", train);
    register_windows(state, "model_val", val);
    at::Tensor stats_mean, stats_m2, counters;
    state.add("stats.mean", stats_mean);
    state.add("stats.m2", stats_m2);
    state.add("counters", counters);
    agents::ReplayBuffer::State pool;
    if (has_pool) pool.add_to(state, "model_pool");
    state.load(checkpoint("state", e));
    replay_.restore(replay);
    if (has_pool) {
      model_pool_ = std::make_unique<agents::ReplayBuffer>(pool.meta[0].item<std::int64_t>(), spec_.obs_dim, spec_.act_dim);
      model_pool_->restore(pool);
    }
    train_buf_.restore(train);
    val_buf_.restore(val);
    const auto k = counters.contiguous();
    const std::int64_t* v = k.data_ptr<std::int64_t>();
    progress_ = {static_cast<int>(v[0]), v[1], v[2], v[3]};
    auto to_vector = [](const at::Tensor& t) {
      const auto c = t.contiguous();
      return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
    };
    stats_.restore(v[4], to_vector(stats_mean), to_vector(stats_m2));
    if (models_) models_->set_progress(v[5], v[6]);
    metrics_ = MetricsLog::read(dir_.file("metrics.csv"));
    metrics_.truncate(static_cast<std::size_t>(v[7]));
    std::istringstream eval(read_file(dir_.file("eval.csv")));
    std::string line;
    std::getline(eval, line);  // header
    eval_rows_.clear();
    while (eval_rows_.size() < static_cast<std::size_t>(v[8]) && std::getline(eval, line)) eval_rows_.push_back(line);
    logger()->info("resuming after epoch {} ({} env steps) from {}", e, progress_.env_steps, manifest.string());
    return true;
  }

  static void register_windows(nn::Checkpoint& checkpoint, const std::string& prefix, train::WindowBuffer::State& s) {
    checkpoint.add(prefix + ".obs", s.obs);
    checkpoint.add(prefix + ".actions", s.actions);
    checkpoint.add(prefix + ".meta", s.meta);
  }

  const MujocoPlanningConfig& c_;
  const RunDir& dir_;
  std::uint64_t seed_;
  std::unique_ptr<envs::Env> env_;
  envs::EnvSpec spec_;
  nn::RunningNormalizer stats_;
  train::WindowBuffer train_buf_, val_buf_;
  agents::ReplayBuffer replay_;
  agents::Sac agent_;
  envs::TaskFns task_;  // MBPO's termination on predicted observations
  std::unique_ptr<FittedModels> models_;
  std::unique_ptr<agents::MpcPlanner> planner_;
  std::unique_ptr<agents::ReplayBuffer> model_pool_;  // MBPO's model rollouts
  Progress progress_;
  MetricsLog metrics_;
  std::vector<std::string> eval_rows_;
};

}  // namespace

void run_mujoco_planning(const MujocoPlanningConfig& c, const std::filesystem::path& out) {
  c.validate();
  const RunDir dir = RunDir::open(out, resolved_yaml_text(c), config_reresolver("mujoco-planning"));
  const Activity in_run(out.string());  // for the message of an interrupt
  log_to_file(dir.file("log.txt"));
  if (c.threads != "auto") configure_runtime(resolve_threads(c.threads));
  logger()->info("mujoco-planning: {} on {} (seed {}, {} epochs of {} steps) into {}", c.method, c.fit.env, c.fit.seed,
                 c.epochs, c.epoch_length, out.string());
  PlanningRun run(c, dir);
  run.run();
  logger()->info("wrote {} and {}", dir.file("eval.csv").string(), dir.file("metrics.csv").string());
}

}  // namespace ndrl::experiments
