#!/usr/bin/env python3
"""Runs the bad-input table (tests/bad_inputs.tsv) against the real ndrl binary.

Each row gives the expected exit status, a fragment of the expected message and the arguments.
A row expecting exit 2 passes when ndrl exits 2 with exactly one line on stderr that holds the
fragment, and leaves nothing at a `{fresh}` path. Arguments are split like a shell command line
(shlex), after the placeholders below are replaced; nothing goes through a shell.

  {root}  the source tree         {tmp}   this run's scratch directory (the working directory)
  {fresh} a path that must not exist after the row (a run directory never to be made)
No row may make {tmp}/PWNED (the shell-injection rows try to).
  {long_dir} a path of 4,070 characters   {long_name} a path with a 300-byte component

Usage: bad_inputs_test.py NDRL ROOT
"""
import concurrent.futures
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

NDRL, ROOT = sys.argv[1], sys.argv[2]
TABLE = os.path.join(ROOT, "tests", "bad_inputs.tsv")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def ndrl(tmp, *args):
    return subprocess.run([NDRL, *args], cwd=tmp, capture_output=True, text=True, timeout=600)


def make_fixtures(tmp):
    transition = os.path.join(ROOT, "configs", "cartpole", "transition-small.yaml")
    acts = "t,action_0\n"
    write(f"{tmp}/acts/nan.csv", acts + "0,0.5\n1,nan\n")
    write(f"{tmp}/acts/inf.csv", acts + "0,inf\n")
    write(f"{tmp}/acts/neg_inf.csv", acts + "0,-inf\n")
    write(f"{tmp}/acts/hopper_nan.csv", "t,action_0,action_1,action_2\n0,0.1,nan,0\n")
    write(f"{tmp}/acts/header_only.csv", acts)
    write(f"{tmp}/acts/bad_t.csv", acts + "0,0.1\n5,0.2\n")
    write(f"{tmp}/acts/wrong_header.csv", "t,action_0,action_1\n0,0.1,0.2\n")
    write(f"{tmp}/acts/ragged.csv", acts + "0,0.1,0.3\n")
    write(f"{tmp}/acts/ok.csv", acts + "0,0.5\n1,-0.5\n")
    write(f"{tmp}/cfg/dup_top.yaml", "experiment: cartpole-transition\nseed: 5\nseed: 0\n")
    write(f"{tmp}/cfg/dup_nested.yaml", "experiment: cartpole-transition\ndata:\n  train_windows: 10\n  train_windows: 20\n")
    write(f"{tmp}/cfg/list.yaml", "- experiment\n- seed\n")
    write(f"{tmp}/cfg/invalid.yaml", "experiment: [cartpole-transition\n")
    write(f"{tmp}/cfg/empty.yaml", "")
    write(f"{tmp}/cfg/unknown_experiment.yaml", "experiment: cartpole-transitoin\n")
    write(f"{tmp}/cfg/quoted_seed.yaml", f"experiment: cartpole-transition\nseed: \"3\"\n")
    write(f"{tmp}/cfg/tab.yaml", "experiment: cartpole-transition\n\tseed: 3\n")
    write(f"{tmp}/afile", "not a directory\n")
    sweep = f"base: {transition}\n"
    write(f"{tmp}/sweeps/ok.yaml", sweep + "grid: {seed: [0, 1]}\n")
    write(f"{tmp}/sweeps/repeated_value.yaml", sweep + "grid: {seed: [0, 0]}\n")
    write(f"{tmp}/sweeps/empty_grid.yaml", sweep + "grid: {}\n")
    write(f"{tmp}/sweeps/scalar_axis.yaml", sweep + "grid: {seed: 3}\n")
    write(f"{tmp}/sweeps/dup_key.yaml", sweep + "grid: {seed: [0, 1]}\nbase: " + transition + "\n")
    write(f"{tmp}/sweeps/dup_cells.yaml", sweep + "cells: [{seed: 1}, {seed: 1}]\n")
    write(f"{tmp}/sweeps/unknown_key.yaml", sweep + "grid: {seed: [0, 1]}\ngird: {}\n")
    write(f"{tmp}/sweeps/bad_override.yaml", sweep + "grid: {seed: [0, 1]}\noverrides: {ode_fit.max_epochs: 0}\n")
    write(f"{tmp}/sweeps/no_base.yaml", "grid: {seed: [0, 1]}\n")
    # A run directory as a finished run leaves it (its config only matters here).
    write(f"{tmp}/rundir/config.yaml", "experiment: cartpole-transition\nseed: 0\n")
    write(f"{tmp}/rundir/distribution_match.csv", "model\n")
    # Run directories with a damaged config.yaml, and a fit-model run to sample from.
    write(f"{tmp}/corrupt_run/config.yaml", "env: [stoch-cartpole\n")
    write(f"{tmp}/corrupt_run/checkpoints/model.pt", "")
    fit = ndrl(tmp, "fit-model", "--env", "stoch-cartpole", "--model", "ode", "--steps", "2", "--out", f"{tmp}/fm")
    if fit.returncode != 0:
        sys.exit(f"fixture: fit-model failed:\n{fit.stdout}{fit.stderr}")
    # A MuJoCo run, then its manifest damaged three ways (the rows rerun the same command).
    # The rows rerun it with the same arguments; a run directory names no absolute path, so copies
    # serve as well.
    run = ndrl(tmp, "run", f"{ROOT}/configs/mujoco/hopper/sac.yaml", *MUJOCO_TINY.split(), "--out", f"{tmp}/mj")
    if run.returncode != 0:
        sys.exit(f"fixture: mujoco run failed:\n{run.stdout}{run.stderr}")
    for name, manifest in [("mj_empty", ""), ("mj_garbage", "epochs_done: [\n"), ("mj_text", "epochs_done: two\nphase: running\n")]:
        shutil.copytree(f"{tmp}/mj", f"{tmp}/{name}")
        write(f"{tmp}/{name}/checkpoints/manifest.yaml", manifest)


