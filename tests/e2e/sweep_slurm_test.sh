#!/usr/bin/env bash
# ndrl sweep --launcher slurm against a real single-node Slurm cluster that this script starts
# on localhost (munged, slurmctld, slurmd from Debian's munge and slurm-wlm, all state in a
# temporary folder, stopped on exit): a 4-cell tiny cartpole-transition sweep as one job array,
# submitted held (so `sweep status` sees it queued however slowly it looks), released, run to
# completion, every cell's outputs checked. Where the cluster cannot run here (not
# root, packages missing, a daemon refuses) it says why and exits 77 (ctest: skipped).
set -u
ndrl="$1"; root="$2"
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "starting slurmd needs root"
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel scontrol; do
  command -v "$tool" >/dev/null || skip "$tool is missing (scripts/install-deps installs slurm-wlm and munge)"
done

tmp=$(mktemp -d)
pids=()
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && scancel --quiet --user=root 2>/dev/null
  for pidfile in "$tmp/run/slurmd.pid" "$tmp/run/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
  done
  sleep 1
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
logs() { tail -n 20 "$tmp"/log/*.log "$tmp/munge/munged.log" 2>/dev/null; }

mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/run" "$tmp/log"
chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" --bits=1024 --force >/dev/null 2>&1 ||
  skip "mungekey could not create a key"
chmod 600 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --key-file="$tmp/munge/munge.key" --socket="$socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/seed" --force >/dev/null 2>&1 ||
  { logs; skip "munged does not start here"; }

host=$(hostname -s)
port=$((20000 + $$ % 20000))
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=ndrltest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" >/dev/null 2>&1 || { logs; skip "slurmctld does not start here"; }
slurmd -f "$SLURM_CONF" >/dev/null 2>&1 || { logs; skip "slurmd does not start here"; }
for ((i = 0; i < 60; i++)); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %t 2>/dev/null | grep -q idle || { sinfo; logs; skip "the Slurm node never became idle"; }
echo "slurm cluster up on $host (ports $port, $((port + 1)))"

out="$tmp/sweep"
cat >"$tmp/tiny.yaml" <<EOF
name: slurm-tiny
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
resources: {cpus: 1, mem: 200M, time: "00:10:00", max_parallel: 2}
EOF

# The generated script, written without submitting and checked by the controller.
"$ndrl" sweep "$tmp/tiny.yaml" --launcher slurm --out "$out" --dry-run >"$tmp/dry.log" 2>&1 || { fail "dry run"; cat "$tmp/dry.log"; }
script="$out/slurm/array.sbatch"
grep -q '^#SBATCH --array=0-3%2$' "$script" || fail "script array line: $(grep array "$script")"
[ -e "$out/slurm/job_id" ] && fail "the dry run submitted"
sbatch --test-only "$script" >"$tmp/test-only.log" 2>&1 && grep -q "to start at" "$tmp/test-only.log" ||
  { fail "sbatch --test-only refused the script:"; cat "$tmp/test-only.log"; }
# --cells: the array covers only the selected cells.
"$ndrl" sweep "$tmp/tiny.yaml" --launcher slurm --out "$out" --cells 1,3 --dry-run >"$tmp/dry13.log" 2>&1 ||
  { fail "dry run --cells 1,3"; cat "$tmp/dry13.log"; }
grep -q '^#SBATCH --array=0-1%2$' "$script" || fail "--cells 1,3 array line: $(grep array "$script")"
[ "$(tr '\n' ' ' <"$out/slurm/array.cells")" = "1 3 " ] || fail "--cells 1,3 array.cells: $(cat "$out/slurm/array.cells")"
# --cpus: the tasks ask for that many CPUs and run with as many threads; the file's stays in sweep.yaml.
"$ndrl" sweep "$tmp/tiny.yaml" --launcher slurm --out "$out" --cpus 3 --dry-run >"$tmp/dry-cpus.log" 2>&1 ||
  { fail "dry run --cpus 3"; cat "$tmp/dry-cpus.log"; }
grep -q '^#SBATCH --cpus-per-task=3$' "$script" && grep -q 'SLURM_CPUS_PER_TASK:-3' "$script" ||
  fail "--cpus 3: $(grep -i cpus "$script")"
grep -q "cpus: 1$" "$out/sweep.yaml" || fail "--cpus 3 changed sweep.yaml: $(grep cpus "$out/sweep.yaml")"

# The array is submitted held: this sbatch (Slurm 22.05) reads no SBATCH_HOLD, so an `sbatch`
# first on ndrl's PATH adds --hold to the real one. Until `scontrol release` the job stays
# PENDING, whatever the machine's load, so the checks of a queued job below cannot race it.
mkdir "$tmp/bin"
printf '#!/bin/sh\nexec %q --hold "$@"\n' "$(command -v sbatch)" >"$tmp/bin/sbatch"
chmod +x "$tmp/bin/sbatch"
PATH="$tmp/bin:$PATH" "$ndrl" sweep "$tmp/tiny.yaml" --launcher slurm --out "$out" >"$tmp/submit.log" 2>&1 ||
  { fail "submit"; cat "$tmp/submit.log"; }
job=$(cat "$out/slurm/job_id" 2>/dev/null)
[ -n "$job" ] && grep -q "submitted Slurm job $job: 4 array tasks" "$tmp/submit.log" || fail "no job id recorded: $(cat "$tmp/submit.log")"
# A second submission while the job is queued is refused.
"$ndrl" sweep "$tmp/tiny.yaml" --launcher slurm --out "$out" >"$tmp/again.log" 2>&1
[ $? -eq 2 ] && grep -q "still queued or running" "$tmp/again.log" || { fail "resubmission while queued:"; cat "$tmp/again.log"; }
# sweep status shows squeue's view of every held task, the cells themselves not started.
"$ndrl" sweep status "$out" >"$tmp/held.log" 2>&1 || { fail "sweep status of the held job"; cat "$tmp/held.log"; }
[ "$(grep -c "slurm PENDING" "$tmp/held.log")" -eq 4 ] && grep -q "4 cells: 0 done 0 running 0 failed 0 interrupted 4 pending" "$tmp/held.log" ||
  { fail "sweep status of the held job does not show 4 pending cells, slurm PENDING:"; cat "$tmp/held.log"; squeue -r -j "$job"; }
scontrol release "$job" || fail "scontrol release $job"

for ((i = 0; i < 480; i++)); do
  "$ndrl" sweep status "$out" >"$tmp/status.log" 2>&1
  grep -q "4 cells: 4 done" "$tmp/status.log" && [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  grep -qE " [1-9][0-9]* failed" "$tmp/status.log" && break
  sleep 0.5
done
grep -q "4 cells: 4 done" "$tmp/status.log" || { fail "the sweep did not finish:"; cat "$tmp/status.log"; logs; cat "$out"/slurm/*.out; }
for c in 000-seed-0 001-seed-1 002-seed-2 003-seed-3; do
  d="$out/cells/$c"
  grep -q '^state: done' "$d/sweep-status" || fail "$c: $(cat "$d/sweep-status")"
  task=$(sed -n "s/^slurm_job: ${job}_//p" "$d/sweep-status")
  [ -n "$task" ] && [ -s "$out/slurm/${job}_${task}.out" ] || fail "$c has no Slurm task log (slurm_job $(sed -n 's/^slurm_job: //p' "$d/sweep-status"))"
  for f in config.yaml log.txt metrics.csv checkpoints/models.pt paths.csv distribution_match.csv stdout.log; do
    [ -s "$d/$f" ] || fail "$c: $f missing"
  done
  rows=$(($(wc -l <"$d/distribution_match.csv") - 1))
  [ "$rows" -eq 40 ] || fail "$c: distribution_match.csv has $rows rows, want 2 models x 4 dims x 5 times"
  grep -q "^seed: ${c: -1}$" "$d/config.yaml" || fail "$c: config.yaml has the wrong seed"
done
"$ndrl" sweep "$tmp/tiny.yaml" --launcher slurm --out "$out" >"$tmp/resubmit.log" 2>&1 && grep -q "all 4 cells are done" "$tmp/resubmit.log" ||
  fail "resubmitting a finished sweep: $(cat "$tmp/resubmit.log")"
"$ndrl" plot "$out" >"$tmp/plot.log" 2>&1 && grep -q '^all,w1/ode/x/t=3,4,' "$out/summary.csv" || { fail "plot"; cat "$tmp/plot.log"; }

[ "$failures" -eq 0 ] && echo "sweep slurm tests: all passed" || echo "sweep slurm tests: $failures failed"
exit $((failures > 0))
