#!/usr/bin/env bash
# ndrl sweep with the local launcher on a tiny 4-cell cartpole-transition sweep: two cells at
# once, a cell that fails (its directory holds another run's config) and one that crashes (its
# ndrl run killed by SIGKILL) without stopping the rest, an interrupted launcher resumed by a
# rerun that skips the finished cells, two launchers sharing one sweep, and `ndrl plot SWEEP_DIR`
# against a hand computation.
set -u
ndrl="$1"; root="$2"
tmp=$(mktemp -d)
launcher=""
cleanup() {
  [ -n "$launcher" ] && kill "$launcher" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
out="$tmp/sweep"
cells="$out/cells"
state() { sed -n 's/^state: //p' "$cells/$1/sweep-status" 2>/dev/null; }
field() { sed -n "s/^$2: //p" "$cells/$1/sweep-status" 2>/dev/null; }
# wait_for SECONDS CONDITION...: polls every 0.1 s
wait_for() {
  local limit=$(($1 * 10)); shift
  for ((i = 0; i < limit; i++)); do "$@" && return 0; sleep 0.1; done
  return 1
}

cat >"$tmp/tiny.yaml" <<EOF
base: $root/configs/cartpole/transition.yaml
overrides:
  data: {train_windows: 300, val_windows: 100, gan_windows: 300, ensemble_transitions: 2000}
  ode_fit: {max_epochs: 3, val_every: 1}
  wgan.iterations: 20
  eval_windows: 40
  bootstrap_resamples: 20
  sample_paths: 10
  ensemble: false
grid: {seed: [0, 1, 2, 3]}
aggregate: {bootstrap_resamples: 200}
EOF

# Bad input: an unknown grid key is caught for every cell before anything runs.
printf 'base: %s\ngrid: {sed: [0, 1]}\n' "$root/configs/cartpole/transition.yaml" >"$tmp/typo.yaml"
"$ndrl" sweep "$tmp/typo.yaml" --out "$tmp/typo" >"$tmp/typo.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "sweep cell 0 (sed=0): unknown config key 'sed'" "$tmp/typo.log" ||
  { fail "typo sweep: rc=$rc"; cat "$tmp/typo.log"; }
[ -e "$tmp/typo" ] && fail "the typo sweep created its directory"

# The shipped sweep files parse and every cell's config validates (a dry run starts nothing).
for f in "$root"/configs/sweeps/*.yaml; do
  (cd "$root" && "$ndrl" sweep "$f" --dry-run --out "$tmp/shipped") >"$tmp/shipped.log" 2>&1 ||
    { fail "$(basename "$f"):"; cat "$tmp/shipped.log"; }
done

"$ndrl" sweep "$tmp/tiny.yaml" --out "$out" --jobs 2 --dry-run >"$tmp/dry.log" 2>&1 || fail "dry run"
for c in 000-seed-0 001-seed-1 002-seed-2 003-seed-3; do grep -q "$c *pending" "$tmp/dry.log" || fail "dry run lacks $c"; done
[ -e "$out" ] && fail "the dry run created the sweep directory"

# --cells: only the named cells run; a bad selection exits 2 before the directory is made.
"$ndrl" sweep "$tmp/tiny.yaml" --out "$tmp/picked" --cells 4 >"$tmp/picked.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "field '--cells' = 4: must be cell indices in \[0, 3\]" "$tmp/picked.log" ||
  { fail "--cells 4: rc=$rc"; cat "$tmp/picked.log"; }
[ -e "$tmp/picked" ] && fail "a bad --cells created the sweep directory"
(cd "$tmp" && "$ndrl" sweep tiny.yaml --out picked --cells 1,3 --jobs 2) >"$tmp/picked.log" 2>&1 ||
  { fail "--cells 1,3"; cat "$tmp/picked.log"; }
for c in 001-seed-1 003-seed-3; do
  [ "$(sed -n 's/^state: //p' "$tmp/picked/cells/$c/sweep-status" 2>/dev/null)" = done ] || fail "--cells 1,3: $c not done"
done
for c in 000-seed-0 002-seed-2; do [ -e "$tmp/picked/cells/$c" ] && fail "--cells 1,3 ran $c"; done

# --cpus: each cell's CPUs for this launch in place of the file's resources.cpus (1 here): the
# default --jobs is cores / cpus, each cell gets min(cpus, cores / jobs) threads, and its run
# records them; the sweep directory keeps the file's resources.
cores=$(nproc)
want_jobs=$((cores / 2 > 0 ? cores / 2 : 1))
want_threads=$((cores / want_jobs < 2 ? cores / want_jobs : 2))
"$ndrl" sweep "$tmp/tiny.yaml" --out "$tmp/cpus" --cells 0 --cpus 2 >"$tmp/cpus.log" 2>&1 ||
  { fail "--cpus 2"; cat "$tmp/cpus.log"; }
grep -q "$want_jobs at a time with $want_threads LibTorch threads each" "$tmp/cpus.log" ||
  { fail "--cpus 2 on $cores cores: want $want_jobs at a time with $want_threads threads"; cat "$tmp/cpus.log"; }
recorded=$(tail -n 1 "$tmp/cpus/cells/000-seed-0/provenance.csv" 2>/dev/null | cut -d, -f5)
[ "$recorded" = "$want_threads" ] || fail "--cpus 2: the cell's run recorded threads '$recorded', want $want_threads"
grep -q "cpus: 1\b" "$tmp/cpus/sweep.yaml" || { fail "--cpus changed the sweep directory's resources"; cat "$tmp/cpus/sweep.yaml"; }

# A sweep launched with a relative --out keeps its configs and names nothing outside itself, so
# it can be moved (or committed) and resumed there, without its sweep file's configs.
cmp -s "$tmp/picked/configs/transition.yaml" "$root/configs/cartpole/transition.yaml" ||
  fail "the sweep directory holds no copy of its config"
leaks=$(grep -rl -F "$tmp" "$tmp/picked")
[ -z "$leaks" ] || fail "files of the sweep directory name where it was made: $leaks"
mkdir -p "$tmp/moved" && mv "$tmp/picked" "$tmp/moved/picked"
(cd "$tmp/moved" && "$ndrl" sweep run-cell picked 0) >"$tmp/moved.log" 2>&1 &&
  [ "$(sed -n 's/^state: //p' "$tmp/moved/picked/cells/000-seed-0/sweep-status" 2>/dev/null)" = done ] ||
  { fail "cell 0 of the moved sweep"; cat "$tmp/moved.log"; }
grep -q "'run' 'picked/configs/transition.yaml'" "$tmp/moved/picked/cells/000-seed-0/stdout.log" ||
  fail "the moved sweep's cell 0 did not run its copy: $(grep '^====' "$tmp/moved/picked/cells/000-seed-0/stdout.log")"

# Cell 3's directory already holds another run: its ndrl run refuses it (exit 2) at run time.
mkdir -p "$cells/003-seed-3"
printf 'experiment: cartpole-transition\nseed: 99\n' >"$cells/003-seed-3/config.yaml"

# Run 1: interrupted with SIGTERM once cell 2 has started.
"$ndrl" sweep "$tmp/tiny.yaml" --out "$out" --jobs 2 >"$tmp/run1.log" 2>&1 &
launcher=$!
both_running() { [ "$(state 000-seed-0)" = running ] && [ "$(state 001-seed-1)" = running ]; }
wait_for 60 both_running || fail "cells 0 and 1 were never running at the same time"
cell2_running() { [ "$(state 002-seed-2)" = running ]; }
wait_for 120 cell2_running || fail "cell 2 never started"
kill -TERM "$launcher"
wait "$launcher"
rc=$?
launcher=""
[ "$rc" -eq 143 ] || fail "interrupted launcher exited $rc, want 143 (128 + SIGTERM)"
[ "$(state 002-seed-2)" = interrupted ] || fail "cell 2 is '$(state 002-seed-2)' after the interruption, want interrupted"
grep -q "stopping" "$tmp/run1.log" || fail "the launcher did not say it stopped"
sleep 0.5
pgrep -f "$out" >/dev/null && fail "processes of the sweep survived the interruption: $(pgrep -af "$out")"
done_before=()
for c in 000-seed-0 001-seed-1; do
  if [ "$(state $c)" = done ]; then done_before+=("$c"); cp "$cells/$c/sweep-status" "$tmp/$c.status"; cp "$cells/$c/stdout.log" "$tmp/$c.log"; fi
done
[ "${#done_before[@]}" -ge 1 ] || fail "no cell finished before the interruption"

# Run 2: skips the finished cells, resumes the interrupted ones, marks cell 3 failed and goes on.
"$ndrl" sweep "$tmp/tiny.yaml" --out "$out" --jobs 2 >"$tmp/run2.log" 2>&1
rc=$?
[ "$rc" -eq 1 ] || { fail "run 2 exited $rc, want 1 (a failed cell)"; cat "$tmp/run2.log"; }
grep -q "1 failed: 003-seed-3" "$tmp/run2.log" || { fail "run 2 does not list the failed cell"; cat "$tmp/run2.log"; }
for c in "${done_before[@]}"; do
  cmp -s "$tmp/$c.status" "$cells/$c/sweep-status" && cmp -s "$tmp/$c.log" "$cells/$c/stdout.log" ||
    fail "finished cell $c was run again"
  grep -q "cell [0-9] ($c) started" "$tmp/run2.log" && fail "run 2 started finished cell $c"
done
for c in 000-seed-0 001-seed-1 002-seed-2; do [ "$(state $c)" = done ] || fail "cell $c is '$(state $c)' after run 2"; done
[ "$(field 002-seed-2 attempt)" = 2 ] || fail "cell 2 attempt $(field 002-seed-2 attempt), want 2 (resumed)"
[ "$(state 003-seed-3)" = failed ] && [ "$(field 003-seed-3 exit_code)" = 2 ] || fail "cell 3: $(cat "$cells/003-seed-3/sweep-status")"
grep -q "holds another config" "$cells/003-seed-3/stdout.log" || fail "cell 3's log lacks its error"
grep -q '^3,cells/003-seed-3,.*,seed=3,failed,2,' "$out/sweep.csv" || { fail "sweep.csv row of cell 3"; cat "$out/sweep.csv"; }
# What is left: the failed cell, at the cost of its finished seeds (the cells differ only in seed).
"$ndrl" sweep status "$out" >"$tmp/status-run2.log" 2>&1
grep -q "^left: about .* of cell time in 1 unfinished cell (" "$tmp/status-run2.log" ||
  fail "sweep status after run 2 does not estimate the failed cell: $(tail -1 "$tmp/status-run2.log")"

# Run 3: cell 3 now runs, and its ndrl run is killed (a crash): marked failed, signal 9.
rm "$cells/003-seed-3/config.yaml"
"$ndrl" sweep "$tmp/tiny.yaml" --out "$out" --jobs 2 >"$tmp/run3.log" 2>&1 &
launcher=$!
child_of_cell3() { pgrep -f -- "--out $cells/003-seed-3" >/dev/null; }
wait_for 30 child_of_cell3 || fail "cell 3's ndrl run never started"
pkill -KILL -f -- "--out $cells/003-seed-3"
wait "$launcher"
rc=$?
launcher=""
[ "$rc" -eq 1 ] || fail "run 3 exited $rc, want 1"
[ "$(state 003-seed-3)" = failed ] && [ "$(field 003-seed-3 signal)" = 9 ] || fail "crashed cell 3: $(cat "$cells/003-seed-3/sweep-status")"
grep -q "killed by signal 9" "$tmp/run3.log" || fail "run 3 does not report the signal"

# Run 4: everything done; a further run has nothing to do.
"$ndrl" sweep "$tmp/tiny.yaml" --out "$out" --jobs 2 >"$tmp/run4.log" 2>&1 || { fail "run 4"; cat "$tmp/run4.log"; }
grep -q "4/4 cells done" "$tmp/run4.log" || fail "run 4: $(tail -1 "$tmp/run4.log")"
"$ndrl" sweep "$tmp/tiny.yaml" --out "$out" >"$tmp/run5.log" 2>&1 && grep -q "(4 done, 0 to run)" "$tmp/run5.log" ||
  fail "run 5 had work to do: $(head -1 "$tmp/run5.log")"
"$ndrl" sweep status "$out" >"$tmp/status.log" 2>&1 && grep -q "4 cells: 4 done" "$tmp/status.log" ||
  { fail "sweep status"; cat "$tmp/status.log"; }
grep -q "^left:" "$tmp/status.log" && fail "a finished sweep has work left: $(grep "^left:" "$tmp/status.log")"
# The sweep file stands for its default directory runs/sweeps/<name> (relative to the working
# directory); without one there the error names it.
mkdir -p "$tmp/wd/runs/sweeps" && ln -s "$out" "$tmp/wd/runs/sweeps/tiny"
(cd "$tmp/wd" && "$ndrl" sweep status "$tmp/tiny.yaml") >"$tmp/status2.log" 2>&1 && grep -q "4 cells: 4 done" "$tmp/status2.log" ||
  { fail "sweep status of the sweep file"; cat "$tmp/status2.log"; }
(cd "$tmp" && "$ndrl" sweep status "$tmp/tiny.yaml") >"$tmp/status3.log" 2>&1
[ $? -eq 2 ] && grep -q "runs/sweeps/tiny" "$tmp/status3.log" || fail "sweep status without a directory: $(cat "$tmp/status3.log")"
# Another sweep in the same directory is refused.
sed 's/seed: \[0, 1, 2, 3\]/seed: [0, 1]/' "$tmp/tiny.yaml" >"$tmp/other.yaml"
"$ndrl" sweep "$tmp/other.yaml" --out "$out" >"$tmp/other.log" 2>&1
[ $? -eq 2 ] && grep -q "holds another sweep" "$tmp/other.log" || fail "another sweep was not refused: $(cat "$tmp/other.log")"

# Two launchers on one sweep at once (two shells, or a local sweep beside Slurm tasks): every
# cell runs exactly once, each launcher skipping what the other has taken.
twin="$tmp/twin"
"$ndrl" sweep "$tmp/tiny.yaml" --out "$twin" --jobs 1 >"$tmp/twin1.log" 2>&1 &
twin1=$!
"$ndrl" sweep "$tmp/tiny.yaml" --out "$twin" --jobs 1 >"$tmp/twin2.log" 2>&1
rc2=$?
wait "$twin1"
rc1=$?
[ "$rc1" -eq 0 ] && [ "$rc2" -eq 0 ] || { fail "twin launchers exited $rc1 and $rc2"; cat "$tmp/twin1.log" "$tmp/twin2.log"; }
for c in 000-seed-0 001-seed-1 002-seed-2 003-seed-3; do
  s=$(sed -n 's/^state: //p' "$twin/cells/$c/sweep-status" 2>/dev/null)
  a=$(sed -n 's/^attempt: //p' "$twin/cells/$c/sweep-status" 2>/dev/null)
  runs=$(grep -c '^==== .* attempt ' "$twin/cells/$c/stdout.log" 2>/dev/null)
  [ "$s" = done ] && [ "$a" = 1 ] && [ "$runs" = 1 ] || fail "twin launchers: cell $c is '$s', attempt '$a', run $runs times"
done
# A cell whose run.lock is held is skipped by run-cell (exit 75), its status untouched.
cp "$twin/cells/000-seed-0/sweep-status" "$tmp/twin0.status"
flock "$twin/cells/000-seed-0/run.lock" "$ndrl" sweep run-cell "$twin" 0 >"$tmp/busy.log" 2>&1
[ $? -eq 75 ] && grep -q "is being run by another process" "$tmp/busy.log" ||
  fail "run-cell on a locked cell: $(cat "$tmp/busy.log")"
cmp -s "$tmp/twin0.status" "$twin/cells/000-seed-0/sweep-status" || fail "run-cell on a locked cell changed its status"

# sweep status on a running cell: its time so far, and the last line its run logged. A stand-in
# process named like run-cell holds the cell, as a live `ndrl sweep run-cell` would.
(exec -a ndrl-sweep-run-cell sleep 600) &
holder=$!
t0=$(date +%s)
cat >"$twin/cells/001-seed-1/sweep-status" <<EOF
state: running
exit_code: 0
signal: 0
host: $(hostname)
pid: $holder
attempt: 2
started_unix: $((t0 - 300))
finished_unix: 0
slurm_job: ""
EOF
printf '[2026-12-14 16:00:00.000] info cell 3/5 done (L = 1.2, ode)\n' >>"$twin/cells/001-seed-1/log.txt"
"$ndrl" sweep status "$twin" >"$tmp/status-running.log" 2>&1
t1=$(date +%s)
row=$(grep '^1  *001-seed-1 ' "$tmp/status-running.log")
case "$row" in
  *" running "*" min  cell 3/5 done (L = 1.2, ode)") ;;
  *) fail "status row of a running cell: '$row', want its time so far and its last log line" ;;
esac
# The time so far, to 0.1 min: 300 s plus however long this took, t1 - t0 (+1 for whole seconds).
minutes=$(printf '%s' "$row" | cut -c74-82 | sed 's/ min$//')
awk -v m="$minutes" -v extra=$((t1 - t0 + 1)) 'BEGIN { exit !(m * 60 >= 300 - 3 && m * 60 <= 300 + extra + 3) }' ||
  fail "running cell's time so far is '$minutes' min, want 300 s to $((300 + t1 - t0 + 1)) s"
kill "$holder" 2>/dev/null
wait "$holder" 2>/dev/null
# Once that process is gone, the cell shows and counts as interrupted, not running.
"$ndrl" sweep status "$twin" >"$tmp/status-gone.log" 2>&1
row=$(grep '^1  *001-seed-1 ' "$tmp/status-gone.log")
case "$row" in
  *" interrupted "*"its process is gone"*) ;;
  *) fail "status row of a cell whose process is gone: '$row'" ;;
esac
grep -q "^4 cells: 3 done 0 running 0 failed 1 interrupted 0 pending$" "$tmp/status-gone.log" ||
  fail "status counts with a cell whose process is gone: $(grep '^4 cells' "$tmp/status-gone.log")"
# Recorded as running on another host (a copy of the sweep): running, and the row says where.
sed -i "s/^host: .*/host: not-$(hostname)/" "$twin/cells/001-seed-1/sweep-status"
"$ndrl" sweep status "$twin" >"$tmp/status-elsewhere.log" 2>&1
row=$(grep '^1  *001-seed-1 ' "$tmp/status-elsewhere.log")
case "$row" in
  *" running "*"running on host not-$(hostname), as its last write says"*) ;;
  *) fail "status row of a cell running on another host: '$row'" ;;
