#include "ndrl/experiments/run_models.hpp"

#include "ndrl/core/config.hpp"
#include "ndrl/core/error.hpp"
#include "ndrl/core/files.hpp"
#include "ndrl/envs/registry.hpp"
#include "ndrl/experiments/cartpole_adaptation.hpp"
#include "ndrl/experiments/cartpole_policy_in_model.hpp"
#include "ndrl/experiments/cartpole_transition.hpp"
#include "ndrl/experiments/fit_model.hpp"
#include "ndrl/experiments/mujoco_planning.hpp"
#include "ndrl/experiments/registry.hpp"
#include "ndrl/nn/resume.hpp"

namespace ndrl::experiments {

namespace {

// Where the models sit in a run directory: the steps (nn/resume.hpp) and the step's name.
struct Located {
  train::FitModelConfig fit;
  std::filesystem::path steps_dir;
  std::string step;
};

Located cartpole_models(train::FitModelConfig fit, const std::filesystem::path& steps_dir, bool ensemble,
                        const char* models_step, const char* ensemble_step) {
  if (ensemble) fit.model = train::ModelKind::ens;
  return {fit, steps_dir, ensemble ? ensemble_step : models_step};
}

std::filesystem::path checkpoints_of(const std::filesystem::path& run_dir, const std::string& other_run) {
  return (other_run.empty() ? run_dir : std::filesystem::path(other_run)) / "checkpoints";
}

}  // namespace

RunModels load_run_models(const std::filesystem::path& run_dir, const std::string& which) {
  const auto config_file = run_dir / "config.yaml";
  if (!std::filesystem::is_regular_file(config_file))
    throw BadInput("load_model: '" + run_dir.string() + "' is not a run directory (no config.yaml)");
  if (!which.empty() && which != "ensemble")
    throw_bad_value("which", which, "must be empty (the run's models) or ensemble");
  const bool ensemble = which == "ensemble";
  const YAML::Node stored = load_yaml_file(config_file);
  const std::string experiment =
      stored["experiment"] && stored["experiment"].IsScalar() ? stored["experiment"].Scalar() : "fit-model";
  YAML::Node root = migrate_renamed_keys(stored, experiment);  // a run started before a key was renamed
  if (experiment == "fit-model") root.remove("experiment");
  const auto checkpoints = run_dir / "checkpoints";
  Located at;
  if (experiment == "fit-model") {
    if (ensemble) throw BadInput("load_model: a fit-model run holds one model; leave `which` empty");
    at = {resolve_fit_model_config(root), checkpoints, "model"};
  } else if (experiment == "cartpole-transition") {
    at = cartpole_models(resolve_cartpole_transition_config(root).fit, checkpoints, ensemble, "models", "ensemble");
  } else if (experiment == "cartpole-policy-in-model") {
    const auto c = resolve_cartpole_policy_in_model_config(root);
    at = cartpole_models(c.fit, checkpoints_of(run_dir, c.models_from), ensemble, "models", "ensemble");
  } else if (experiment == "cartpole-adaptation") {
    const auto c = resolve_cartpole_adaptation_config(root);
    at = cartpole_models(c.fit, checkpoints_of(run_dir, c.sources_from), ensemble, "source-models", "source-ensemble");
  } else if (experiment == "mujoco-planning") {
    const auto c = resolve_mujoco_planning_config(root);
    if (c.method == loop::Method::sac) throw BadInput("load_model: '" + run_dir.string() + "' is a model-free SAC run");
    if (ensemble && c.method != loop::Method::mbpo)
      throw BadInput("load_model: '" + run_dir.string() + "' has no ensemble (only MBPO runs do; leave `which` empty)");
    const auto manifest = checkpoints / "manifest.yaml";
    if (!std::filesystem::exists(manifest))
      throw BadInput("load_model: '" + run_dir.string() + "' has finished no epoch yet (no " + manifest.string() + ")");
    const YAML::Node m = load_yaml_file(manifest);
    if (!m["models"] || !m["models"].IsScalar())
      throw BadInput("load_model: '" + manifest.string() + "' names no models file");
    at = {c.fit, checkpoints, std::filesystem::path(m["models"].Scalar()).stem().string()};
  } else {
    throw_unknown_name("experiment", experiment, experiment_names());
  }
  const nn::ResumeDir steps(at.steps_dir);
  if (!steps.done(at.step))
    throw BadInput("load_model: '" + steps.file(at.step).string() + "' does not exist (the run has not trained these models yet)");
  const auto env = envs::make_env(at.fit.env, at.fit.env_options, 0);
  RunModels r;
  r.models = std::make_unique<train::FittedModels>(at.fit, env->spec());
  steps.restore(at.step, r.models->checkpoint());
  r.env = at.fit.env;
  r.env_options = at.fit.env_options;
  r.file = steps.file(at.step);
  return r;
}

}  // namespace ndrl::experiments
