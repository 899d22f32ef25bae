#include "ndrl/experiments/fit_model.hpp"

#include <torch/torch.h>

#include <algorithm>

#include "ndrl/core/config.hpp"
#include "ndrl/core/csv.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/log.hpp"
#include "ndrl/core/metrics.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/envs/rollout.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/nn/checkpoint.hpp"
#include "ndrl/nn/init.hpp"
#include "ndrl/nn/normalizer.hpp"
#include "ndrl/train/early_stopper.hpp"
#include "ndrl/train/elbo.hpp"
#include "ndrl/train/windows.hpp"

namespace ndrl::experiments {

namespace {

// The run's one step (nn/resume.hpp): the trained model, with the metrics of its fit.
constexpr const char* kModelStep = "model";
nn::ResumeDir run_steps(const std::filesystem::path& run_dir) { return nn::ResumeDir(run_dir / "checkpoints"); }
std::filesystem::path model_checkpoint(const std::filesystem::path& run_dir) { return run_steps(run_dir).file(kModelStep); }

}  // namespace

YAML::Node expand_env_maps(const YAML::Node& yaml_in) {
  YAML::Node yaml = yaml_in ? YAML::Clone(yaml_in) : YAML::Node(YAML::NodeType::Map);
  if (!yaml.IsMap()) return yaml;  // the typed read says what is wrong
  for (const auto& [key, options_key] : {std::pair<std::string, std::string>{"env", "env_options"},
                                         {"target_env", "target_env_options"}}) {
    if (!yaml[key] || !yaml[key].IsMap()) continue;
    const YAML::Node env = yaml[key];
    if (!env["name"] || !env["name"].IsScalar())
      throw BadInput("field '" + key + "': a map must name the env (" + key + ".name: NAME); see `ndrl envs`");
    YAML::Node options = yaml[options_key] && yaml[options_key].IsMap() ? yaml[options_key] : YAML::Node(YAML::NodeType::Map);
    for (const auto& item : env)
      if (item.first.Scalar() != "name") options[item.first.Scalar()] = item.second;
    yaml[key] = env["name"].Scalar();
    yaml[options_key] = options;
  }
  return yaml;
}

EnvKeys read_env_keys(const YAML::Node& yaml, const std::string& default_env) {
  EnvKeys keys{default_env, YAML::Node()};
  ConfigReader::read_some(yaml, "", keys);
  return keys;
}

train::FitModelConfig resolve_fit_model_config(const YAML::Node& overrides_in) {
  const YAML::Node overrides = expand_env_maps(overrides_in);
  const auto keys = read_env_keys(overrides, "stoch-cartpole");
  train::FitModelConfig config = train::fit_model_defaults(keys.env, keys.env_options);
  ConfigReader::read(overrides, "", config);
  config.validate();
  return config;
}

void require_cartpole_env(const train::FitModelConfig& fit, const std::string& experiment) {
  require(envs::make_env(fit.env, fit.env_options, 0)->spec().family == envs::Family::cartpole, "env", fit.env,
          ("must be a CartPole env (" + experiment + "; see `ndrl envs`)").c_str());
}

std::filesystem::path default_fit_model_dir(const train::FitModelConfig& c) {
  return std::filesystem::path("runs") / ("fit-" + std::string(enum_name(c.model)) + "-" + c.env + "-" + std::to_string(c.seed));
}

void run_fit_model(const train::FitModelConfig& c, const std::filesystem::path& out) {
  c.validate();
  const RunDir dir = RunDir::open(out, resolved_yaml_text(c), config_reresolver("fit-model"));
  const Activity in_run(out.string());  // for the message of an interrupt
  log_to_file(dir.file("log.txt"));
  logger()->info("fit-model: {} model on {} ({} protocol), seed {}, run directory {}", enum_name(c.model), c.env,
                 enum_name(c.protocol),
                 c.seed, out.string());
  auto env = envs::make_env(c.env, c.env_options, c.seed);
  train::FittedModels models(c, env->spec());
  MetricsLog metrics;
  // A rerun reuses the finished fit, or continues a killed one from its ".partial" save.
  const bool fitted = run_steps(out).done(kModelStep);
  progress::Stages stages({fitted});
  train::fit_or_load(models, *env, run_steps(out), kModelStep, metrics, dir.file("metrics.csv"));
  if (!fitted) stages.finished();
  YAML::Node manifest(YAML::NodeType::Map);
  manifest["latest"] = "model.pt";
  manifest["kind"] = models.model().kind();
  manifest["env"] = c.env;
  manifest["phase"] = "done";
  write_file_atomic(dir.checkpoints() / "manifest.yaml", yaml_text(manifest));
  logger()->info("wrote {} and {}", dir.file("metrics.csv").string(), model_checkpoint(out).string());
}

void run_sample(const std::filesystem::path& run_dir, const SampleOptions& options) {
  if (options.episodes < 1) throw_bad_value("episodes", std::to_string(options.episodes), "must be >= 1");
  if (options.horizon < 2) throw_bad_value("horizon", std::to_string(options.horizon), "must be >= 2 states");
  require_writable_file("--out", options.out);
  if (!std::filesystem::exists(model_checkpoint(run_dir)))
    throw BadInput("'" + run_dir.string() + "' holds no trained model (" + model_checkpoint(run_dir).string() +
                   " is missing); run ndrl fit-model first");
  const train::FitModelConfig c = resolve_fit_model_config(load_yaml_file(run_dir / "config.yaml"));
  auto env = envs::make_env(c.env, c.env_options, options.seed);
  const auto& spec = env->spec();
  std::vector<envs::Action> replay;
  if (!options.actions_csv.empty()) replay = envs::read_action_csv(options.actions_csv, spec.act_dim);
  // Two sources' rows of text (about 12 bytes a number) and the tensors of both.
  require_fits_in_memory("episodes x horizon", std::to_string(options.episodes) + " x " + std::to_string(options.horizon),
                         static_cast<double>(options.episodes) * options.horizon * (spec.obs_dim + spec.act_dim + 3) * 2.0 * (12 + 8));
  train::FittedModels m(c, spec);
  run_steps(run_dir).restore(kModelStep, m.checkpoint());
  const int horizon = replay.empty() ? options.horizon : std::min<int>(options.horizon, static_cast<int>(replay.size()) + 1);
  const int E = options.episodes, S = spec.obs_dim, A = spec.act_dim;
  Rng policy = Rng::derive(options.seed, "sample.policy");
  auto obs0 = torch::empty({E, S});
  auto actions = torch::empty({E, horizon - 1, A});
  std::string text = "source,episode,t";
  for (int j = 0; j < S; ++j) text += ",obs_" + std::to_string(j);
  for (int j = 0; j < A; ++j) text += ",action_" + std::to_string(j);
  text += "\n";
  auto row = [&](const char* source, int e, int t, const float* obs, const float* act) {
    const std::vector<float> o(obs, obs + S);
    if (act)
      text += csv_row(source, e, t, o, std::vector<float>(act, act + A));
    else
      text += csv_cells(source, e, t, o) + std::string(static_cast<std::size_t>(A), ',') + "\n";  // no action: empty cells
  };
  for (int e = 0; e < E; ++e) {
    envs::Obs obs = e == 0 ? env->reset(options.seed) : env->reset();
    std::copy(obs.begin(), obs.end(), obs0[e].data_ptr<float>());
    for (int t = 0; t + 1 < horizon; ++t) {
      envs::Action a = replay.empty() ? envs::uniform_action(spec, policy) : replay[static_cast<std::size_t>(t)];
      // The env applies an action clipped to its bounds; the model must see the same action.
      for (std::size_t j = 0; j < a.size(); ++j) a[j] = std::clamp(a[j], spec.act_low[j], spec.act_high[j]);
      std::copy(a.begin(), a.end(), actions[e][t].data_ptr<float>());
    }
    // The real path under the same actions, until it terminates.
    for (int t = 0;; ++t) {
      const bool has_action = t + 1 < horizon;
      row("real", e, t, obs.data(), has_action ? actions[e][t].data_ptr<float>() : nullptr);
      if (!has_action) break;
      const auto r = env->step(envs::Action(actions[e][t].data_ptr<float>(), actions[e][t].data_ptr<float>() + A));
      obs = r.obs;
      if (r.terminated || r.truncated) {
        row("real", e, t + 1, obs.data(), nullptr);
        break;
      }
    }
  }
  auto gen = nn::make_generator(Rng::derive(options.seed, "sample.model").next_u64());
  torch::NoGradGuard no_grad;
  const auto st = m.model().standardizer();
  const auto path = st.obs_from_model(m.model().rollout(st.obs_to_model(obs0), st.act_to_model(actions), horizon, gen))
                        .contiguous();  // [E, T, S]
  path.select(1, 0).copy_(obs0);  // t = 0 is the real state itself (no round trip through the scaling)
  for (int e = 0; e < E; ++e)
    for (int t = 0; t < horizon; ++t)
      row("model", e, t, path[e][t].data_ptr<float>(), t + 1 < horizon ? actions[e][t].data_ptr<float>() : nullptr);
  write_file_atomic(options.out, text);
}

}  // namespace ndrl::experiments