esac

# Aggregation: summary.csv's row for W1 of the N-ODE's x at t=3, recomputed from the four
# cells' distribution_match.csv (mean, population std, IQM of 4 = mean of the middle two).
if "$ndrl" plot "$out" >"$tmp/plot.log" 2>&1; then
  for f in summary.csv curves.csv figures/curve_w1.png figures/curve_w1.pdf figures/curve_energy.png \
    figures/cartpole-transition/distance.png figures/cartpole-transition/claims.txt; do
    [ -s "$out/$f" ] || fail "$f missing"
  done
  values=$(for c in 000-seed-0 001-seed-1 002-seed-2 003-seed-3; do
    awk -F, '$1 == "ode" && $3 == "x" && $4 == 3 {print $6}' "$cells/$c/distribution_match.csv"; done | sort -g)
  row=$(grep '^all,w1/ode/x/t=3,' "$out/summary.csv")
  echo "$values" | awk -v row="$row" '
    {v[NR] = $1; s += $1}
    END {
      split(row, r, ","); m = s / NR; for (i = 1; i <= NR; i++) q += (v[i] - m) ^ 2; sd = sqrt(q / NR)
      iqm = (v[2] + v[3]) / 2
      ok = NR == 4 && r[3] == 4 && (r[4] - m) ^ 2 < 1e-20 && (r[5] - sd) ^ 2 < 1e-20 && (r[6] - iqm) ^ 2 < 1e-20 &&
           r[7] <= r[6] && r[6] <= r[8] && r[7] >= v[1] && r[8] <= v[4]
      if (!ok) { printf "summary row %s, want n=4 mean=%.17g std=%.17g iqm=%.17g\n", row, m, sd, iqm; exit 1 }
    }' || fail "summary.csv does not match the hand computation"
  # The experiment's own claims, over every finished cell (the four seeds together).
  head -1 "$out/figures/cartpole-transition/claims.txt" | grep -q "^cartpole-transition: 4 run(s): " ||
    fail "figures/cartpole-transition/claims.txt: $(head -1 "$out/figures/cartpole-transition/claims.txt")"
  rows=$(($(wc -l <"$out/summary.csv") - 1))
  [ "$rows" -eq 80 ] || fail "summary.csv has $rows rows, want 2 distances x 2 models x 4 dims x 5 times"
