// The three drivers of the MuJoCo pipeline, each its algorithm's loop over the phases of
// loop/phases.hpp. Each resumes from the run directory's checkpoint when there is one, and
// saves one after the warm-up and after every epoch.
#pragma once

#include "ndrl/core/run_dir.hpp"
#include "ndrl/loop/run_state.hpp"

namespace ndrl::loop {

// The paper's Algorithm 1: warm-up; per epoch a model round on every window so far, an epoch
// of MPC-driven episodes with one SAC update per real step, an evaluation of the actor, and the
// model's predictions of validation windows.
void run_mpc(RunState& state, const RunDir& dir);
// The model-free SAC (the code's `mf`): the warm-up's random steps as replay data; per epoch
// an epoch of the actor's stochastic episodes with one update per step, and an evaluation.
void run_sac(RunState& state, const RunDir& dir);
// MBPO (Janner et al., 2019; spec §9): the untrained actor's exploration into the env pool;
// per epoch refits and rollouts every retrain_every steps beside the actor's real steps and
// its updates on mixed batches, and an evaluation.
void run_mbpo(RunState& state, const RunDir& dir);

// The driver of state.config.method.
void run(RunState& state, const RunDir& dir);

}  // namespace ndrl::loop
