#!/usr/bin/env bash
# cartpole-policy-in-model end to end on a tiny budget: every promised file, returns within
# the 500 cap, resume after the finished policies, figures.
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
args=(data.train_windows=300 data.val_windows=100 data.gan_windows=300 ode_fit.max_epochs=3 ode_fit.val_every=1
      wgan.iterations=20 data.ensemble_transitions=2000 ens_fit.max_epochs=2 loop.n_episodes=3 loop.monitor_every=2
      loop.monitor_episodes=2 loop.final_eval_episodes=5)
if ! "$ndrl" run "$root/configs/cartpole/policy-in-model.yaml" --out "$tmp/run" "${args[@]}" >"$tmp/log" 2>&1; then
  fail "run:"; tail -5 "$tmp/log"
fi
for f in config.yaml log.txt metrics.csv returns.csv summary.csv checkpoints/models.pt checkpoints/ensemble.pt \
         checkpoints/sac-oracle.pt checkpoints/sac-ode.pt checkpoints/sac-sde.pt checkpoints/sac-ens.pt; do
  [ -s "$tmp/run/$f" ] || fail "$f missing or empty"
done
rows=$(($(wc -l <"$tmp/run/returns.csv") - 1))
[ "$rows" -eq 20 ] || fail "returns.csv has $rows rows, want 4 policies x 5 episodes"
awk -F, 'NR > 1 && !($3 >= 1 && $3 <= 500 && $3 == $4) {bad = 1} END {exit bad}' "$tmp/run/returns.csv" ||
  fail "a CartPole return is outside [1, 500] or differs from its length"
[ "$(($(wc -l <"$tmp/run/summary.csv") - 1))" -eq 4 ] || fail "summary.csv rows"
"$ndrl" run "$root/configs/cartpole/policy-in-model.yaml" --out "$tmp/run" "${args[@]}" >"$tmp/log2" 2>&1 || fail "rerun"
[ "$(grep -c 'reusing the finished result' "$tmp/run/log.txt")" -eq 4 ] || fail "the rerun retrained a finished policy"
"$ndrl" plot "$tmp/run" >"$tmp/plot" 2>&1 || { fail "plot:"; cat "$tmp/plot"; }
for f in returns.png claims.txt claims.csv; do [ -s "$tmp/run/figures/$f" ] || fail "figure $f missing"; done
[ "$failures" -eq 0 ] && echo "cartpole-policy-in-model tests: all passed" || echo "cartpole-policy-in-model tests: $failures failed"
exit $((failures > 0))