else
  fail "plot:"; cat "$tmp/plot.log"
fi

# Several sweeps, the parts of one grid: the experiment's figures over the finished cells of all
# of them (this sweep's 4 and the twin's 3; its cell 1 is not done), in --out and only there.
touch "$tmp/grid-plot.marker"
sleep 1  # whole-second file times: a file the plot writes is newer than the marker
if "$ndrl" plot "$out" "$twin" --out "$tmp/grid-plot" >"$tmp/grid-plot.log" 2>&1; then
  head -1 "$tmp/grid-plot/cartpole-transition/claims.txt" | grep -q "^cartpole-transition: 7 run(s): " ||
    fail "grid plot: $(head -1 "$tmp/grid-plot/cartpole-transition/claims.txt")"
  [ -s "$tmp/grid-plot/cartpole-transition/distance.png" ] || fail "grid plot: no distance.png"
  [ -e "$tmp/grid-plot/summary.csv" ] && fail "grid plot wrote an aggregate"
  written=$(find "$out" "$twin" -newer "$tmp/grid-plot.marker" -type f)
  [ -z "$written" ] || fail "grid plot wrote inside the sweeps: $written"
else
  fail "grid plot:"; cat "$tmp/grid-plot.log"
fi
"$ndrl" plot "$out" "$twin" >"$tmp/grid-noout.log" 2>&1
[ $? -eq 2 ] && grep -q "^ndrl: plot: --out is required with several sweep directories" "$tmp/grid-noout.log" ||
  fail "grid plot without --out: $(cat "$tmp/grid-noout.log")"
