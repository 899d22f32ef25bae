#include "ndrl/experiments/registry.hpp"

#include "ndrl/core/error.hpp"
#include "ndrl/experiments/cartpole_adaptation.hpp"
#include "ndrl/experiments/cartpole_policy_in_model.hpp"
#include "ndrl/experiments/cartpole_transition.hpp"
#include "ndrl/experiments/fit_model.hpp"
#include "ndrl/experiments/mujoco_planning.hpp"

namespace ndrl::experiments {

std::vector<std::string> experiment_names() {
  return {"cartpole-transition", "cartpole-policy-in-model", "cartpole-adaptation", "mujoco-planning", "fit-model"};
}

PreparedRun prepare_experiment(const Config& config, const std::string& out) {
  const YAML::Node& root = config.root();
  if (!root["experiment"] || !root["experiment"].IsScalar())
    throw BadInput("config '" + config.source() + "' names no experiment (add `experiment: NAME`; known: " +
                   [] {
                     std::string s;
                     for (const auto& n : experiment_names()) s += (s.empty() ? "" : ", ") + n;
                     return s;
                   }() + ")");
  const std::string name = root["experiment"].Scalar();
  auto run_dir = [&](std::uint64_t seed) {
    if (!out.empty()) return std::filesystem::path(out);
    return std::filesystem::path("runs") / (std::filesystem::path(config.source()).stem().string() + "-" + std::to_string(seed));
  };
  if (name == "cartpole-transition") {
    const auto c = resolve_cartpole_transition_config(root);
    const auto dir = run_dir(c.fit.seed);
    return {name, dir, [c, dir] { run_cartpole_transition(c, dir); }};
  }
  if (name == "cartpole-policy-in-model") {
    const auto c = resolve_cartpole_policy_in_model_config(root);
    const auto dir = run_dir(c.fit.seed);
    return {name, dir, [c, dir] { run_cartpole_policy_in_model(c, dir); }};
  }
  if (name == "cartpole-adaptation") {
    const auto c = resolve_cartpole_adaptation_config(root);
    const auto dir = run_dir(c.fit.seed);
    return {name, dir, [c, dir] { run_cartpole_adaptation(c, dir); }};
  }
  if (name == "mujoco-planning") {
    const auto c = resolve_mujoco_planning_config(root);
    // configs/mujoco/<setting>/<method>.yaml -> runs/<setting>-<method>-<seed>
    const auto source = std::filesystem::path(config.source());
    const auto dir = !out.empty() ? std::filesystem::path(out)
                                  : std::filesystem::path("runs") / (source.parent_path().filename().string() + "-" +
                                                                     source.stem().string() + "-" + std::to_string(c.fit.seed));
    return {name, dir, [c, dir] { run_mujoco_planning(c, dir); }};
  }
  if (name == "fit-model") {
    YAML::Node rest = YAML::Clone(root);
    rest.remove("experiment");
    const auto c = resolve_fit_model_config(rest);
    const auto dir = run_dir(c.seed);
    return {name, dir, [c, dir] { run_fit_model(c, dir); }};
  }
  throw_unknown_name("experiment", name, experiment_names());
}

std::string resolved_config_text(const YAML::Node& root) {
  const std::string name = root["experiment"] && root["experiment"].IsScalar() ? root["experiment"].Scalar() : "";
  if (name == "cartpole-transition") return resolved_yaml_text(resolve_cartpole_transition_config(root));
  if (name == "cartpole-policy-in-model") return resolved_yaml_text(resolve_cartpole_policy_in_model_config(root));
  if (name == "cartpole-adaptation") return resolved_yaml_text(resolve_cartpole_adaptation_config(root));
  if (name == "mujoco-planning") return resolved_yaml_text(resolve_mujoco_planning_config(root));
  if (name == "fit-model") {
    YAML::Node rest = YAML::Clone(root);
    rest.remove("experiment");
    return resolved_yaml_text(resolve_fit_model_config(rest));
  }
  throw_unknown_name("experiment", name, experiment_names());
}

RunDir::Reresolve config_reresolver(const std::string& experiment) {
  return [experiment](const std::string& existing) {
    YAML::Node root = YAML::Load(existing);
    if (!root["experiment"]) root["experiment"] = experiment;
    return resolved_config_text(root);
  };
}

std::filesystem::path run_experiment(const Config& config, const std::string& out) {
  const PreparedRun prepared = prepare_experiment(config, out);
  prepared.run();
  return prepared.dir;
}

}  // namespace ndrl::experiments
