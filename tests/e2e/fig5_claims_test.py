#!/usr/bin/env python3
"""`ndrl plot` over a hand-made Fig. 5 sweep directory: the claims of spec §14, the table of final
returns and the figures, on learning curves, wall times and energy distances whose verdicts are
worked out by hand below (4 evaluations of 5,000 env steps, 2 episodes each, at return r - 5 and
r + 5, so the mean is r). The sweep has finished, running and pending cells; the same runs are
also plotted as plain run directories, with an unfinished one among them.

Usage: fig5_claims_test.py NDRL ROOT
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

NDRL, ROOT = sys.argv[1], sys.argv[2]
STEPS = [5000, 10000, 15000, 20000]

# (config folder, method) -> {seed: curve}; a curve shorter than STEPS is a running cell. The
# wall time of each epoch after the first is `seconds` x 5 (s per 1,000 steps x 5); the first
# epoch's is 1000 s, and one later epoch per run is 10x slower: the median ignores both.
CURVES = {
    ("hopper", "sac"): {0: [100, 200, 300, 400], 1: [120, 220, 320, 420], 2: [80, 180, 280, 380]},
    ("hopper", "ode"): {0: [100, 150, 200, 250], 1: [110, 160, 210, 260]},
    ("hopper", "sde"): {0: [300, 400, 500, 600], 1: [300, 400, 500, 600]},
    ("hopper", "lsde"): {0: [50, 60, 70, 80], 1: [5000, 5000]},  # seed 1 running: 2 of 4 evaluations
    # N-SDE planning in bf16 (planning.precision): a variant with its own row, in no claim
    ("hopper", "sde@bf16"): {0: [900, 900, 900, 900]},
    ("hopper", "mbpo"): {0: [200, 200, 200, 200], 1: [220, 220, 220, 220]},
    ("hopper-no-pos", "sac"): {0: [100, 200, 300, 400], 1: [100, 200, 300, 400]},
    ("hopper-no-pos", "sde"): {0: [100, 150, 200, 250], 1: [100, 150, 200, 250]},
    ("hopper-no-pos", "lsde"): {0: [200, 400, 600, 800], 1: [220, 420, 620, 820]},
    ("hopper-no-pos", "mbpo"): {0: [150, 100, 60, 50], 1: [150, 110, 70, 40]},
    ("hopper-no-vel", "sac"): {0: [100, 200, 300, 400]},
    ("swimmer", "sac"): {0: [30, 60, 90, 120], 1: [30, 60, 90, 120]},
    ("swimmer", "sde"): {0: [10, 12, 14, 16], 1: [10, 12, 14, 16]},
    ("swimmer", "lsde"): {0: [10, 20, 30, 40], 1: [30, 40, 50, 60]},
    ("swimmer", "lode"): {0: [20, 30, 40, 50], 1: [22, 32, 42, 52]},
    ("swimmer", "ode"): {0: None, 1: []},  # seed 0 just started (no evaluation yet), seed 1 pending
    ("walker2d", "sac"): {0: [100, 200, 300, 400], 1: [100, 200, 300, 400]},
    ("walker2d", "lsde"): {0: [100, 300, 400, 500], 1: [100, 300, 400, 540]},
    ("walker2d", "mbpo"): {0: [100, 200, 300, 490], 1: [100, 200, 300, 510]},
}
SECONDS = {("hopper", "sac"): 10, ("hopper", "ode"): 20, ("hopper", "lsde"): 30, ("hopper", "sde"): 40,
           ("hopper", "mbpo"): 180, ("walker2d", "sac"): 10, ("walker2d", "lsde"): 5, ("walker2d", "mbpo"): 60}
# peak resident memory (MiB) at the last epoch; hopper's runs of the other methods record none
# LibTorch threads each run's provenance.csv records (1 unless named): seconds of runs with
# different thread counts do not compare, so hopper no-pos's wall-time claim is undecided.
THREADS = {("hopper-no-pos", "lsde"): 2}
# Runs of several starts: (threads, resumed) per provenance.csv row. Only the starts from the last
# one that began anew count: walker2d L-SDE's first start (2 threads) was lost (its second began
# from nothing), so walker2d's times still compare; hopper no-pos L-SDE's 1-thread start was lost
# and its 2-thread one resumed once. Hopper N-ODE's file is of a build before the resumed column:
# its log.txt tells the starts (two start lines, no resume), so its 2-thread first start is lost too.
STARTS = {("walker2d", "lsde"): [(2, "no"), (1, "no")],
          ("hopper-no-pos", "lsde"): [(1, "no"), (2, "no"), (2, "yes")],
          ("hopper", "ode"): [(2, None), (1, None)]}
PEAK_RSS = {("hopper-no-pos", "mbpo"): 3000.0, ("hopper-no-pos", "sac"): 500.0, ("hopper-no-pos", "sde"): 1000.0,
            ("hopper-no-pos", "lsde"): 1200.0, ("walker2d", "mbpo"): 1500.0, ("walker2d", "lsde"): 900.0,
            ("hopper", "mbpo"): 2000.0}
# MBPO's rollout horizon per epoch, with rollout_batch 10: each rollout pushes 10 x horizon rows
# unless one ended early, as seed 1's last rollout does (25 of 30)
ROLLOUTS = {("hopper-no-pos", "mbpo"): (1, 2, 3, 3)}
# energy distance at 20, 60 and 100% of the window
ENERGY = {("hopper", "sde"): (0.1, 0.1, 0.1), ("hopper", "ode"): (0.3, 0.3, 0.3),
          ("hopper-no-pos", "lsde"): (0.1, 0.2, 0.3), ("hopper-no-pos", "sde"): (0.2, 0.1, 0.4)}
ENV = {"hopper": "hopper-gauss-wind", "hopper-no-pos": "hopper-gauss-wind-no-pos",
       "hopper-no-vel": "hopper-gauss-wind-no-vel", "swimmer": "swimmer-stiff", "walker2d": "walker2d-gauss-wind"}

# claim (its start) -> (verdict, fragments its measurement must hold)
EXPECTED = {
    # N-SDE's mean over the curve 450 per seed, N-ODE's 175 and 185: +270 +- 5
    "hopper: N-SDE learns faster than N-ODE": ("holds", ["N-SDE 450 vs N-ODE 180", "difference +270 +- 5"]),
    "hopper: N-SDE converges to a higher return than N-ODE": ("undecided at 20k", ["N-SDE 600 +- 0 vs N-ODE 255 +- 5"]),
    "hopper: L-SDE learns faster than L-ODE": ("not measured", ["no L-ODE run on hopper"]),
    "hopper: L-SDE gives the best asymptotic return": ("undecided at 20k", ["N-SDE 600 +- 0, SAC 400 +- 16"]),
    # SAC's trailing means 100, 150, 200, 300 reach its final 300 at 20k; N-SDE's 300 at 5k. Per
    # seed SAC's reach it at 20k, 20k and never (counted as 25k): mean 21,667, se 1,667; N-SDE's
    # both at 5k: -16,667, beyond 2 se
    "hopper: N-SDE needs fewer env steps than SAC": (
        "holds", ["SAC's final return 300", "SAC 20,000, N-SDE 5,000", "per seed: SAC 20,000/20,000/never, N-SDE",
                  "never counted as 25,000: N-SDE minus SAC -16,667 env steps (+- 1,667, standard error"]),
    # L-SDE: seed 0 only (50..80) never reaches 300 (25k, +3,333); seed 1 is running and left out
    "hopper: L-SDE needs fewer env steps than SAC": (
        "does not hold", ["L-SDE 1 of 2 seeds (seed 1 running, 2 of 4 evaluations)", "L-SDE never", "at 20,000 env steps",
                          "L-SDE minus SAC +3,333 env steps (one seed on a side: no noise estimate)"]),
    # MBPO's mean over the curve 210 is below N-SDE's 450 but above L-SDE's 65
    "hopper: MBPO converges more slowly than the SDE planners": ("does not hold", ["MBPO 210 vs L-SDE 65"]),
    "hopper: N-SDE's predicted observations match": ("holds", ["0.100 +- 0.000 vs 0.300 +- 0.000"]),
    "hopper: L-SDE's predicted observations match": ("not measured", ["no L-ODE run on hopper"]),
    "hopper: wall time": ("holds", ["SAC 10.0 s = 1.0x SAC", "N-ODE 20.0 s = 2.0x", "L-SDE 30.0 s = 3.0x",
                                    "N-SDE 40.0 s = 4.0x", "MBPO 180.0 s = 18.0x SAC [170.0 s]"]),
    "walker2d: N-SDE needs fewer env steps than SAC": ("not measured", ["no N-SDE run on walker2d"]),
    # L-SDE's trailing mean reaches 300 at 20k, as SAC's does, every seed alike: a tie, not fewer
    "walker2d: L-SDE needs fewer env steps than SAC": (
        "does not hold", ["SAC 20,000, L-SDE 20,000", "L-SDE minus SAC +0 env steps (+- 0,"]),
    # finals MBPO 500 +- 10, L-SDE 520 +- 20: gap 20 <= 30
    "walker2d: MBPO (horizon 1) is roughly on par with L-SDE": ("holds", ["gap 20, sum of the stds 30"]),
    "walker2d: wall time": ("does not hold", ["SAC (10.0 s) not below L-SDE (5.0 s)"]),
    "swimmer: no model-based planner needs fewer env steps than SAC": (
        "holds", ["SAC's final return 90", "N-SDE never", "L-ODE never", "L-SDE never"]),
    # L-SDE 25 and 45 per seed, L-ODE 35 and 37: -1 +- 10
    "swimmer: L-SDE learns faster than L-ODE": ("undecided (within noise)", ["difference -1 +- 10"]),
    "swimmer: N-SDE learns faster than N-ODE": (
        "not measured", ["no finished N-ODE run on swimmer (seed 0 running; seed 1 pending)"]),
    "swimmer: MBPO ends below the SDE planners": ("not measured", ["no MBPO run on swimmer"]),
    "hopper no-pos: L-SDE is the best-performing method": ("holds", ["final return L-SDE 810, SAC 400, N-SDE 250, MBPO 45"]),
    "hopper no-pos: MBPO ends below the SDE planners": ("holds", ["MBPO 45 vs N-SDE 250", "MBPO 45 vs L-SDE 810"]),
    # MBPO's final 45 is below the best first evaluation (L-SDE's 210)
    # two seeds x three epochs of horizon 2 or 3 x two rollouts: 12, of which seed 1's last ended early
    "hopper no-pos: MBPO fails completely": (
        "holds", ["MBPO 150 at 5,000 and 45 at 20,000", "best first evaluation 210 (L-SDE)",
                  "mbpo.pomdp_termination never; never is the code's rule",
                  "rows ended before the horizon in 1 of 12 rollouts of horizon 2 or more"]),
    "hopper no-pos: L-SDE's predicted observations match": ("undecided (lower at some fractions only)", []),
    "hopper no-pos: wall time": ("undecided (runs of different thread counts or CPUs)",
                                 ["runs of different thread counts",
                                  "not comparable: threads per run SAC 1, N-SDE 1, L-SDE 2, MBPO 1"]),
    "hopper no-vel: L-SDE is the best-performing method": ("not measured", ["no L-SDE run on hopper no-vel"]),
    "hopper no-vel: MBPO fails completely": ("not measured", ["no MBPO run on hopper no-vel"]),
    "every run evaluates once per epoch": ("holds", ["34 of 34 runs"]),  # the finished cells
    # MBPO 3000 MiB against 1200, 1000 and 500: at least 2.5x each
    "hopper no-pos: MBPO uses several times the memory": (
        "holds", ["MBPO 3000 MiB; L-SDE 1200 MiB (MBPO 2.5x), N-SDE 1000 MiB (MBPO 3.0x), SAC 500 MiB (MBPO 6.0x)"]),
    # 1500 against 900: 1.7x
    "walker2d: MBPO uses several times the memory": ("undecided (between 1.5x and 2x of some method)", ["(MBPO 1.7x)"]),
    "hopper: MBPO uses several times the memory": ("not measured", ["no peak memory recorded for any other method"]),
}

# (setting, method) -> (n_seeds, planned, final mean, final std, IQM) from the curves above.
TABLE = {
    ("hopper", "SAC"): (3, 3, 400.0, 16.3, 400.0),  # finals 380, 400, 420; IQM weights 1/4, 1, 1/4
    ("hopper", "L-SDE"): (1, 2, 80.0, 0.0, 80.0),
    ("hopper", "N-SDE"): (2, 2, 600.0, 0.0, 600.0),  # the bf16 run is not among them
    ("hopper", "N-SDE (bf16)"): (1, 1, 900.0, 0.0, 900.0),
    ("hopper no-pos", "MBPO"): (2, 2, 45.0, 5.0, 45.0),
    ("walker2d", "L-SDE"): (2, 2, 520.0, 20.0, 520.0),
    ("swimmer", "N-ODE"): (0, 2, None, None, None),
}

failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def run(*args, cwd):
    return subprocess.run([NDRL, *args], cwd=cwd, capture_output=True, text=True, timeout=600)


def make_sweep(tmp):
    """A sweep directory as `ndrl sweep` leaves it: sweep.yaml, the configs, sweep.csv (written by
    `ndrl sweep status`, which names the cells), and the cells' run directories."""
    sweep = os.path.join(tmp, "sweep")
    cells = []
    for (folder, method), seeds in CURVES.items():
        method, _, precision = method.partition("@")
        config = os.path.join("configs", folder, method + ".yaml")
        os.makedirs(os.path.dirname(os.path.join(sweep, config)), exist_ok=True)
        shutil.copy(os.path.join(ROOT, "configs", "mujoco", folder, method + ".yaml"), os.path.join(sweep, config))
        density = ", env.fluid_density: 1" if folder.startswith("hopper") else ""
        density += f", planning.precision: {precision}" if precision else ""
        cells += [f"{{config: {config}{density}, seed: {seed}}}" for seed in seeds]
    write(os.path.join(sweep, "sweep.yaml"),
          "name: fig5-fixture\noverrides: {epochs: 4}\ncells: [" + ", ".join(cells) + "]\n")
    status = run("sweep", "status", sweep, cwd=tmp)
    if status.returncode != 0:
        fail(f"ndrl sweep status: {status.stderr}")
    index = list(csv.DictReader(open(os.path.join(sweep, "sweep.csv"))))
    rows = iter(index)
    for (folder, method), seeds in CURVES.items():
        for seed, curve in seeds.items():
            row = next(rows)
            if row["config"] != f"configs/{folder}/{method.partition('@')[0]}.yaml" or \
                    not row["overrides"].endswith(f"seed={seed}"):
                fail(f"sweep.csv row {row} is not {folder}/{method} seed {seed}")
            if curve:
                make_run(os.path.join(sweep, row["dir"]), folder, method, seed, curve)
            elif curve is None:  # started: config.yaml and sweep-status, no eval.csv yet
                make_run(os.path.join(sweep, row["dir"]), folder, method, seed, [])
                os.remove(os.path.join(sweep, row["dir"], "eval.csv"))
    return sweep, index