"$ndrl" plot "$out" "$cells/000-seed-0" --out "$tmp/grid-mixed" >"$tmp/grid-mixed.log" 2>&1
[ $? -eq 2 ] && grep -q "is not a sweep directory" "$tmp/grid-mixed.log" && [ ! -e "$tmp/grid-mixed" ] ||
  fail "plot of a sweep and a run directory: $(cat "$tmp/grid-mixed.log")"

# scripts/publish-sweep: the published copy holds every file of the sweep but the checkpoints,
# unfinished fits, locks, stdout.log and the plot's own files at the top (drawn on the published
# copy, never replaced by the live directory's), byte for byte; a second copy changes nothing; a
# copy that holds another sweep is refused.
pub="$tmp/published"
mkdir -p "$pub/figures" && echo "the published copy's own plot" >"$pub/figures/curve_w1.png"
if "$root/scripts/publish-sweep" "$out" "$pub" >"$tmp/publish.log" 2>&1; then
  (cd "$out" && find . -type f ! -name '*.pt' ! -name '*.partial' ! -name run.lock ! -name active.lock \
    ! -name stdout.log ! -name '*.tmp-*' ! -path './figures/*' ! -path ./summary.csv ! -path ./curves.csv |
    sort) >"$tmp/want.list"
  [ -s "$out/summary.csv" ] && [ -s "$out/figures/curve_w1.png" ] || fail "publish-sweep: the sweep has no plot to leave out"
  grep -qx "the published copy's own plot" "$pub/figures/curve_w1.png" || fail "publish-sweep replaced the published plot"
  rm -r "$pub/figures"
  (cd "$pub" && find . -type f | sort) >"$tmp/got.list"
  [ "$(find "$out" -name '*.pt' | wc -l)" -ge 1 ] && [ "$(find "$out" -name stdout.log | wc -l)" -ge 1 ] ||
    fail "publish-sweep: the sweep has no checkpoint or stdout.log to leave out"
  cmp -s "$tmp/want.list" "$tmp/got.list" || { fail "publish-sweep copied another set of files"; diff "$tmp/want.list" "$tmp/got.list"; }
  while IFS= read -r f; do cmp -s "$out/$f" "$pub/$f" || fail "publish-sweep: $f differs"; done <"$tmp/want.list"
  "$root/scripts/publish-sweep" "$out" "$pub" 2>&1 | grep -q "^publish-sweep: 0 file(s) " || fail "a second publish copied files"
  mkdir -p "$tmp/other" && echo "name: other" >"$tmp/other/sweep.yaml"
  "$root/scripts/publish-sweep" "$out" "$tmp/other" >"$tmp/publish-other.log" 2>&1
  [ $? -eq 2 ] && grep -q "holds another sweep" "$tmp/publish-other.log" && [ "$(ls "$tmp/other")" = sweep.yaml ] ||
    fail "publish-sweep into another sweep's copy: $(cat "$tmp/publish-other.log")"
