// `ndrl run CONFIG`: experiments by name (the config's `experiment:` key).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ndrl/core/config.hpp"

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

// prepare_experiment, then run. Returns the run directory.
std::filesystem::path run_experiment(const Config& config, const std::string& out);

}  // namespace ndrl::experiments
