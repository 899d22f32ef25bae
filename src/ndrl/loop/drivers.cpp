#include "ndrl/loop/drivers.hpp"

#include "ndrl/core/interrupt.hpp"
#include "ndrl/core/progress.hpp"
#include "ndrl/loop/phases.hpp"

namespace ndrl::loop {

namespace {

// Restores the checkpoint or runs `start` and checkpoints it.
// The run is planned in epochs (its whole-run ETA), counting those a resume restored.
template <class Start>
void resume_or_start(RunState& s, const RunDir& dir, Start&& start) {
  if (!restore_checkpoint(s, dir)) {
    const Activity warming("warm-up");
    start(s);
    save_checkpoint(s, dir);
  }
  progress::plan_run("epoch", s.config.epochs, s.progress.epochs_done);
}

Activity epoch_activity(const RunState& s, int epoch) {
  return Activity("epoch " + std::to_string(epoch + 1) + " of " + std::to_string(s.config.epochs));
}

}  // namespace

void run_mpc(RunState& s, const RunDir& dir) {
  resume_or_start(s, dir, warm_up);
  const ActionSource mpc = planner_actions(s);
  for (int i = s.progress.epochs_done; i < s.config.epochs; ++i) {
    const auto in_epoch = epoch_activity(s, i);
    const auto start = Clock::now();
    auto streams = epoch_streams(s, i);
    model_round(s, i, streams.gen);
    const double model_s = seconds_since(start);
    run_episodes(s, mpc, i, streams);
    const double mean_return = evaluate(s, i);
    write_predictions(s, dir, streams.gen);
    finish_epoch(s, dir, i, start, model_s, mean_return);
  }
}

void run_sac(RunState& s, const RunDir& dir) {
  resume_or_start(s, dir, warm_up);
  const ActionSource actor = policy_actions(s);
  for (int i = s.progress.epochs_done; i < s.config.epochs; ++i) {
    const auto in_epoch = epoch_activity(s, i);
    const auto start = Clock::now();
    auto streams = epoch_streams(s, i);
    run_episodes(s, actor, i, streams);
    const double mean_return = evaluate(s, i);
    finish_epoch(s, dir, i, start, 0.0, mean_return);
  }
}

void run_mbpo(RunState& s, const RunDir& dir) {
  resume_or_start(s, dir, explore);
  for (int i = s.progress.epochs_done; i < s.config.epochs; ++i) {
    const auto in_epoch = epoch_activity(s, i);
    const auto start = Clock::now();
    auto streams = epoch_streams(s, i);
    const double fit_s = run_mbpo_epoch(s, i, streams);
    const double mean_return = evaluate(s, i);
    finish_epoch(s, dir, i, start, fit_s, mean_return);
  }
}

void run(RunState& s, const RunDir& dir) {
  if (s.config.method == Method::sac)
    run_sac(s, dir);
  else if (s.config.mbpo_method())
    run_mbpo(s, dir);
  else
    run_mpc(s, dir);
}

}  // namespace ndrl::loop
