// `ndrl run CONFIG`: experiments by name (the config's `experiment:` key).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ndrl/core/config.hpp"
#include "ndrl/core/run_dir.hpp"

namespace ndrl::experiments {

std::vector<std::string> experiment_names();

// A config resolved and checked (defaults, file, overrides; validate()), not yet run.
struct PreparedRun {
  std::string experiment;
  std::filesystem::path dir;  // `out`, or runs/<config file stem>-<seed>
  std::function<void()> run;  // runs the experiment into `dir`
};

// Resolves and validates the config without writing anything: bad input is thrown here, so a
// sweep can check every cell before it starts one.
PreparedRun prepare_experiment(const Config& config, const std::string& out);

// The resolved config (a run directory's config.yaml text) of a config whose `experiment:` key
// names its experiment. Throws BadInput as prepare_experiment does.
std::string resolved_config_text(const YAML::Node& root);

// RunDir::open's reresolve for `experiment`'s run directories: a config.yaml text, resolved as
// this build does (fit-model's config.yaml carries no `experiment:` key; it is implied).
RunDir::Reresolve config_reresolver(const std::string& experiment);

// Keys an experiment has renamed (mujoco-planning's window and warm-up steps moved under
// `data.`, as every other experiment has them). A config that uses an old key is BadInput
// naming the new one; a run directory's stored config.yaml is migrated (config_reresolver), so
// runs started before the rename still resume.
void refuse_renamed_keys(const YAML::Node& yaml, const std::string& experiment);
YAML::Node migrate_renamed_keys(const YAML::Node& yaml, const std::string& experiment);

// prepare_experiment, then run. Returns the run directory.
std::filesystem::path run_experiment(const Config& config, const std::string& out);

}  // namespace ndrl::experiments
