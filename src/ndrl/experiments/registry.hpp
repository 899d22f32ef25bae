// `ndrl run CONFIG`: experiments by name (the config's `experiment:` key).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ndrl/core/config.hpp"

namespace ndrl::experiments {

std::vector<std::string> experiment_names();

// Resolves the config (defaults, file, overrides), picks the run directory (`out`, or
// runs/<config file stem>-<seed>) and runs the experiment. Returns the run directory.
std::filesystem::path run_experiment(const Config& config, const std::string& out);

}  // namespace ndrl::experiments
