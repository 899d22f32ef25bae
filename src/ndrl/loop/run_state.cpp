#include "ndrl/loop/run_state.hpp"

#include <torch/torch.h>

#include <sstream>

#include "ndrl/core/config.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/rng.hpp"
#include "ndrl/core/torch_runtime.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/nn/checkpoint.hpp"

namespace ndrl::loop {

train::ModelKind model_of(Method method) {
  switch (method) {
    case Method::ode: return train::ModelKind::ode;
    case Method::sde: return train::ModelKind::sde;
    case Method::lode: return train::ModelKind::lode;
    case Method::lsde: return train::ModelKind::lsde;
    case Method::mbpo: return train::ModelKind::ens;
    case Method::sac: break;
  }
  return train::ModelKind::ode;  // sac builds no model
}

void MujocoPlanningConfig::validate() const {
  fit.validate();
  const auto env = envs::make_env(fit.env, fit.env_options, 0);
  require(env->spec().family != envs::Family::cartpole, "env", fit.env, "must be a MuJoCo env (swimmer, hopper or walker2d settings)");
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

RunState::RunState(const MujocoPlanningConfig& c)
    : config(c),
      seed(c.fit.seed),
      env(envs::make_env(c.fit.env, c.fit.env_options, seed)),
      spec(env->spec()),
      stats(spec.obs_dim),
      model_train(c.model_buffer_capacity, c.fit.data.window, spec.obs_dim, spec.act_dim),
      model_val(c.model_buffer_capacity, c.fit.data.window, spec.obs_dim, spec.act_dim),
      replay(c.mbpo_method() ? c.mbpo.env_pool_capacity : c.sac.buffer_capacity, spec.obs_dim, spec.act_dim),
      agent(agents::SacDims::from_env(spec), c.sac, Rng::derive_seed(seed, "sac.init")),
      task(spec, envs::TaskOptions{envs::RewardFeature::faithful, c.mbpo.pomdp_termination}) {
  if (c.method != Method::sac) models = std::make_unique<train::FittedModels>(c.fit, spec);
  if (c.planning_model()) planner = std::make_unique<agents::MpcPlanner>(c.planning, spec);
}

RunState::~RunState() = default;

namespace {

// The loop's steps (nn/resume.hpp): after epoch e, "state-e" (everything but the models) and
// "models-e"; the manifest names the last epoch saved.
std::string step_name(const std::string& what, int epochs_done) { return what + "-" + std::to_string(epochs_done); }

void register_windows(nn::Checkpoint& checkpoint, const std::string& prefix, train::WindowBuffer::State& s) {
  checkpoint.add(prefix + ".obs", s.obs);
  checkpoint.add(prefix + ".actions", s.actions);
  checkpoint.add(prefix + ".meta", s.meta);
}

// The state's counters, each a named int64 scalar in the checkpoint (format 1: one tensor of
// kCount, in this order).
struct Counters {
  static constexpr std::size_t kCount = 9;
  std::int64_t epochs_done = 0, env_steps = 0, sac_updates = 0, episodes = 0, stats_count = 0, model_epochs = 0,
               gan_iterations = 0, metrics_rows = 0, eval_rows = 0;

  template <class F>
  void each(F&& f) {
    f("progress.epochs_done", epochs_done);
    f("progress.env_steps", env_steps);
    f("progress.sac_updates", sac_updates);
    f("progress.episodes", episodes);
    f("stats.count", stats_count);
    f("models.epochs", model_epochs);
    f("models.gan_iterations", gan_iterations);
    f("outputs.metrics_rows", metrics_rows);
    f("outputs.eval_rows", eval_rows);
  }
};

constexpr int kFormat = 2;  // 1 (no `format` in the manifest): the counters as one tensor, by position

std::vector<double> to_vector(const at::Tensor& t) {
  const auto c = t.contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

}  // namespace

void save_checkpoint(RunState& s, const RunDir& dir) {
  s.metrics.write(dir.file("metrics.csv"));
  std::string eval = "env_steps,episode,return,length,seed\n";
  for (const auto& row : s.eval_rows) eval += row + "\n";
  write_file_atomic(dir.file("eval.csv"), eval);

  const int e = s.progress.epochs_done;
  const nn::ResumeDir steps(dir.checkpoints());
  if (s.models) steps.save(step_name("models", e), s.models->checkpoint());
  nn::Checkpoint state;
  s.agent.add_to(state, "sac");
  auto replay = s.replay.state();
  replay.add_to(state, "replay");
  auto train = s.model_train.state(), val = s.model_val.state();
  register_windows(state, "model_train", train);
  register_windows(state, "model_val", val);
  agents::ReplayBuffer::State pool;
  if (s.model_pool) {
    pool = s.model_pool->state();
    pool.add_to(state, "model_pool");
  }
  auto stats_mean = torch::tensor(s.stats.raw_mean(), torch::kDouble), stats_m2 = torch::tensor(s.stats.raw_m2(), torch::kDouble);
  state.add("stats.mean", stats_mean);
  state.add("stats.m2", stats_m2);
  Counters k{e,
             s.progress.env_steps,
             s.progress.sac_updates,
             s.progress.episodes,
             s.stats.count(),
             s.models ? s.models->model_epochs() : 0,
             s.models ? s.models->gan_iterations() : 0,
             static_cast<std::int64_t>(s.metrics.size()),
             static_cast<std::int64_t>(s.eval_rows.size())};
  k.each([&](const char* name, std::int64_t& v) { state.add(name, v); });
  steps.save(step_name("state", e), state);

  YAML::Node manifest(YAML::NodeType::Map);
  manifest["format"] = kFormat;
  manifest["epochs_done"] = e;
  manifest["state"] = "state-" + std::to_string(e) + ".pt";
  if (s.models) manifest["models"] = "models-" + std::to_string(e) + ".pt";
  manifest["model_pool"] = s.model_pool != nullptr;
  manifest["phase"] = e == s.config.epochs ? "done" : "running";
  write_file_atomic(dir.checkpoints() / "manifest.yaml", yaml_text(manifest));
  for (int old = 0; old < e; ++old)
    for (const char* what : {"state", "models"}) std::filesystem::remove(steps.file(step_name(what, old)));
}

bool holds_manifest(const std::filesystem::path& checkpoints) { return std::filesystem::exists(checkpoints / "manifest.yaml"); }

bool restore_checkpoint(RunState& s, const RunDir& dir) {
  const auto manifest = dir.checkpoints() / "manifest.yaml";
  if (!holds_manifest(dir.checkpoints())) return false;
  const nn::ResumeDir steps(dir.checkpoints());
  const std::string start_over = "; remove " + dir.checkpoints().string() + " to start the run over";
  const YAML::Node m = load_yaml_file(manifest);
  if (!m.IsMap() || !m["epochs_done"] || !m["epochs_done"].IsScalar())
    throw BadInput("'" + manifest.string() + "' is empty or damaged (no epochs_done)" + start_over);
  int e = 0, format = 1;
  bool has_pool = false;
  try {
    e = ConfigReader::read_scalar<int>(m["epochs_done"], "epochs_done");
    has_pool = m["model_pool"] && ConfigReader::read_scalar<bool>(m["model_pool"], "model_pool");
    if (m["format"]) format = ConfigReader::read_scalar<int>(m["format"], "format");
  } catch (const BadInput& error) {
    throw BadInput("'" + manifest.string() + "': " + error.what() + start_over);
  }
  if (format != 1 && format != kFormat)
    throw BadInput("'" + manifest.string() + "' has checkpoint format " + std::to_string(format) + "; this build reads 1 and " +
                   std::to_string(kFormat) + start_over);
  if (s.models) steps.restore(step_name("models", e), s.models->checkpoint());
  nn::Checkpoint state;
  s.agent.add_to(state, "sac");
  agents::ReplayBuffer::State replay;
  replay.add_to(state, "replay");
  train::WindowBuffer::State train, val;
  register_windows(state, "model_train", train);
  register_windows(state, "model_val", val);
  at::Tensor stats_mean, stats_m2, positional;
  state.add("stats.mean", stats_mean);
  state.add("stats.m2", stats_m2);
  Counters k;
  if (format == 1)
    state.add("counters", positional);
  else
    k.each([&](const char* name, std::int64_t& v) { state.add(name, v); });
  agents::ReplayBuffer::State pool;
  if (has_pool) pool.add_to(state, "model_pool");
  steps.restore(step_name("state", e), state);
  if (format == 1) {  // epochs_done, env_steps, sac_updates, episodes, stats count, model epochs, GAN iterations, rows
    const auto p = positional.contiguous();
    if (p.numel() != static_cast<std::int64_t>(Counters::kCount))
      throw BadInput("checkpoint '" + steps.file(step_name("state", e)).string() + "' has " + std::to_string(p.numel()) +
                     " counters, not " + std::to_string(Counters::kCount) + start_over);
    std::size_t i = 0;
    k.each([&](const char*, std::int64_t& v) { v = p.data_ptr<std::int64_t>()[i++]; });
  }
  s.replay.restore(replay);
  if (has_pool) {
    s.model_pool = std::make_unique<agents::ReplayBuffer>(pool.meta[0].item<std::int64_t>(), s.spec.obs_dim, s.spec.act_dim);
    s.model_pool->restore(pool);
  }
  s.model_train.restore(train);
  s.model_val.restore(val);
  s.progress = {static_cast<int>(k.epochs_done), k.env_steps, k.sac_updates, k.episodes};
  s.stats.restore(k.stats_count, to_vector(stats_mean), to_vector(stats_m2));
  if (s.models) s.models->set_progress(k.model_epochs, k.gan_iterations);
  s.metrics = MetricsLog::read(dir.file("metrics.csv"));
  s.metrics.truncate(static_cast<std::size_t>(k.metrics_rows));
  std::istringstream eval(read_file(dir.file("eval.csv")));
  std::string line;
  std::getline(eval, line);  // header
  s.eval_rows.clear();
  while (s.eval_rows.size() < static_cast<std::size_t>(k.eval_rows) && std::getline(eval, line)) s.eval_rows.push_back(line);
  logger()->info("resuming after epoch {} ({} env steps) from {}", e, s.progress.env_steps, manifest.string());
  return true;
}

}  // namespace ndrl::loop