else
  fail "publish-sweep: $(cat "$tmp/publish.log")"
fi

# scripts/fig5-grid refuses what it cannot run, with exit status 2 and the value named.
for args in "" "run" "run /no/such/ndrl" "run $ndrl 1m" "run $ndrl 0 0" "run $ndrl 0 2x" "run $ndrl 0 1 x" "run $ndrl 0 1 5:1" "run $ndrl 0 1 3:" "run $ndrl 0 1 3:4,,5" "run $ndrl 0 1 3:4 3:x" "launch" "plot" "plot /no/such/ndrl"; do
  # shellcheck disable=SC2086
  "$root/scripts/fig5-grid" $args >"$tmp/grid.log" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "fig5-grid $args exited $rc, want 2: $(cat "$tmp/grid.log")"
done
"$root/scripts/fig5-grid" run /no/such/ndrl 2>&1 | grep -q "NDRL = /no/such/ndrl: not an executable" ||
  fail "fig5-grid run with a missing binary does not name it"
"$root/scripts/fig5-grid" run "$ndrl" 1m 2>&1 | grep -q "DELAY = 1m: must be a whole number" ||
  fail "fig5-grid run with a bad delay does not name it"
"$root/scripts/fig5-grid" run "$ndrl" 0 0 2>&1 | grep -q "CPUS = 0: must be a whole number of CPUs, 1 or more" ||
  fail "fig5-grid run with 0 CPUs does not name it"
