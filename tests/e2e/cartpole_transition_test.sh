#!/usr/bin/env bash
# cartpole-transition end to end on a tiny budget: every promised file, sane contents, resume.
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
args=(data.train_windows=300 data.val_windows=100 data.gan_windows=300 ode_fit.max_epochs=3 ode_fit.val_every=1
      wgan.iterations=20 eval_windows=40 bootstrap_resamples=20 sample_paths=10 data.ensemble_transitions=2000
      ens_fit.max_epochs=3)
if ! "$ndrl" run "$root/configs/cartpole/transition.yaml" --out "$tmp/run" "${args[@]}" >"$tmp/log" 2>&1; then
  fail "run:"; cat "$tmp/log"
fi
for f in config.yaml log.txt metrics.csv checkpoints/models.pt checkpoints/ensemble.pt paths.csv distribution_match.csv; do
  [ -s "$tmp/run/$f" ] || fail "$f missing or empty"
done
rows=$(($(wc -l <"$tmp/run/distribution_match.csv") - 1))
[ "$rows" -eq 60 ] || fail "distribution_match.csv has $rows rows, want 3 models x 4 dims x 5 times"
# Intervals contain the estimates; distances are non-negative.
awk -F, 'NR > 1 && !($7 <= $6 && $6 <= $8 && $6 >= 0 && $11 <= $10 && $10 <= $12) {bad = 1} END {exit bad}' \
  "$tmp/run/distribution_match.csv" || fail "an interval misses its estimate"
paths=$(grep -c '^real,' "$tmp/run/paths.csv")
[ "$paths" -eq 800 ] || fail "paths.csv has $paths real rows, want 40 x 20"
# A rerun reuses the models (no new training) and rewrites the same results.
cp "$tmp/run/distribution_match.csv" "$tmp/first.csv"
"$ndrl" run "$root/configs/cartpole/transition.yaml" --out "$tmp/run" "${args[@]}" >"$tmp/log2" 2>&1 || fail "rerun"
grep -q "reusing the trained models" "$tmp/run/log.txt" || fail "the rerun trained again"
cmp -s "$tmp/first.csv" "$tmp/run/distribution_match.csv" || fail "the rerun changed the results"
if "$ndrl" plot "$tmp/run" >"$tmp/plot" 2>&1; then
  for f in hist_x_dot.png hist_x_dot.pdf paths_x_dot.png distance.png claims.txt claims.csv; do
    [ -s "$tmp/run/figures/$f" ] || fail "figure $f missing"
  done
else
  fail "plot:"; cat "$tmp/plot"
fi
[ "$failures" -eq 0 ] && echo "cartpole-transition tests: all passed" || echo "cartpole-transition tests: $failures failed"
exit $((failures > 0))