def make_run(path, folder, method, seed, curve):
    density = "env_options:\n  fluid_density: 1\n" if folder.startswith("hopper") else ""
    base, _, precision = method.partition("@")
    planning = f"planning:\n  population: 1700\n  precision: {precision}\n" if precision else ""
    mbpo = "mbpo:\n  rollout_batch: 10\n" if (folder, method) in ROLLOUTS else ""
    write(os.path.join(path, "config.yaml"),
          f"experiment: mujoco-planning\nmethod: {base}\nenv: {ENV[folder]}\n{density}seed: {seed}\n"
          f"epochs: 4\nepoch_length: 5000\n{planning}{mbpo}")
    short = folder == "hopper-no-pos" and method == "mbpo"
    write(os.path.join(path, "eval.csv"), "env_steps,episode,return,length,seed\n" + "".join(
        f"{s},{e},{r + (-5 if e == 0 else 5)},{20 if short else 100},{seed}\n"
        for s, r in zip(STEPS, curve) for e in (0, 1)))
    per_1000 = SECONDS.get((folder, method), 10)
    metrics = "step,phase,metric,value\n"
    for i, s in enumerate(STEPS[:len(curve)]):
        epoch = 1000.0 if i == 0 else per_1000 * 5 * (10 if i == 2 else 1)
        model = 0.0 if method == "sac" else (50.0 if method == "mbpo" else 1.0) * (10 if i == 2 else 1)
        metrics += (f"{s},time,epoch_seconds,{epoch}\n{s},time,model_seconds,{model}\n"
                    f"{s},time,seconds_per_1000_steps,{(epoch - model) / 5}\n")
    if (folder, method) in PEAK_RSS:
        metrics += "".join(f"{s},time,peak_rss_mib,{PEAK_RSS[(folder, method)] * (i + 1) / len(curve)}\n"
                           for i, s in enumerate(STEPS[:len(curve)]))  # the peak grows to its value
    if (folder, method) in ROLLOUTS:  # two rollouts an epoch, before the epoch's horizon row
        for i, (s, h) in enumerate(zip(STEPS[:len(curve)], ROLLOUTS[(folder, method)])):
            ended = seed == 1 and i == len(curve) - 1
            metrics += (f"{s - 2500},mbpo,rollout_transitions,{10 * h}\n"
                        f"{s - 250},mbpo,rollout_transitions,{10 * h - (5 if ended else 0)}\n"
                        f"{s},mbpo,rollout_horizon,{h}\n")
    write(os.path.join(path, "metrics.csv"), metrics)
    starts = STARTS.get((folder, method), [(THREADS.get((folder, method), 1), "no")])
    legacy = any(resumed is None for _, resumed in starts)
    write(os.path.join(path, "provenance.csv"),
          "started_utc,commit,gemm_backend,cpu_kernels,threads,host,pid,cpu" + ("" if legacy else ",resumed") + "\n" +
          "".join(f"2026-12-22T0{i}:00:00Z,abc,oneDNN,AVX512,{threads},host,1,Test CPU" +
                  ("" if legacy else f",{resumed}") + "\n" for i, (threads, resumed) in enumerate(starts)))
    if legacy:
        write(os.path.join(path, "log.txt"), "".join(
            f"[2026-12-22 0{i}:00:00.000] info mujoco-planning: {base} on {ENV[folder]} (seed {seed}, 4 epochs of "
            f"5000 steps) into {path}\n[2026-12-22 0{i}:00:01.000] info epoch 0/4\n" for i in range(len(starts))))
    if (folder, method) in ENERGY:
        lines = ["source,window,fraction,t,energy_distance,obs_0,obs_1,obs_2"]
        for fraction, energy in zip((0.2, 0.6, 1.0), ENERGY[(folder, method)]):
            for source, shift in (("real", 0.0), ("model", 0.3)):
                for w in range(20):
                    lines.append(f"{source},{w},{fraction},{round(fraction * 9)},{energy},"
                                 f"{(w % 5) * 0.4 + shift},{(w % 7) * 0.3 - shift},{w * 0.05}")
        write(os.path.join(path, "predictions.csv"), "\n".join(lines) + "\n")
    state = "done" if len(curve) == len(STEPS) else "running"
    write(os.path.join(path, "sweep-status"), f"state: {state}\nexit_code: 0\nsignal: 0\nhost: fixture\npid: 0\n"
          "attempt: 1\nstarted_unix: 0\nfinished_unix: 0\nslurm_job: \"\"\n")


