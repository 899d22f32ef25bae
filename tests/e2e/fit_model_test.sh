#!/usr/bin/env bash
# fit-model and sample end to end on tiny budgets: every promised file exists and makes sense.
set -u
ndrl="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

small="data.train_windows=600 data.val_windows=200 data.gan_windows=600 data.ensemble_transitions=2000"
for spec in "stoch-cartpole sde $small" "hopper-gauss-wind-no-vel ode" "swimmer-stiff sde" "stoch-cartpole lode $small" \
            "hopper-gauss-wind lsde" "stoch-cartpole ens $small" "hopper-gauss-wind-no-pos ens"; do
  set -- $spec
  env=$1 model=$2; shift 2
  out="$tmp/$env-$model"
  if ! "$ndrl" fit-model --env "$env" --model "$model" --steps 30 --seed 5 --out "$out" "$@" >"$tmp/log" 2>&1; then
    fail "fit-model $env $model:"; cat "$tmp/log"; continue
  fi
  for f in config.yaml metrics.csv log.txt checkpoints/model.pt checkpoints/manifest.yaml; do
    [ -s "$out/$f" ] || fail "$env $model: $f missing or empty"
  done
  head -1 "$out/metrics.csv" | grep -qx "step,phase,metric,value" || fail "$env $model: metrics header"
  case "$model" in
    ode|sde) grep -q ",ode,val_loss," "$out/metrics.csv" || fail "$env $model: no ode val_loss" ;;
    lode|lsde) grep -q ",lode,val_loss," "$out/metrics.csv" || fail "$env $model: no lode val_loss" ;;
    ens) grep -q ",ensemble,holdout_mse," "$out/metrics.csv" || fail "$env $model: no ensemble holdout_mse" ;;
  esac
  case "$model" in sde|lsde) grep -q ",gan,w_distance," "$out/metrics.csv" || fail "$env $model: no gan metrics" ;; esac
  if awk -F, 'NR > 1 && ($4 == "nan" || $4 == "inf" || $4 == "-inf") {bad = 1} END {exit !bad}' "$out/metrics.csv"; then
    fail "$env $model: non-finite metric"
  fi
  # Same command again: the same config resumes into the directory; another config is refused.
  "$ndrl" fit-model --env "$env" --model "$model" --steps 31 --seed 5 --out "$out" "$@" >/dev/null 2>"$tmp/err"
  [ $? -eq 2 ] && grep -q "holds another config" "$tmp/err" || fail "$env $model: a different config was not refused"
  if "$ndrl" sample --model "$out" --episodes 4 --horizon 8 --seed 2 --out "$tmp/s.csv" >"$tmp/log" 2>&1; then
    model_rows=$(grep -c '^model,' "$tmp/s.csv")
    real_rows=$(grep -c '^real,' "$tmp/s.csv")
    [ "$model_rows" -eq 32 ] || fail "$env $model: $model_rows model rows, want 4 x 8"
    [ "$real_rows" -ge 4 ] || fail "$env $model: $real_rows real rows"
    # Each model path starts at its real reset state.
    if ! awk -F, '$3 == 0 {key = $2; v = ""; for (i = 4; i <= NF; i++) v = v "," $i; if ($1 == "real") r[key] = v; else m[key] = v}
                  END {for (k in m) if (m[k] != r[k]) exit 1}' "$tmp/s.csv"; then
      fail "$env $model: model and real paths start apart"
    fi
  else
    fail "sample $env $model:"; cat "$tmp/log"
  fi
  echo "ok: $env $model"
done

"$ndrl" sample --model "$tmp/nothing" --out "$tmp/x.csv" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "holds no trained model" "$tmp/err" || fail "sample of a missing run"
"$ndrl" fit-model --model lsd --out "$tmp/bad" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] || fail "a bad model name must exit 2"

[ "$failures" -eq 0 ] && echo "fit-model tests: all passed" || echo "fit-model tests: $failures failed"
exit $((failures > 0))
