#!/usr/bin/env bash
# A kill inside every file write: for a tiny run of each experiment, NDRL_TEST_KILL_AT_WRITE=N
# makes the run SIGKILL itself in its N-th atomic write (temporary file complete, not renamed),
# for N = 1, 2, ... until a run has fewer writes than N and completes. The same command rerun
# without it must remove the temporary and end with the metrics and results of an uninterrupted
# run, byte for byte (metrics.csv less its wall-clock rows).
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# mujoco-planning's time phase (epoch_seconds, model_seconds, seconds_per_1000_steps) is the only
# metric that differs between two uninterrupted runs.
untimed() { grep -v '^[0-9]*,time,' "$1"; }

# The tiny runs below make 9 to 19 writes here; their status.yaml (rewritten at most once a
# second at a phase's start) makes a few more on a slower machine. One still killed at write 80
# writes without end.
max_writes=80

# A fit-model run's result is its model, whose checkpoint bytes differ between two runs (LibTorch
# writes a random serialization id): it is compared by the paths it samples.
sample() {
  "$ndrl" --threads 1 sample --model "$1" --episodes 3 --horizon 6 --seed 2 --out "$1/samples.csv" >/dev/null 2>&1
}

# check NAME "RESULT FILES" COMMAND...: COMMAND gets --out DIR appended.
check() {
  local name=$1 results=$2
  shift 2
  local ref="$tmp/$name-ref"
  if ! "$@" --out "$ref" >"$ref.log" 2>&1; then
    fail "$name: the uninterrupted run failed:"; tail -5 "$ref.log"; return
  fi
  [ "$name" = fit-model ] && sample "$ref"
  local n rc out f left failed_before=$failures
  for ((n = 1; n <= max_writes; n++)); do
    out="$tmp/$name-$n"
    { NDRL_TEST_KILL_AT_WRITE=$n "$@" --out "$out" >"$out.killed.log" 2>&1; rc=$?; } 2>/dev/null  # no "Killed" notice
    [ "$rc" -eq 0 ] && break  # fewer than n writes: every write has been hit
    if [ "$rc" -ne 137 ]; then
      fail "$name: the run to be killed at write $n exited $rc, want 137 (SIGKILL):"; tail -5 "$out.killed.log"; return
    fi
    [ -n "$(find "$out" -name '*.tmp-*')" ] || fail "$name: the kill at write $n left no temporary file"
    if ! "$@" --out "$out" >"$out.log" 2>&1; then
      fail "$name: the rerun after a kill at write $n failed:"; tail -5 "$out.log"; continue
    fi
    left=$(find "$out" -name '*.tmp-*')
    [ -z "$left" ] || fail "$name: the rerun after a kill at write $n left $left"
    [ "$name" = fit-model ] && sample "$out"
    if ! cmp -s <(untimed "$ref/metrics.csv") <(untimed "$out/metrics.csv"); then
      fail "$name: metrics.csv after a kill at write $n differs" \
        "($(wc -l <"$out/metrics.csv") lines, want $(wc -l <"$ref/metrics.csv"))"
    fi
    for f in $results; do
      cmp -s "$ref/$f" "$out/$f" || fail "$name: $f after a kill at write $n differs"
    done
    rm -rf "$out"
  done
  [ "$n" -gt "$max_writes" ] && fail "$name: still killed at write $max_writes"
  [ "$failures" -eq "$failed_before" ] && echo "ok: $name, killed at each of its $((n - 1)) writes"
}

cartpole=(data.train_windows=100 data.val_windows=40 data.gan_windows=100 ode_fit.max_epochs=2 ode_fit.val_every=1
          wgan.iterations=5 data.ensemble_transitions=500 ens_fit.max_epochs=2)
sac=(sac.hidden=32)
check cartpole-transition "distribution_match.csv paths.csv" \
  "$ndrl" --threads 1 run "$root/configs/cartpole/transition.yaml" "${cartpole[@]}" eval_windows=20 bootstrap_resamples=10 \
  sample_paths=5
check cartpole-policy-in-model "returns.csv summary.csv" \
  "$ndrl" --threads 1 run "$root/configs/cartpole/policy-in-model.yaml" "${cartpole[@]}" "${sac[@]}" "policies=[sde]" \
  loop.n_episodes=3 loop.max_env_steps=120 loop.max_episode_steps=50 loop.monitor_every=2 loop.monitor_episodes=1 \
  loop.final_eval_episodes=2
check cartpole-adaptation "adaptation.csv" \
  "$ndrl" --threads 1 run "$root/configs/cartpole/adaptation-stoch.yaml" "${cartpole[@]}" "${sac[@]}" \
  "pole_lengths=[2.4]" "policies=[source, ode]" source_loop.n_episodes=2 source_loop.max_env_steps=80 \
  source_loop.max_episode_steps=50 source_loop.monitor_every=0 source_loop.final_eval_episodes=2 target_data.windows=20 \
  target_data.val_windows=10 remap_fit.max_epochs=2 remap_fit.val_every=1 inverse.env_steps=100 eval_episodes=3 \
  data_efficiency.enabled=false
check mujoco-planning "eval.csv predictions.csv" \
  "$ndrl" --threads 1 run "$root/configs/mujoco/hopper/ode.yaml" epochs=1 epoch_length=30 max_episode_steps=20 \
  data.warmup_train_steps=60 data.warmup_val_steps=30 eval_episodes=2 planning.population=8 planning.horizon=2 ode_fit.max_epochs=1 \
  sac.batch=8 "${sac[@]}" env.fluid_density=1
check fit-model "samples.csv" \
  "$ndrl" --threads 1 fit-model --env stoch-cartpole --model sde --steps 5 --seed 1 data.train_windows=100 \
  data.val_windows=40 data.gan_windows=100

[ "$failures" -eq 0 ] && echo "kill-at-write tests: all passed" || echo "kill-at-write tests: $failures failed"
exit $((failures > 0))