def verdicts(figures):
    return {r["claim"]: r["verdict"] for r in csv.DictReader(open(os.path.join(figures, "claims.csv")))}


def check_claims(figures):
    rows = list(csv.DictReader(open(os.path.join(figures, "claims.csv"))))
    for start, (verdict, fragments) in EXPECTED.items():
        found = [r for r in rows if r["claim"].startswith(start)]
        if len(found) != 1:
            fail(f"claim '{start}': {len(found)} rows")
            continue
        if found[0]["verdict"] != verdict:
            fail(f"claim '{start}': verdict '{found[0]['verdict']}', want '{verdict}' ({found[0]['measured']})")
        for fragment in fragments:
            if fragment not in found[0]["measured"]:
                fail(f"claim '{start}': '{fragment}' not in '{found[0]['measured']}'")
    variant = [r["claim"] for r in rows if "(bf16)" in r["measured"] or "(bf16)" in r["claim"]]
    if variant:
        fail(f"the bf16 variant of N-SDE takes part in claims: {variant}")
    text = open(os.path.join(figures, "claims.txt")).read()
    if "[holds] hopper: N-SDE learns faster than N-ODE" not in text:
        fail("claims.txt does not give the verdicts")
    print(f"ok: {len(EXPECTED)} claims")


def check_table(figures):
    rows = {(r["setting"], r["method"]): r for r in csv.DictReader(open(os.path.join(figures, "fig5_table.csv")))}
    for key, (n, planned, mean, std, iqm) in TABLE.items():
        r = rows.get(key)
        if r is None:
            fail(f"table: no row {key}")
            continue
        got = (int(r["n_seeds"]), int(r["planned_seeds"]))
        if got != (n, planned):
            fail(f"table {key}: seeds {got}, want {(n, planned)}")
        if mean is None:
            if r["final_mean"] != "" or "pending" not in r["missing"]:
                fail(f"table {key}: {r}")
            continue
        for column, want in (("final_mean", mean), ("final_std", std), ("iqm", iqm)):
            if abs(float(r[column]) - want) > 0.05:
                fail(f"table {key}: {column} {r[column]}, want {want}")
        if not float(r["iqm_low"]) <= iqm <= float(r["iqm_high"]):
            fail(f"table {key}: IQM interval [{r['iqm_low']}, {r['iqm_high']}] misses {iqm}")
        if r["env_steps"] != "20000":
            fail(f"table {key}: env_steps {r['env_steps']}")
    sac = rows[("hopper", "SAC")]
    # the bootstrap resamples finals among 380, 400, 420: the interval lies inside them and is not a point
    if not 380 <= float(sac["iqm_low"]) < 400 < float(sac["iqm_high"]) <= 420:
        fail(f"table: hopper SAC interval [{sac['iqm_low']}, {sac['iqm_high']}]")
    if sac["s_per_1000_steps"] != "10.0" or rows[("hopper", "MBPO")]["s_per_1000_steps_no_model"] != "170.0":
        fail(f"table: wall times {sac['s_per_1000_steps']}, {rows[('hopper', 'MBPO')]['s_per_1000_steps_no_model']}")
    peak = rows[("hopper no-pos", "MBPO")]["peak_rss_mib"], rows[("hopper", "SAC")]["peak_rss_mib"]
    if peak != ("3000", ""):
        fail(f"table: peak memory {peak}, want 3000 and nothing (not recorded)")
    print(f"ok: table ({len(rows)} rows)")