"$root/scripts/fig5-grid" run "$ndrl" 0 1 3:4 3:x 2>&1 | grep -q "T:CELLS = 3:x: must be a tier 1-4" ||
  fail "fig5-grid run with a bad T:CELLS does not name it"
# fig5-grid run NDRL DELAY CPUS T:CELLS...: the listed cells first, one `ndrl sweep` each in the order
# given, then every tier whole. A stand-in NDRL records its arguments (the launcher runs a copy of it).
fake="$tmp/fake-ndrl" calls="$tmp/fake-ndrl.calls"
printf '#!/bin/sh\necho "$*" >>"%s"\n' "$calls" >"$fake" && chmod +x "$fake"
mkdir -p "$tmp/order-live" "$tmp/order-published"
NDRL_LIVE_DIR="$tmp/order-live" NDRL_PUBLISHED_DIR="$tmp/order-published" \
  "$root/scripts/fig5-grid" run "$fake" 0 2 3:12,4-5 1:7 >"$tmp/grid.log" 2>&1 || fail "fig5-grid run with T:CELLS: $(cat "$tmp/grid.log")"
want=$(for c in "3 12" "3 4-5" "1 7"; do
  set -- $c
  echo "sweep configs/sweeps/fig5-tier$1.yaml --out $tmp/order-live/fig5-tier$1 --jobs 1 --cpus 2 --cells $2"
done; for t in 1 2 3 4; do
  echo "sweep configs/sweeps/fig5-tier$t.yaml --out $tmp/order-live/fig5-tier$t --jobs 1 --cpus 2"
done)
[ "$(cat "$calls" 2>/dev/null)" = "$want" ] || fail "fig5-grid run T:CELLS ran, in order: $(cat "$calls" 2>/dev/null)"
"$root/scripts/fig5-grid" status /no/such/ndrl >"$tmp/grid.log" 2>&1
[ $? -eq 2 ] || fail "fig5-grid status with a missing binary did not exit 2: $(cat "$tmp/grid.log")"

