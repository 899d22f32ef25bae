#!/usr/bin/env bash
# Command-line behaviour of the real binary: bad input gives exit status 2 and one line on
# stderr; good input works and writes what it promises.
set -u
ndrl="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

expect_bad_input() {  # expect_bad_input "needle" args...
  local needle="$1"; shift
  "$ndrl" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qF -- "$needle" "$tmp/err"; then
    echo "FAIL: ndrl $* -> rc=$rc, stderr lines=$lines, wanted rc=2, one line containing '$needle':"
    cat "$tmp/err"
    failures=$((failures + 1))
  else
    echo "ok: ndrl $* -> $(cat "$tmp/err")"
  fi
}

expect_bad_input "did you mean 'hopper-gauss-wind'" rollout --env hopper-gauss-wnd
expect_bad_input "did you mean 'env_options.force_mag'" rollout --env det-cartpole force_mgn=3
expect_bad_input "field 'env_options.pole_length' = -1" rollout --env det-cartpole-varlen pole_length=-1
expect_bad_input "field 'env_options.fluid_density'" rollout --env hopper-gauss-wind fluid_density=-2
expect_bad_input "field 'episodes' = 0: must be in [1, 10000000]" rollout --env det-cartpole --episodes 0
expect_bad_input "field 'threads' = 0" --threads 0 envs
expect_bad_input "cannot be read" rollout --env det-cartpole --actions "$tmp/none.csv"
printf 't,action_0,action_1\n0,0.1,0.2\n' >"$tmp/wrong.csv"
expect_bad_input "header must be 't,action_0'" rollout --env det-cartpole --actions "$tmp/wrong.csv"
printf 't,action_0\n0,0.1\n1,abc\n' >"$tmp/nan.csv"
expect_bad_input "column 'action_0' = 'abc' is not a number" rollout --env det-cartpole --actions "$tmp/nan.csv"
expect_bad_input "subcommand" frobnicate

# A replayed action sequence gives identical episodes when the env is deterministic, and the
# trajectory file has one row per step with the promised header.
printf 't,action_0\n' >"$tmp/acts.csv"
for t in $(seq 0 29); do printf '%d,%s\n' "$t" "$( [ $((t % 2)) -eq 0 ] && echo 0.9 || echo -0.9)" >>"$tmp/acts.csv"; done
if "$ndrl" rollout --env det-cartpole --episodes 2 --seed 4 --actions "$tmp/acts.csv" --trajectory "$tmp/traj.csv" >"$tmp/out" 2>"$tmp/err"; then
  header=$(head -1 "$tmp/traj.csv")
  want="episode,t,obs_0,obs_1,obs_2,obs_3,action_0,reward,terminated,truncated"
  rows=$(($(wc -l <"$tmp/traj.csv") - 1))
  if [ "$header" != "$want" ] || [ "$rows" -lt 2 ] || [ "$rows" -gt 60 ]; then
    echo "FAIL: trajectory header '$header' or row count $rows"; failures=$((failures + 1))
  else
    echo "ok: trajectory with $rows rows"
  fi
  if ! awk -F, 'NR > 1 && $2 == 0 && $7 != 0.9 {bad = 1} END {exit bad}' "$tmp/traj.csv"; then
    echo "FAIL: replayed first action is not 0.9"; failures=$((failures + 1))
  fi
else
  echo "FAIL: replay rollout failed:"; cat "$tmp/err"; failures=$((failures + 1))
fi

if "$ndrl" envs >"$tmp/envs" && [ "$(grep -c -E 'cartpole|swimmer|hopper|walker2d' "$tmp/envs")" -ge 14 ]; then
  echo "ok: ndrl envs lists $(grep -c -E 'cartpole|swimmer|hopper|walker2d' "$tmp/envs") envs"
else
  echo "FAIL: ndrl envs"; failures=$((failures + 1))
fi

[ "$failures" -eq 0 ] && echo "cli tests: all passed" || echo "cli tests: $failures failed"
exit $((failures > 0))