def check_energy_verdicts():
    """The energy-distance verdict of the plot script on hand cases: per seed {fraction: distance};
    the differences are compared with 2 standard errors over seeds (sample variances)."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "plot"))
    import importlib.util
    spec = importlib.util.spec_from_file_location("mujoco_planning", os.path.join(ROOT, "tools", "plot", "mujoco-planning.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)

    def seeds(*rows):
        return [dict(zip((0.2, 0.6, 1.0), r)) for r in rows]
    cases = [
        # lower by 0.2 at every fraction, se 0.014: holds
        ("lower beyond noise", seeds((0.10, 0.10, 0.10), (0.12, 0.12, 0.12)), seeds((0.30, 0.30, 0.30), (0.32, 0.32, 0.32)),
         True, None, ["20%: 0.110 +- 0.010 vs 0.310 +- 0.010 (difference -0.200 +- 0.014)"]),
        # 20%: -0.1 with se sqrt(0.02 / 2) = 0.1, within 2 se; 60% and 100%: -0.2 +- 0.014
        ("lower, within noise at 20%", seeds((0.10, 0.10, 0.10), (0.30, 0.12, 0.12)), seeds((0.30, 0.30, 0.30), (0.30, 0.32, 0.32)),
         None, "undecided (within noise at 20%)", ["(difference -0.100 +- 0.100)"]),
        # clearly lower at 20%, clearly higher at 100%
        ("sign changes", seeds((0.10, 0.20, 0.50), (0.11, 0.21, 0.51)), seeds((0.30, 0.20, 0.30), (0.31, 0.21, 0.31)),
         None, "undecided (lower at some fractions only)", ["100%: 0.505"]),
        # higher everywhere, one seed on a side: the sign alone
        ("higher, one seed", seeds((0.40, 0.40, 0.40)), seeds((0.30, 0.30, 0.30), (0.32, 0.32, 0.32)),
         False, None, ["one seed on a side: no noise estimate"]),
    ]
    for name, better, worse, want, label, fragments in cases:
        holds, got_label, text = module.energy_verdict(better, worse)
        if holds is not want or (want is None and got_label != label):
            fail(f"energy verdict '{name}': {holds}, {got_label} ({text})")
        for fragment in fragments:
            if fragment not in text:
                fail(f"energy verdict '{name}': '{fragment}' not in '{text}'")
    print(f"ok: {len(cases)} energy verdicts")

    # L-SDE the best method (§14 item 4) on the final return and the mean over the curve, per seed
    lsde, sac = [800.0, 820.0], [400.0, 410.0]
    best = [
        ("clearly best", {"lsde": lsde, "sac": sac}, {"lsde": lsde, "sac": sac}, True, None),
        # 600 vs 500 with se sqrt(2 * 100^2 / 2) = 100: within 2 se
        ("within noise", {"lsde": [500.0, 700.0], "sac": [400.0, 600.0]}, {"lsde": lsde, "sac": sac},
         None, "undecided (within noise)"),
        ("a rival above on one measure", {"lsde": lsde, "sac": sac}, {"lsde": sac, "sac": lsde},
         None, "undecided (best on one measure only)"),
        ("a rival above on both", {"lsde": sac, "sac": lsde, "sde": sac}, {"lsde": sac, "sac": sac, "sde": lsde},
         False, None),
    ]
    for name, final, curve, want, label in best:
        holds, got_label = module.best_method_verdict("lsde", final, curve)
        if holds is not want or got_label != label:
            fail(f"best-method verdict '{name}': {holds}, {got_label}")
    print(f"ok: {len(best)} best-method verdicts")


def main():
    check_energy_verdicts()
    tmp = tempfile.mkdtemp()
    try:
        sweep, index = make_sweep(tmp)
        plot = run("plot", sweep, cwd=tmp)
        if plot.returncode != 0:
            fail(f"ndrl plot SWEEP: exit {plot.returncode}: {plot.stderr}")
        else:
            figures = os.path.join(sweep, "figures", "mujoco-planning")
            for name in ("learning_curve.png", "learning_curve.pdf", "pca_hopper.png", "pca_hopper-no-pos.png",
                         "fig5_table.csv", "fig5_table.md", "claims.txt", "claims.csv"):
                path = os.path.join(figures, name)
                if not os.path.isfile(path) or os.path.getsize(path) == 0:
                    fail(f"{name} missing or empty")
            check_claims(figures)
            check_table(figures)
            # A replot of the same files gives the same bytes, PDFs included (no creation date).
            before = {n: open(os.path.join(figures, n), "rb").read() for n in sorted(os.listdir(figures))}
            again = run("plot", sweep, cwd=tmp)
            after = {n: open(os.path.join(figures, n), "rb").read() for n in sorted(os.listdir(figures))}
            changed = [n for n in before if before[n] != after.get(n)]
            if again.returncode != 0 or changed or set(after) != set(before):
                fail(f"a replot changed {changed or sorted(set(after) ^ set(before))} (exit {again.returncode})")
            # The C++ aggregate agrees with the table on the final return of the finished cells.
            summary = {r["group"]: r for r in csv.DictReader(open(os.path.join(sweep, "summary.csv")))}
            sac = [r for g, r in summary.items() if g.startswith("config=hopper/sac") and r["metric"] == "final_return"]
            if len(sac) != 1 or abs(float(sac[0]["mean"]) - 400) > 1e-6 or sac[0]["n_seeds"] != "3":
                fail(f"summary.csv: hopper SAC final_return {sac}")
            # Every cell directory of the sweep given as run directories (as for several tiers
            # at once: results/sweeps/fig5-tier*/cells/*), the running and just-started ones
            # among them: the same verdicts.
            cells = sorted(os.path.join(sweep, "cells", d) for d in os.listdir(os.path.join(sweep, "cells")))
            plot = run("plot", *cells, "--out", os.path.join(tmp, "cells-figures"), cwd=tmp)
            if plot.returncode != 0:
                fail(f"ndrl plot CELL_DIRS: exit {plot.returncode}: {plot.stderr}")
            elif verdicts(os.path.join(tmp, "cells-figures")) != verdicts(figures):
                fail("ndrl plot CELL_DIRS: verdicts differ from ndrl plot SWEEP")
            else:
                print(f"ok: {len(cells)} cell directories give the sweep's verdicts")
        # Plain run directories (no sweep around them), one of them unfinished: its (setting,
        # method) is measured on the finished seed and says why the other is left out.
        plain = os.path.join(tmp, "plain")
        dirs = []
        for row in index:  # hopper SAC seeds 0-2, hopper L-SDE seed 0 (finished) and seed 1 (running)
            if row["config"] in ("configs/hopper/sac.yaml", "configs/hopper/lsde.yaml"):
                dirs.append(os.path.join(plain, os.path.basename(row["dir"])))
                shutil.copytree(os.path.join(sweep, row["dir"]), dirs[-1])
        plot = run("plot", *dirs, "--out", os.path.join(tmp, "plain-figures"), cwd=tmp)
        if plot.returncode != 0:
            fail(f"ndrl plot RUN_DIRS: exit {plot.returncode}: {plot.stderr}")
        else:
            rows = {(r["setting"], r["method"]): r for r in
                    csv.DictReader(open(os.path.join(tmp, "plain-figures", "fig5_table.csv")))}
            lsde, sac = rows.get(("hopper", "L-SDE")), rows.get(("hopper", "SAC"))
            if not lsde or lsde["n_seeds"] != "1" or "seed 1 not finished, 2 of 4 evaluations" not in lsde["missing"] \
                    or lsde["final_mean"] != "80.0":
                fail(f"plain run dirs: L-SDE row {lsde}")
            if not sac or sac["n_seeds"] != "3" or sac["missing"]:
                fail(f"plain run dirs: SAC row {sac}")
            print("ok: plain run directories")
    finally:
        if os.environ.get("NDRL_TEST_KEEP"):  # to look at the figures
            print("kept", tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    print("fig5 claims tests: " + ("all passed" if not failures else f"{len(failures)} failed"))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
