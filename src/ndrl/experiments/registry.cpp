#include "ndrl/experiments/registry.hpp"

#include "ndrl/core/error.hpp"
#include "ndrl/experiments/cartpole_adaptation.hpp"
#include "ndrl/experiments/cartpole_policy_in_model.hpp"
#include "ndrl/experiments/cartpole_transition.hpp"
#include "ndrl/experiments/fit_model.hpp"
#include "ndrl/experiments/mujoco_planning.hpp"

namespace ndrl::experiments {

namespace {

// One experiment resolved: its run directory's config.yaml text, the seed that names a default
// run directory, and the run itself.
struct Resolved {
  std::string text;
  std::uint64_t seed = 0;
  std::function<void(const std::filesystem::path&)> run;
};

template <class C>
Resolved resolved(C c, std::uint64_t seed, void (*run)(const C&, const std::filesystem::path&)) {
  std::string text = resolved_yaml_text(c);
  return {std::move(text), seed, [c = std::move(c), run](const std::filesystem::path& dir) { run(c, dir); }};
}

// The four experiments whose config nests the fit-model keys under `fit:`.
template <class C, C (*Resolve)(const YAML::Node&), void (*Run)(const C&, const std::filesystem::path&)>
Resolved with_fit_seed(const YAML::Node& root) {
  auto c = Resolve(root);
  return resolved(c, c.fit.seed, Run);
}

Resolved fit_model_entry(const YAML::Node& root) {  // fit-model's own keys are the config's top level
  YAML::Node rest = YAML::Clone(root);
  rest.remove("experiment");
  auto c = resolve_fit_model_config(rest);
  return resolved(c, c.seed, &run_fit_model);
}

struct Entry {
  const char* name;
  Resolved (*resolve)(const YAML::Node& root);  // root holds the `experiment:` key
};

// The experiments, in the order `--help` lists them.
const Entry kExperiments[] = {
    {"cartpole-transition",
     &with_fit_seed<CartpoleTransitionConfig, resolve_cartpole_transition_config, run_cartpole_transition>},
    {"cartpole-policy-in-model", &with_fit_seed<CartpolePolicyInModelConfig, resolve_cartpole_policy_in_model_config,
                                                run_cartpole_policy_in_model>},
    {"cartpole-adaptation",
     &with_fit_seed<CartpoleAdaptationConfig, resolve_cartpole_adaptation_config, run_cartpole_adaptation>},
    {"mujoco-planning", &with_fit_seed<MujocoPlanningConfig, resolve_mujoco_planning_config, run_mujoco_planning>},
    {"fit-model", &fit_model_entry},
};

const Entry& find_experiment(const std::string& name) {
  for (const auto& e : kExperiments)
    if (name == e.name) return e;
  throw_unknown_name("experiment", name, experiment_names());
}

}  // namespace

std::vector<std::string> experiment_names() {
  std::vector<std::string> names;
  for (const auto& e : kExperiments) names.emplace_back(e.name);
  return names;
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
  Resolved r = find_experiment(name).resolve(root);
  const auto source = std::filesystem::path(config.source());
  std::filesystem::path dir;
  if (!out.empty())
    dir = out;
  else if (name == "mujoco-planning")  // configs/mujoco/<setting>/<method>.yaml -> runs/<setting>-<method>-<seed>
    dir = std::filesystem::path("runs") /
          (source.parent_path().filename().string() + "-" + source.stem().string() + "-" + std::to_string(r.seed));
  else
    dir = std::filesystem::path("runs") / (source.stem().string() + "-" + std::to_string(r.seed));
  return {name, dir, [run = std::move(r.run), dir] { run(dir); }};
}

std::string resolved_config_text(const YAML::Node& root) {
  const std::string name = root["experiment"] && root["experiment"].IsScalar() ? root["experiment"].Scalar() : "";
  return find_experiment(name).resolve(root).text;
}

namespace {

struct Renamed {
  const char* experiment;
  const char* old_key;  // top level
  const char* section;  // the new key is section.old_key
};

const Renamed kRenamed[] = {
    {"mujoco-planning", "window", "data"},
    {"mujoco-planning", "warmup_train_steps", "data"},
    {"mujoco-planning", "warmup_val_steps", "data"},
};

}  // namespace

void refuse_renamed_keys(const YAML::Node& yaml, const std::string& experiment) {
  if (!yaml || !yaml.IsMap()) return;
  for (const auto& r : kRenamed)
    if (experiment == r.experiment && yaml[r.old_key])
      throw BadInput(std::string("field '") + r.old_key + "' is now '" + r.section + "." + r.old_key + "' (" +
                     experiment + ", as in every experiment); rename it");
}

YAML::Node migrate_renamed_keys(const YAML::Node& yaml_in, const std::string& experiment) {
  YAML::Node yaml = YAML::Clone(yaml_in);
  if (!yaml.IsMap()) return yaml;
  for (const auto& r : kRenamed)
    if (experiment == r.experiment && yaml[r.old_key]) {
      if (!yaml[r.section] || !yaml[r.section].IsMap()) yaml[r.section] = YAML::Node(YAML::NodeType::Map);
      yaml[r.section][r.old_key] = yaml[r.old_key];
      yaml.remove(r.old_key);
    }
  return yaml;
}

RunDir::Reresolve config_reresolver(const std::string& experiment) {
  return [experiment](const std::string& existing) {
    YAML::Node root = migrate_renamed_keys(load_yaml_text(existing, "config.yaml"), experiment);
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
