#!/usr/bin/env bash
# cartpole-adaptation end to end on a tiny budget (stochastic setting: every policy kind):
# every promised file, sane contents, resume after the last finished cell.
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
args=(data.train_windows=200 data.val_windows=50 data.gan_windows=200 ode_fit.max_epochs=2 ode_fit.val_every=1
      wgan.iterations=5 data.ensemble_transitions=1000 ens_fit.max_epochs=2
      source_loop.n_episodes=2 source_loop.monitor_every=0 source_loop.final_eval_episodes=2
      "pole_lengths=[1.0, 2.4]" target_data.val_windows=20 remap_fit.max_epochs=4 remap_fit.val_every=2
      remap_wgan.iterations=5 ens_adapt_fit.max_epochs=2 inverse.env_steps=300 scratch_transitions=60
      eval_episodes=30 data_efficiency.pole_length=2.4 data_efficiency.large_windows=150)
cfg="$root/configs/cartpole/adaptation-stoch.yaml"
if ! "$ndrl" run "$cfg" --out "$tmp/run" "${args[@]}" >"$tmp/log" 2>&1; then
  fail "run:"; cat "$tmp/log"
fi
for f in config.yaml log.txt metrics.csv adaptation.csv data_efficiency.csv checkpoints/source-models.pt \
         checkpoints/source-ensemble.pt checkpoints/sac-source.pt; do
  [ -s "$tmp/run/$f" ] || fail "$f missing or empty"
done
rows=$(($(wc -l <"$tmp/run/adaptation.csv") - 1))
[ "$rows" -eq 10 ] || fail "adaptation.csv has $rows rows, want 2 pole lengths x 5 policies"
# Returns are lengths of CartPole episodes: within [1, 500]; std >= 0; 30 episodes each.
awk -F, 'NR > 1 && !($5 >= 1 && $5 <= 500 && $6 >= 0 && $7 == 30) {bad = 1} END {exit bad}' \
  "$tmp/run/adaptation.csv" || fail "adaptation.csv has an impossible row"
for p in source ode sde ens scratch; do
  grep -q "^stochastic,2.4,$p,0," "$tmp/run/adaptation.csv" || fail "no row for $p at L = 2.4"
done
de=$(($(wc -l <"$tmp/run/data_efficiency.csv") - 1))
[ "$de" -eq 3 ] || fail "data_efficiency.csv has $de rows, want augmented, scratch-small, scratch-large"
grep -q ",scratch-large,150,3000," "$tmp/run/data_efficiency.csv" || fail "scratch-large is not 150 windows x 20"
grep -q "L=2.4/sde/gan" "$tmp/run/metrics.csv" || fail "metrics.csv lacks the SDE remap's GAN losses"
grep -q "L=2.4/ens/inverse,loss" "$tmp/run/metrics.csv" || fail "metrics.csv lacks the inverse-model loss"
grep -q "^5,L=2.4/sde/remap,train_drift_rollout_mse," "$tmp/run/metrics.csv" ||
  fail "metrics.csv lacks the SDE remap's drift error after its 5 WGAN iterations"

# Resume: a rerun trains nothing; a lost cell is recomputed to the same numbers.
cp "$tmp/run/adaptation.csv" "$tmp/first.csv"
cp "$tmp/run/metrics.csv" "$tmp/first-metrics.csv"
rm "$tmp/run/checkpoints/cells/L2.4-ode.pt"
# A cell an older build finished (its row in cells/<cell>.csv, its metrics beside it) counts as done.
rm "$tmp/run/checkpoints/cells/L1-ode.pt"
grep "^stochastic,1,ode," "$tmp/first.csv" >"$tmp/run/checkpoints/cells/L1-ode.csv"
grep ",L=1/ode[/,]" "$tmp/first-metrics.csv" | sed '1i step,phase,metric,value' >"$tmp/run/checkpoints/cells/L1-ode.metrics.csv"
"$ndrl" run "$cfg" --out "$tmp/run" "${args[@]}" >"$tmp/log2" 2>&1 || { fail "rerun"; cat "$tmp/log2"; }
grep -q "reusing the source policy" "$tmp/run/log.txt" || fail "the rerun trained the source policy again"
[ "$(grep -c 'L=2.4/ode: inverse model' "$tmp/run/log.txt")" -eq 2 ] || fail "the lost cell was not recomputed once"
[ "$(grep -c 'L=1/ode: inverse model' "$tmp/run/log.txt")" -eq 1 ] || fail "a finished cell was recomputed"
cmp -s "$tmp/first.csv" "$tmp/run/adaptation.csv" || fail "the resumed run changed the results"
cmp -s "$tmp/first-metrics.csv" "$tmp/run/metrics.csv" || fail "the resumed run changed metrics.csv"
# A run directory from a build before target_stats existed resumes (this run leaves it at its
# default) and its config.yaml is left as it was.
grep -v "^target_stats:" "$tmp/run/config.yaml" >"$tmp/older.yaml"
cmp -s "$tmp/older.yaml" "$tmp/run/config.yaml" && fail "config.yaml has no target_stats line to drop"
cp "$tmp/older.yaml" "$tmp/run/config.yaml"
"$ndrl" run "$cfg" --out "$tmp/run" "${args[@]}" >"$tmp/log2b" 2>&1 || { fail "resume of an older config:"; cat "$tmp/log2b"; }
cmp -s "$tmp/older.yaml" "$tmp/run/config.yaml" || fail "the older config.yaml was rewritten"
cmp -s "$tmp/first.csv" "$tmp/run/adaptation.csv" || fail "the resume of an older config changed the results"
# Another config in the same directory is refused.
"$ndrl" run "$cfg" --out "$tmp/run" "${args[@]}" eval_episodes=31 >"$tmp/log3" 2>&1
[ $? -eq 2 ] || fail "a different config in the same run directory was not refused with status 2"

if "$ndrl" plot "$tmp/run" >"$tmp/plot" 2>&1; then
  for f in adaptation.png adaptation.pdf data_efficiency.png claims.txt claims.csv adaptation_summary.csv; do
    [ -s "$tmp/run/figures/$f" ] || fail "figure $f missing"
  done
else
  fail "plot:"; cat "$tmp/plot"
fi
[ "$failures" -eq 0 ] && echo "cartpole-adaptation tests: all passed" || echo "cartpole-adaptation tests: $failures failed"
exit $((failures > 0))
