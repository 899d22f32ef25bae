// The phases of the MuJoCo pipeline, free functions on the caller's RunState: the warm-up (or
// MBPO's exploration), a model round, an epoch of episodes under an action source with one SAC
// update per step, MBPO's refit-and-rollout and real steps, the evaluation, Appendix B's
// predictions and the end-of-epoch record. Every random stream of an epoch comes from
// (seed, epoch) (epoch_streams), so a run resumed from its checkpoint draws what an
// uninterrupted one draws.
#pragma once

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <chrono>
#include <functional>

#include "ndrl/core/rng.hpp"
#include "ndrl/core/run_dir.hpp"
#include "ndrl/loop/run_state.hpp"

namespace ndrl::loop {

// The energy distance between samples x [N, D] and y [M, D] in the sqrt form of
// core/stats energy_distance (which it equals for D = 1): sqrt(2 E|X - Y| - E|X - X'| - E|Y - Y'|)
// with Euclidean norms and V-statistic means.
double energy_distance(const at::Tensor& x, const at::Tensor& y);

// An epoch's random streams: LibTorch's generator and the buffers' Rng, from (seed, epoch).
struct EpochStreams {
  at::Generator gen;
  Rng rng;
};
EpochStreams epoch_streams(const RunState& state, int epoch);

// mujoco-pipeline.md §1: warmup_train_steps + warmup_val_steps uniform-random steps into the
// model buffers and the running statistics (the model-free SAC gets them as replay data too).
void warm_up(RunState& state);
// MBPO (spec §9.4): mbpo.exploration_steps of the untrained actor's stochastic samples on raw
// observations into the env pool, episodes reset when done.
void explore(RunState& state);

// The models' training round of epoch `epoch` on all windows under the current statistics
// (mujoco-pipeline.md §3.6; FittedModels::train_round).
void model_round(RunState& state, int epoch, at::Generator& gen);

// What chooses an episode's actions.
struct ActionSource {
  // The action [1, A] at step t of the episode for the normalised observation s [1, S].
  std::function<at::Tensor(int t, const at::Tensor& s, const nn::Standardizer& stats, at::Generator& gen)> act;
  // After the real step from s under a (the planner's model filters its state); may be empty.
  std::function<void(const at::Tensor& s, const at::Tensor& a)> after_step;
};
// SAC's stochastic action.
ActionSource policy_actions(RunState& state);
// Algorithm 1's action: MPC over the configured model (a latent start z_0 ~ N(0, I) at t = 0;
// TransitionModel::filter after every real step).
ActionSource planner_actions(RunState& state);

// One epoch of episodes (capped at max_episode_steps and at what is left of epoch_length):
// each step pushes o_t into the statistics, acts, steps the env, stores the transition in the
// replay buffer and, once it holds more than a batch, makes one SAC update on normalised rows.
// The planning methods store each episode's windows for the models. The first episode resets
// the env from (seed, epoch). Logs per episode: train/*, sac/* and plan/* (bf16 comparison).
void run_episodes(RunState& state, const ActionSource& source, int epoch, EpochStreams& streams);

// MBPO's epoch (spec §9.2, §9.4): every retrain_every steps a refit of the ensemble on the env
// pool and a rollout into the model pool; each real step a stochastic actor action and up to
// updates_per_step SAC updates on mixed batches, throttled. Returns the seconds spent fitting.
double run_mbpo_epoch(RunState& state, int epoch, EpochStreams& streams);

// mujoco-pipeline.md §8: eval_episodes of the actor's mean action on observations normalised
// with the current statistics (MBPO: raw), episodes run together, each in its own env seeded
// from (seed, epoch). Adds the rows to eval_rows and eval/* to the metrics; the mean return.
double evaluate(RunState& state, int epoch);

// Appendix B's comparison into dir/predictions.csv: the model's sampled open-loop predictions
// of up to 200 validation windows against the real ones at 20, 60 and 100% of the window.
void write_predictions(RunState& state, const RunDir& dir, at::Generator& gen);

// The end of an epoch: its times into the metrics and the log, epochs_done advanced, and the
// checkpoint saved.
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start);
void finish_epoch(RunState& state, const RunDir& dir, int epoch, Clock::time_point start, double model_s,
                  double mean_return);

}  // namespace ndrl::loop
