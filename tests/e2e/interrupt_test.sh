#!/usr/bin/env bash
# SIGTERM and SIGINT during a run: one line on stderr, exit 143 / 130, no temporary file left,
# a write in progress finished first, and the same command rerun ends with the results of an
# uninterrupted run.
set -u
# Job control: without it a background job starts with SIGINT ignored, and ndrl keeps it so.
set -m
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

args=(data.train_windows=300 data.val_windows=100 data.gan_windows=300 ode_fit.max_epochs=20 ode_fit.val_every=5
      wgan.iterations=200 eval_windows=20 bootstrap_resamples=10 sample_paths=5 data.ensemble_transitions=2000
      ens_fit.max_epochs=5)
# Command lines, not functions: a function in the background is a subshell, which would get the
# signal instead of ndrl. The interrupted runs log only warnings, so that stderr holds the line.
run=("$ndrl" --threads 1 run "$root/configs/cartpole/transition.yaml" "${args[@]}")
quiet_run=("$ndrl" --threads 1 --log-level warn run "$root/configs/cartpole/transition.yaml" "${args[@]}")
results="metrics.csv distribution_match.csv paths.csv"
"${run[@]}" --out "$tmp/whole" >"$tmp/whole.log" 2>&1 || { fail "uninterrupted run:"; tail -5 "$tmp/whole.log"; }

# interrupted WHAT RC WANT_RC OUT: the interrupted run's end, then its rerun's results.
interrupted() {
  local what=$1 rc=$2 want=$3 out=$4 left
  [ "$rc" -eq "$want" ] || fail "$what: exit $rc, want $want"
  [ "$(wc -l <"$out.stderr")" -eq 1 ] &&
    grep -Eq "^ndrl: interrupted at $out(, [^;]+)?; rerun the same command to continue$" "$out.stderr" ||
    fail "$what: stderr is not the one line: $(cat "$out.stderr")"
  left=$(find "$out" -name '*.tmp-*')
  [ -z "$left" ] || fail "$what left temporaries: $left"
  "${run[@]}" --out "$out" >"$out.rerun.log" 2>&1 || { fail "$what: the rerun failed:"; tail -5 "$out.rerun.log"; return; }
  for f in $results; do cmp -s "$tmp/whole/$f" "$out/$f" || fail "$what: $f differs from the uninterrupted run's"; done
  echo "$what: $(cat "$out.stderr")"
}

for sig in TERM INT; do
  out="$tmp/$sig"
  "${quiet_run[@]}" --out "$out" >"$out.stdout" 2>"$out.stderr" &
  pid=$!
  # The run has started once it logs; it trains for seconds after that.
  for _ in $(seq 1 1200); do [ -e "$out/log.txt" ] && break; sleep 0.05; done
  [ -e "$out/log.txt" ] || fail "SIG$sig: the run never started its log"
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  pid=""
  if [ "$rc" -eq 0 ]; then
    fail "SIG$sig: the run finished before the signal (make it longer)"; continue
  fi
  interrupted "SIG$sig" "$rc" "$([ "$sig" = TERM ] && echo 143 || echo 130)" "$out"
done

# A SIGTERM inside a write (the test hook, at the write of checkpoints/models.pt, the first fit's):
# the write is finished before the process ends, so the rerun reuses the fit.
out="$tmp/in-write"
NDRL_TEST_KILL_AT_WRITE_OF=models.pt NDRL_TEST_KILL_SIGNAL=15 "${quiet_run[@]}" --out "$out" >"$out.stdout" 2>"$out.stderr"
rc=$?
[ -s "$out/checkpoints/models.pt" ] || fail "SIGTERM in a write: the write was not finished"
interrupted "SIGTERM in a write" "$rc" 143 "$out"
grep -q "reusing the trained models in .*models.pt" "$out/log.txt" || fail "SIGTERM in a write: the rerun fitted again"

[ "$failures" -eq 0 ] && echo "interrupt tests: all passed" || echo "interrupt tests: $failures failed"
exit $((failures > 0))
