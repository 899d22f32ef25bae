#!/usr/bin/env bash
# mujoco-planning end to end on a tiny budget: every method on stochastic hopper writes its
# promised files; a run killed mid-way and restarted ends with the same evaluation returns as
# an uninterrupted run.
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
tiny=(epochs=2 epoch_length=60 max_episode_steps=40 data.warmup_train_steps=120 data.warmup_val_steps=60 eval_episodes=3
      planning.population=24 planning.horizon=3 ode_fit.max_epochs=2 wgan.iterations=4 wgan.later_iterations=2
      sac.batch=16 env.fluid_density=1 mbpo.exploration_steps=100 mbpo.retrain_every=20 mbpo.rollout_batch=200
      mbpo.min_pool=50 mbpo.updates_per_step=2 ens_fit.max_epochs=2)
for m in sac ode sde lode lsde mbpo; do
  if ! "$ndrl" run "$root/configs/mujoco/hopper/$m.yaml" --out "$tmp/$m" "${tiny[@]}" >"$tmp/$m.log" 2>&1; then
    fail "$m:"; tail -5 "$tmp/$m.log"; continue
  fi
  for f in config.yaml log.txt metrics.csv eval.csv checkpoints/manifest.yaml; do
    [ -s "$tmp/$m/$f" ] || fail "$m: $f missing or empty"
  done
  # 2 evaluations of 3 episodes at 60 and 120 counted env steps.
  rows=$(awk -F, 'NR > 1' "$tmp/$m/eval.csv" | wc -l)
  [ "$rows" -eq 6 ] || fail "$m: eval.csv has $rows rows, want 6"
  awk -F, 'NR > 1 && !($1 == 60 || $1 == 120) {bad = 1} END {exit bad}' "$tmp/$m/eval.csv" || fail "$m: eval steps"
  grep -q "phase: done" "$tmp/$m/checkpoints/manifest.yaml" || fail "$m: manifest not done"
  grep -q ',eval,mean_return,' "$tmp/$m/metrics.csv" || fail "$m: no eval metric"
  [ "$m" = sac ] || grep -q ',time,seconds_per_1000_steps,' "$tmp/$m/metrics.csv" || fail "$m: no timing metric"
done
grep -q ',gan,critic_loss,' "$tmp/lsde/metrics.csv" || fail "lsde: no GAN losses"
grep -q ',lode,val_loss,' "$tmp/lode/metrics.csv" || fail "lode: no ELBO validation loss"
# MBPO's ensemble refits inside the epoch count as its model training (they once logged as ~0 s).
awk -F, '$3 == "model_seconds" {n++; if ($4 < 0.001) bad = 1} END {exit bad || n != 2}' "$tmp/mbpo/metrics.csv" ||
  fail "mbpo: model_seconds does not time the ensemble refits"

# Kill and resume: the same command after SIGKILL continues from the last checkpoint.
# provenance.csv says "resumed" only of a start that went on from a checkpoint: the uninterrupted
# run begins beside a stray state file (an epoch killed before its manifest), which it does not
# go on from; the killed run's second start does.
long=("${tiny[@]}" epochs=4)
mkdir -p "$tmp/whole/checkpoints" && echo torn >"$tmp/whole/checkpoints/state-9.pt"
"$ndrl" run "$root/configs/mujoco/hopper/sde.yaml" --out "$tmp/whole" "${long[@]}" >"$tmp/whole.log" 2>&1 || fail "whole run"
"$ndrl" run "$root/configs/mujoco/hopper/sde.yaml" --out "$tmp/killed" "${long[@]}" >"$tmp/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  grep -q "epochs_done: 2" "$tmp/killed/checkpoints/manifest.yaml" 2>/dev/null && break
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
grep -q "phase: done" "$tmp/killed/checkpoints/manifest.yaml" && fail "the run finished before it was killed"
"$ndrl" run "$root/configs/mujoco/hopper/sde.yaml" --out "$tmp/killed" "${long[@]}" >"$tmp/resumed.log" 2>&1 || fail "resume"
grep -Eq "resuming after epoch [23] " "$tmp/killed/log.txt" || fail "the rerun did not resume from a mid-run checkpoint"
cmp -s "$tmp/whole/eval.csv" "$tmp/killed/eval.csv" || { fail "resumed eval.csv differs from the uninterrupted run"; diff "$tmp/whole/eval.csv" "$tmp/killed/eval.csv" | head; }
[ "$(grep -c ',eval,mean_return,' "$tmp/killed/metrics.csv")" -eq 4 ] || fail "resumed metrics.csv does not hold 4 evaluations"
resumed_column() { awk -F, 'NR > 1 {printf "%s ", $NF}' "$1/provenance.csv"; }
[ "$(resumed_column "$tmp/whole")" = "no " ] || fail "whole run's provenance resumed column: $(resumed_column "$tmp/whole"), want: no"
[ "$(resumed_column "$tmp/killed")" = "no yes " ] || fail "killed run's provenance resumed column: $(resumed_column "$tmp/killed"), want: no yes"

# All six methods on one panel, with the claims of spec §14 checked on them.
if "$ndrl" plot "$tmp"/{sac,ode,sde,lode,lsde,mbpo} --out "$tmp/figures" >"$tmp/plot" 2>&1; then
  for f in learning_curve.png claims.txt claims.csv; do [ -s "$tmp/figures/$f" ] || fail "figure $f missing"; done
  grep -q "needs fewer env steps than SAC" "$tmp/figures/claims.txt" || fail "claims.txt has no SAC comparison"
  grep -q "energy distance" "$tmp/figures/claims.txt" || fail "claims.txt has no model-quality comparison"
  grep -q "MBPO [0-9.]* s = [0-9.]*x SAC \[[0-9.]* s\]" "$tmp/figures/claims.txt" ||
    fail "claims.txt has no whole-epoch and stepping wall time for MBPO"
else
  fail "plot:"; cat "$tmp/plot"
fi
[ "$failures" -eq 0 ] && echo "mujoco-planning tests: all passed" || echo "mujoco-planning tests: $failures failed"
exit $((failures > 0))
