// The trained models a run directory holds, loaded as the run saved them: for `ndrl.load_model`
// (the Python API) and anything else that reuses another run's models.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>

#include "ndrl/train/fitted_models.hpp"

namespace ndrl::experiments {

struct RunModels {
  std::unique_ptr<train::FittedModels> models;  // model() is the model the run trained
  std::string env;                              // the env they were fitted on, with its options
  YAML::Node env_options;
  std::filesystem::path file;                   // the checkpoint they came from
};

// `which`: "" for the run's models (fit-model's model; the CartPole experiments' N-SDE with its
// N-ODE drift, or the adaptation's source models; the MuJoCo run's models after its last saved
// epoch), or "ensemble" for the CartPole experiments' Gaussian ensemble. BadInput when the
// directory is not a run directory, holds no such models (yet), or is a model-free SAC run.
RunModels load_run_models(const std::filesystem::path& run_dir, const std::string& which = "");

}  // namespace ndrl::experiments
