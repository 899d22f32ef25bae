#!/usr/bin/env bash
# `ndrl plot` on hostile input. A run directory (and an --out) whose name holds shell syntax, a
# quote, `;`, `$(touch PWNED)` and a newline, plots like any other and runs nothing. A run without
# its results, an --out that cannot be written, a corrupt config.yaml, a directory that is not a
# run directory or does not exist: exit status 2, one line on stderr, nothing left behind.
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

# Bad input: exit 2, one line naming the culprit, and the directories involved stay as they were.
expect_bad_input() {  # expect_bad_input "needle" args...
  local needle="$1"; shift
  "$ndrl" "$@" >"$logs/out" 2>"$logs/err"
  local rc=$? lines
  lines=$(wc -l <"$logs/err")
  if [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" "$logs/err"; then
    fail "ndrl $* -> rc=$rc, stderr lines=$lines, wanted rc=2, one line containing '$needle':"; cat "$logs/err"
  else
    echo "ok: ndrl $* -> $(cat "$logs/err")"
  fi
}
cases="$tmp/cases"
mkdir -p "$cases/unfinished" "$cases/header-only" "$cases/corrupt" "$cases/not-a-run" "$cases/bad-experiment" "$cases/readonly"
cp "$hostile/config.yaml" "$cases/unfinished/"
# A run whose result files hold only their headers (killed between writing them and any row).
cp "$hostile/config.yaml" "$cases/header-only/"
for f in paths.csv distribution_match.csv; do head -1 "$hostile/$f" >"$cases/header-only/$f"; done
printf 'experiment: [cartpole-transition\nseed: 0\n' >"$cases/corrupt/config.yaml"
printf 'experiment: ../../../../tmp/evil\n' >"$cases/bad-experiment/config.yaml"
touch "$cases/a-file"
chmod 555 "$cases/readonly"
snapshot() { find "$tmp" -path "$logs" -prune -o -print | sort; }
snapshot >"$logs/before"

expect_bad_input "'$cases/unfinished' has no paths.csv yet (the run has not finished)" plot "$cases/unfinished"
expect_bad_input "'$cases/header-only' has no rows in paths.csv yet (only its header; the run has not finished)" \
  plot "$cases/header-only"
expect_bad_input "'$cases/corrupt/config.yaml'" plot "$cases/corrupt"
expect_bad_input "experiment '../../../../tmp/evil' must be one of" plot "$cases/bad-experiment"
expect_bad_input "'$cases/not-a-run' is not a run directory (no config.yaml)" plot "$cases/not-a-run"
expect_bad_input "'$cases/missing' does not exist" plot "$cases/missing"
expect_bad_input "'$cases/a-file' is not a directory" plot "$cases/a-file"
expect_bad_input "field '--out' = /proc/ndrl-figures: must be a directory that can be created and written (no directory can be made in '/proc'" \
  plot "$hostile" --out /proc/ndrl-figures
expect_bad_input "field '--out' = $cases/a-file/figures: must be a directory that can be created and written ('$cases/a-file' is not a directory)" \
  plot "$hostile" --out "$cases/a-file/figures"
if [ "$(id -u)" -ne 0 ]; then  # root writes into a mode 555 directory
  expect_bad_input "field '--out' = $cases/readonly/figures: must be a directory that can be created and written" plot "$hostile" --out "$cases/readonly/figures"
fi
snapshot >"$logs/after"
cmp -s "$logs/before" "$logs/after" || { fail "bad input left files behind:"; diff "$logs/before" "$logs/after"; }
chmod 755 "$cases/readonly"

pwned=$(find "$tmp" -name PWNED)
[ -z "$pwned" ] || fail "an injected command ran: $pwned"
[ "$pwned_before" -eq 1 ] || [ ! -e "$tmpdir/PWNED" ] || fail "an injected command ran: $tmpdir/PWNED"
[ "$failures" -eq 0 ] && echo "plot hostile-input tests: all passed" || echo "plot hostile-input tests: $failures failed"
exit $((failures > 0))