# fig5-grid seed: a published tier with no live directory is copied there whole, without what
# `ndrl plot` writes at its top nor the cells' checkpoint folders; a live directory that exists is never touched.
pub="$tmp/grid-published" live="$tmp/grid-live"
mkdir -p "$pub/fig5-tier1/cells/000-a/checkpoints" "$pub/fig5-tier1/figures" "$pub/fig5-tier3"
echo "epochs_done: 2" >"$pub/fig5-tier1/cells/000-a/checkpoints/manifest.yaml"
echo "name: fig5-tier1" >"$pub/fig5-tier1/sweep.yaml"
echo "state: done" >"$pub/fig5-tier1/cells/000-a/sweep-status"
echo "x" >"$pub/fig5-tier1/figures/iqm.png"
echo "x" >"$pub/fig5-tier1/summary.csv"
echo "not a sweep" >"$pub/fig5-tier3/notes.txt"
NDRL_LIVE_DIR="$live" NDRL_PUBLISHED_DIR="$pub" "$root/scripts/fig5-grid" seed >"$tmp/grid.log" 2>&1 ||
  fail "fig5-grid seed failed: $(cat "$tmp/grid.log")"
cmp -s "$pub/fig5-tier1/cells/000-a/sweep-status" "$live/fig5-tier1/cells/000-a/sweep-status" ||
  fail "fig5-grid seed did not copy a cell's status"
[ -e "$live/fig5-tier1/figures" ] || [ -e "$live/fig5-tier1/summary.csv" ] &&
  fail "fig5-grid seed copied the plot's outputs"
[ -e "$live/fig5-tier1/cells/000-a/checkpoints" ] &&
  fail "fig5-grid seed copied a checkpoint manifest whose checkpoints are not published"
[ -e "$live/fig5-tier3" ] && fail "fig5-grid seed made a live tier from a directory with no sweep.yaml"
[ "$(find "$live" -maxdepth 1 -name '.seed-*' | wc -l)" -eq 0 ] || fail "fig5-grid seed left its staging directory"
echo "state: running" >"$live/fig5-tier1/cells/000-a/sweep-status"
NDRL_LIVE_DIR="$live" NDRL_PUBLISHED_DIR="$pub" "$root/scripts/fig5-grid" seed >"$tmp/grid.log" 2>&1
grep -q "state: running" "$live/fig5-tier1/cells/000-a/sweep-status" ||
  fail "fig5-grid seed overwrote a live tier"

[ "$failures" -eq 0 ] && echo "sweep local tests: all passed" || echo "sweep local tests: $failures failed"
exit $((failures > 0))