MUJOCO_TINY = ("epochs=1 epoch_length=20 max_episode_steps=20 data.warmup_train_steps=40 data.warmup_val_steps=20 "
               "eval_episodes=1 sac.batch=8")


def read_table():
    rows = []
    with open(TABLE) as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            parts = line.split("\t")
            if len(parts) != 3:
                sys.exit(f"{TABLE}:{number}: want 3 tab-separated columns (exit, fragment, args), got {len(parts)}")
            rows.append((number, int(parts[0]), parts[1], parts[2]))
    return rows


def run_row(tmp, row):
    number, want_rc, fragment, args = row
    fresh = os.path.join(tmp, f"fresh-{number}")
    values = {"{root}": ROOT, "{tmp}": tmp, "{fresh}": fresh, "{mujoco_tiny}": MUJOCO_TINY,
              "{long_dir}": os.path.join(tmp, *(["d" * 200] * 20)) + "/" + "e" * 60,
              "{long_name}": os.path.join(tmp, "n" * 300)}
    text = args
    for key, value in values.items():
        text = text.replace(key, value)
    argv = shlex.split(text)
    try:
        result = ndrl(tmp, *argv)
    except subprocess.TimeoutExpired:
        return False, f"line {number}: ndrl {args}: timed out"
    stderr = result.stderr.strip("\n")
    lines = stderr.split("\n") if stderr else []
    problems = []
    if result.returncode != want_rc:
        problems.append(f"exit {result.returncode}, want {want_rc}")
    if want_rc == 2 and len(lines) != 1:
        problems.append(f"{len(lines)} stderr lines, want 1")
    for key, value in values.items():
        fragment = fragment.replace(key, value)
    if fragment not in stderr:
        problems.append(f"stderr lacks '{fragment}'")
    if os.path.exists(fresh):
        problems.append(f"{fresh} was created")
    if os.path.exists(os.path.join(tmp, "PWNED")):
        problems.append("a shell ran text from the arguments (PWNED exists)")
    shown = stderr if len(stderr) < 400 else stderr[:400] + "..."
    if problems:
        return False, f"FAIL line {number}: ndrl {args}: {'; '.join(problems)}\n  stderr: {shown}"
    return True, f"ok line {number}: ndrl {args} -> {shown}"


def main():
    rows = read_table()
    tmp = tempfile.mkdtemp(prefix="ndrl-bad-inputs-")
    try:
        make_fixtures(tmp)
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda r: run_row(tmp, r), rows))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    passed = sum(ok for ok, _ in results)
    for _, text in results:
        print(text)
    print(f"bad-input table ({len(rows)} rows): {passed} passed, {len(rows) - passed} failed")
    sys.exit(0 if passed == len(rows) else 1)


if __name__ == "__main__":
    main()
