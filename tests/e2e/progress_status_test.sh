#!/usr/bin/env bash
# Progress and `ndrl status`: off a terminal, plain progress lines without control characters
# (stderr and log.txt); on a terminal (script(1) gives the run a pty), a live line redrawn in
# place while log.txt keeps plain lines; --quiet, none on the console; and `ndrl status` on a
# finished, an empty, a running and a killed run directory.
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# Plain lines every 0.2 s instead of every 30 s, so that a run of seconds writes some.
export NDRL_PROGRESS_EVERY=0.2

cfg="$root/configs/cartpole/transition.yaml"
small="data.train_windows=300 data.val_windows=100 data.gan_windows=300 ode_fit.max_epochs=20 ode_fit.val_every=5
       wgan.iterations=300 eval_windows=20 bootstrap_resamples=10 sample_paths=5 data.ensemble_transitions=2000 ens_fit.max_epochs=5"
# control FILE: whether FILE holds a carriage return or an escape.
control() { LC_ALL=C grep -q "$(printf '[\r\033]')" "$1"; }

# Not a terminal.
# shellcheck disable=SC2086
"$ndrl" --threads 1 run "$cfg" $small --out "$tmp/plain" >"$tmp/plain.out" 2>"$tmp/plain.err" ||
  { fail "plain run failed"; tail -5 "$tmp/plain.err"; }
control "$tmp/plain.err" && fail "stderr off a terminal holds control characters"
control "$tmp/plain/log.txt" && fail "log.txt holds control characters"
grep -Eq "gan \(WGAN-GP\): [0-9]+/300 iterations .*ETA" "$tmp/plain.err" || fail "no plain progress line on stderr"
grep -Eq "ode fit: [0-9]+/20 epochs" "$tmp/plain/log.txt" || fail "no plain progress line in log.txt"

# A terminal: the live line is rewritten in place (carriage return, erase to the end of line).
script -qfec "$ndrl --threads 1 run $cfg $(echo $small) --out $tmp/tty" "$tmp/tty.typescript" >/dev/null ||
  fail "run on a terminal failed"
grep -q "$(printf '\r')gan (WGAN-GP): " "$tmp/tty.typescript" || fail "no live line on a terminal"
grep -q "$(printf '\033')\[K" "$tmp/tty.typescript" || fail "the live line is not erased to the end of the line"
control "$tmp/tty/log.txt" && fail "log.txt of a terminal run holds control characters"
grep -Eq "gan \(WGAN-GP\): [0-9]+/300 iterations .*ETA" "$tmp/tty/log.txt" || fail "log.txt of a terminal run lacks the plain lines"

# --quiet on a terminal: no progress on the console, plain lines in log.txt.
script -qfec "$ndrl --threads 1 --quiet run $cfg $(echo $small) --out $tmp/quiet" "$tmp/quiet.typescript" >/dev/null ||
  fail "--quiet run failed"
grep -q "ETA" "$tmp/quiet.typescript" && fail "--quiet printed progress"
grep -q "ETA" "$tmp/quiet/log.txt" || fail "--quiet: log.txt lacks the plain lines"

# status: finished.
"$ndrl" status "$tmp/plain" >"$tmp/s.out" 2>&1 || fail "status of a finished run: exit $?"
grep -Eq "^state +finished$" "$tmp/s.out" || fail "finished run: $(cat "$tmp/s.out")"
grep -Eq "^experiment +cartpole-transition, config .*transition.yaml, seed 0$" "$tmp/s.out" || fail "finished run's experiment line: $(cat "$tmp/s.out")"

# status: empty (and missing) directories, one line and exit 2.
mkdir "$tmp/empty"
for d in "$tmp/empty" "$tmp/missing"; do
  "$ndrl" status "$d" >"$tmp/e.out" 2>"$tmp/e.err"; rc=$?
  [ "$rc" -eq 2 ] || fail "status of $d: exit $rc, want 2"
  [ "$(wc -l <"$tmp/e.err")" -eq 1 ] && [ ! -s "$tmp/e.out" ] || fail "status of $d: not one line: $(cat "$tmp/e.err" "$tmp/e.out")"
done

# status: a sweep directory points to `ndrl sweep status`.
mkdir "$tmp/sweep" && touch "$tmp/sweep/sweep.yaml"
"$ndrl" status "$tmp/sweep" >"$tmp/e.out" 2>"$tmp/e.err"; rc=$?
[ "$rc" -eq 2 ] && grep -q "is a sweep directory: \`ndrl sweep status" "$tmp/e.err" || fail "status of a sweep directory: exit $rc: $(cat "$tmp/e.err")"

# status: running, then killed.
# shellcheck disable=SC2086
"$ndrl" --threads 1 run "$cfg" $small wgan.iterations=10000000 --out "$tmp/long" >"$tmp/long.log" 2>&1 &
pid=$!
for _ in $(seq 1200); do  # until its GAN phase has a rate (at most 10 min on a busy machine)
  grep -q "phase_eta_s" "$tmp/long/status.yaml" 2>/dev/null && grep -q "^phase: gan" "$tmp/long/status.yaml" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.5
done
"$ndrl" status "$tmp/long" >"$tmp/r.out" 2>&1 || fail "status of a running run: exit $?"
grep -Eq "^state +running \(pid $pid on " "$tmp/r.out" || fail "running run: $(cat "$tmp/r.out")"
grep -Eq "^at +.*phase \"gan \(WGAN-GP\)\" at [0-9,]+/10,000,000 iterations" "$tmp/r.out" || fail "running run's phase: $(cat "$tmp/r.out")"
grep -Eq "^rate +[0-9.]+ iterations/s" "$tmp/r.out" || fail "running run's rate: $(cat "$tmp/r.out")"
grep -Eq "^ETA +phase [0-9]" "$tmp/r.out" || fail "running run's ETA: $(cat "$tmp/r.out")"
# shellcheck disable=SC2086
"$ndrl" --threads 1 run "$cfg" $small wgan.iterations=10000000 --out "$tmp/long" >"$tmp/second.out" 2>&1; rc=$?
[ "$rc" -eq 2 ] && grep -q "is in use by another process" "$tmp/second.out" || fail "a second run of the same directory: exit $rc: $(cat "$tmp/second.out")"
kill -KILL "$pid"; wait "$pid" 2>/dev/null; pid=""
"$ndrl" status "$tmp/long" >"$tmp/k.out" 2>&1 || fail "status of a killed run: exit $?"
grep -Eq "^state +stopped \(its process ended without finishing" "$tmp/k.out" || fail "killed run: $(cat "$tmp/k.out")"
grep -q "^ETA" "$tmp/k.out" && fail "a killed run has no ETA: $(cat "$tmp/k.out")"

[ "$failures" -eq 0 ] && echo "progress and status: all checks passed"
exit $((failures > 0))
