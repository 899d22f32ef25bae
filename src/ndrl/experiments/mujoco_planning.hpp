// Experiment `mujoco-planning` (the paper's Section 3.2, Algorithm 1, Section 4.3, Fig. 5;
// mujoco-pipeline.md §1-§9): SAC with MPC over a learned N-ODE, N-SDE, L-ODE or L-SDE,
// interleaved with continual model training, the model-free SAC, or MBPO, on a stochastic MuJoCo
// env. The loop itself is src/ndrl/loop/ (run state, phases, one driver per method).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "ndrl/loop/run_state.hpp"

namespace ndrl::experiments {

using loop::MujocoPlanningConfig;

// The env's and method's defaults (K = 1000 for swimmer, 1700 otherwise; SAC alpha 0.2 or
// 0.25, MBPO 0.2 everywhere as the code runs it), then the YAML. `env` is an env name or a map
// {name: NAME, <env option>: value, ...}, so `env.fluid_density=1` is an override.
MujocoPlanningConfig resolve_mujoco_planning_config(const YAML::Node& yaml);

// Writes into `out`: config.yaml, log.txt, metrics.csv, eval.csv
// (env_steps,episode,return,length,seed: every evaluation episode), for model-based methods
// predictions.csv (Appendix B: up to 200 validation windows predicted by the latest model next to
// the real ones at 20, 60 and 100% of the window, normalised units, with their energy distance)
// and checkpoints/ (the state after the warm-up and after every epoch, by name, with a
// manifest). Every random stream of an epoch is derived from (seed, epoch), so a run killed at
// any moment and started again continues from its last checkpoint and ends with the same
// numbers as an uninterrupted run.
void run_mujoco_planning(const MujocoPlanningConfig& config, const std::filesystem::path& out);

}  // namespace ndrl::experiments
