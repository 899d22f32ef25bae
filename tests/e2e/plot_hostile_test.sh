#!/usr/bin/env bash
# `ndrl plot` on hostile input. A run directory (and an --out) whose name holds shell syntax, a
# quote, `;`, `$(touch PWNED)` and a newline, plots like any other and runs nothing.
set -u
ndrl=$(realpath "$1"); root=$(realpath "$2")  # absolute: the test runs from its own folder
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# ndrl runs from inside $tmp, so whatever an injected command would create lands where this looks.
cd "$tmp" || exit 1
logs="$tmp/logs"
mkdir "$logs"
tmpdir="${TMPDIR:-/tmp}"
[ -e "$tmpdir/PWNED" ] && pwned_before=1 || pwned_before=0

hostile="$tmp/it's; \$(touch PWNED)
run"
args=(data.train_windows=300 data.val_windows=100 data.gan_windows=300 ode_fit.max_epochs=3 ode_fit.val_every=1
      wgan.iterations=20 eval_windows=40 bootstrap_resamples=20 sample_paths=10 ensemble=false)
"$ndrl" run "$root/configs/cartpole/transition.yaml" --out "$hostile" "${args[@]}" >"$logs/run.log" 2>&1 || { fail "run:"; cat "$logs/run.log"; }
if "$ndrl" plot "$hostile" >"$logs/plot.log" 2>&1; then
  for f in hist_x_dot.png hist_x_dot.pdf paths_x_dot.png distance.png claims.txt claims.csv; do
    [ -s "$hostile/figures/$f" ] || fail "figure $f missing"
  done
  echo "ok: plot of a run directory named $(printf %q "$hostile")"
else
  fail "plot:"; cat "$logs/plot.log"
fi
out="$tmp/figures'; \$(touch PWNED); echo '"
if "$ndrl" plot "$hostile" --out "$out" >"$logs/plot-out.log" 2>&1; then
  [ -s "$out/distance.png" ] || fail "--out $(printf %q "$out"): distance.png missing"
  echo "ok: plot --out $(printf %q "$out")"
else
  fail "plot --out:"; cat "$logs/plot-out.log"
fi

pwned=$(find "$tmp" -name PWNED)
[ -z "$pwned" ] || fail "an injected command ran: $pwned"
[ "$pwned_before" -eq 1 ] || [ ! -e "$tmpdir/PWNED" ] || fail "an injected command ran: $tmpdir/PWNED"
[ "$failures" -eq 0 ] && echo "plot hostile-input tests: all passed" || echo "plot hostile-input tests: $failures failed"
exit $((failures > 0))
