"""Figures, table and claims of the mujoco-planning experiment (the paper's Fig. 5 and Appendix B).

Reads the given run directories (the seeds of one or more (env setting, method) pairs; from
`ndrl plot SWEEP_DIR`, the sweep's finished cells) and writes into the figure directory:
  learning_curve   Fig. 5: the evaluation return against counted env steps, a panel per env setting
                   laid out as the paper's grid (rows swimmer, hopper, walker2d; columns full,
                   no-pos, no-vel), a line per method: the mean over seeds, the std shaded;
  pca_<setting>    Appendix B, for the settings whose runs hold predictions.csv: the first two
                   principal components (of each run's real observations) of 200 real and
                   predicted observations at 20, 60 and 100% of a model window, a row per model,
                   with the energy distance between them;
  fig5_table.csv   per (setting, method): the final return (mean +- std over seeds, population std
  (and .md)        as in summary.csv; the interquartile mean with its percentile bootstrap
                   interval), the mean return over the curve, the median wall time per 1,000 env
                   steps, and the seeds that are missing;
  claims.txt/.csv  every Fig. 5 statement of spec §14 (and Appendix B's energy distances) checked
                   on these runs, each verdict with the numbers behind it.
A run inside a sweep directory (<sweep>/cells/<cell>) brings its sweep's other cells along: a claim
whose runs are missing says "not measured" and names them; one measured on part of the planned
seeds says how many it used. A run that has not finished (fewer evaluations than epochs) is left
out of the numbers wherever its (setting, method) has finished runs, and a sweep cell without
eval.csv yet is only listed as missing, so `ndrl plot results/sweeps/fig5-tier*/cells/*` reports
the tiers together. Claims about asymptotic returns stay "undecided" below the paper's 500k env
steps.
"""
import bisect
from collections import defaultdict
import math
import os

import numpy as np

from common import Claims, parse_args, plt, read_csv, save, write_csv_atomic, _write_atomic

METHODS = ("sac", "ode", "sde", "lode", "lsde", "mbpo")  # the paper's six, in its order
NAMES = {"sac": "SAC", "ode": "N-ODE", "sde": "N-SDE", "lode": "L-ODE", "lsde": "L-SDE", "mbpo": "MBPO"}
COLORS = {"sac": "0.25", "ode": "tab:blue", "sde": "tab:orange", "lode": "tab:green", "lsde": "tab:red",
          "mbpo": "tab:purple"}
STYLES = {"ode": "--", "lode": "--"}  # the ODE planners dashed, beside their SDE counterparts
MODEL_BASED = ("ode", "sde", "lode", "lsde", "mbpo")
TASKS = ("swimmer", "hopper", "walker2d")
VARIANTS = ("full", "no-pos", "no-vel")

PAPER_STEPS = 500_000  # the paper's budget: claims about asymptotic returns are decided only there
SMOOTH = 3             # evaluations in the trailing mean of "env steps to reach SAC's final return"
NOISE = 2.0            # a difference within NOISE standard errors (over seeds) is "within noise"
# Wall-time order of spec §14 item 7 (SAC < N-ODE < L-SDE < L-ODE ~ N-SDE << MBPO): the rank of
# each method; methods of equal rank are not compared.
TIME_RANK = {"sac": 0, "ode": 1, "lsde": 2, "lode": 3, "sde": 3, "mbpo": 4}


# --- reading configs: the subset of YAML the configs, sweep.yaml and yaml-cpp's output use ----------

def parse_flow(text):
    """A YAML value as these files write it: a flow map {k: v, ...} or list [a, ...] (nested),
    else a scalar, kept as text (quotes removed)."""
    text = text.strip()
    if text[:1] in "{[":
        return _flow(text, 0)[0]
    return text[1:-1] if len(text) > 1 and text[0] == text[-1] and text[0] in "'\"" else text


def _flow(s, i):
    while i < len(s) and s[i] == " ":
        i += 1
    if s[i] not in "{[":
        return _scalar(s, i, ",}]")
    close, out = ("}", {}) if s[i] == "{" else ("]", [])
    i += 1
    while True:
        while i < len(s) and s[i] in " ,":
            i += 1
        if i >= len(s):
            raise ValueError(f"unclosed '{close}' in {s!r}")
        if s[i] == close:
            return out, i + 1
        if isinstance(out, dict):
            key, i = _scalar(s, i, ":")
            value, i = _flow(s, i + 1)
            out[key] = value
        else:
            value, i = _flow(s, i)
            out.append(value)


def _scalar(s, i, stops):
    while i < len(s) and s[i] == " ":
        i += 1
    if i < len(s) and s[i] in "'\"":
        j = s.index(s[i], i + 1)
        return s[i + 1:j], j + 1
    j = i
    while j < len(s) and s[j] not in stops:
        j += 1
    return s[i:j].strip(), j


def read_yaml_map(path):
    """The top-level keys of a YAML block map: each value a scalar (text), a flow value, or, for
    an indented block below its key, the map of that block's own keys (deeper levels dropped)."""
    out, key, child = {}, None, None
    with open(path) as f:
        for raw in f:
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#") or line.lstrip().startswith("- "):
                continue
            indent = len(line) - len(line.lstrip())
            name, sep, value = line.strip().partition(":")
            if not sep:
                continue
            value = value.split(" #")[0].strip()
            if indent == 0:
                key, child = name.strip(), None
                out[key] = parse_flow(value) if value else {}
            elif key is not None and isinstance(out[key], dict) and indent == (child or indent):
                child = indent
                out[key][name.strip()] = parse_flow(value) if value else {}
    return out


# --- env settings ------------------------------------------------------------------------------

def setting_name(env, options):
    """The paper's name of an env setting: "hopper", "hopper no-pos", "walker2d no-vel", ...
    Hopper at fluid density 1 is the paper's stochastic hopper (spec D1) and has the plain name;
    any other density, and any other env option set, is named in brackets."""
    task = env.split("-")[0]
    if task not in TASKS:
        return env
    variant = next((v for v in VARIANTS[1:] if env.endswith("-" + v)), "full")
    name = task if variant == "full" else f"{task} {variant}"
    options = dict(options)
    extra = []
    if task == "hopper":
        density = float(options.pop("fluid_density", 0))  # the code's default (spec D1)
        if density != 1:
            extra.append(f"fluid density {density:g}")
    extra += [f"{k} {v}" for k, v in sorted(options.items())]
    return name + (f" ({', '.join(extra)})" if extra else "")


def setting_of(cfg):
    env, options = cfg.get("env", "?"), dict(cfg.get("env_options") or {})
    if isinstance(env, dict):  # an unresolved config: env: {name: ..., option: ...}
        options.update({k: v for k, v in env.items() if k != "name"})
        env = env.get("name", "?")
    return setting_name(env, options)


def method_of(cfg):
    """The method a run counts as: the config's `method` ("sde"), or, for a planner that does not
    plan in float32 (planning.precision bf16), a variant of it named for display ("N-SDE (bf16)"),
    kept apart from the paper's method and out of its claims."""
    method = cfg.get("method", "?")
    planning = cfg.get("planning")
    precision = str(planning.get("precision", "f32")) if isinstance(planning, dict) else "f32"
    return method if precision == "f32" else f"{NAMES.get(method, method)} ({precision})"


def task_variant(setting):
    """("hopper (fluid density 0)", "no-pos") for "hopper no-pos (fluid density 0)": the row and
    the column of the setting's panel, and whether it is one of the paper's named settings."""
    head, _, extra = setting.partition(" (")
    words = head.split(" ")
    variant = words[1] if len(words) > 1 and words[1] in VARIANTS else "full"
    return words[0] + (f" ({extra}" if extra else ""), variant


def setting_order(setting):
    row, variant = task_variant(setting)
    task = row.split(" ")[0]
    return (TASKS.index(task) if task in TASKS else len(TASKS), row, VARIANTS.index(variant))


def slug(setting):
    return "".join(c if c.isalnum() or c in "-." else "-" for c in setting.replace(" (", "_").rstrip(")"))


def fmt_steps(steps):
    return f"{steps / 1000:g}k"


# --- runs ----------------------------------------------------------------------------------------

class Run:
    """One run directory: its setting, method and seed, its learning curve (env steps -> mean
    evaluation return and episode length), wall times and Appendix B predictions."""

    def __init__(self, path):
        self.path = path
        cfg = read_yaml_map(os.path.join(path, "config.yaml"))
        self.setting, self.method = setting_of(cfg), method_of(cfg)
        self.seed = cfg.get("seed", path)
        self.epochs = int(cfg["epochs"]) if str(cfg.get("epochs", "")).isdigit() else None
        self.epoch_length = int(cfg["epoch_length"]) if str(cfg.get("epoch_length", "")).isdigit() else None
        returns, lengths = defaultdict(list), defaultdict(list)
        for r in read_csv(os.path.join(path, "eval.csv")):
            returns[int(r["env_steps"])].append(float(r["return"]))
            lengths[int(r["env_steps"])].append(float(r["length"]))
        self.steps = sorted(returns)
        self.returns = {s: float(np.mean(returns[s])) for s in self.steps}
        self.lengths = {s: float(np.mean(lengths[s])) for s in self.steps}
        self.complete = self.epochs is None or len(self.steps) >= self.epochs
        # Seconds per 1,000 env steps of each epoch after the first (epoch 0 holds the first
        # GAN's 5,000 iterations): "whole" from epoch_seconds (model training and evaluation
        # included), "stepping" from seconds_per_1000_steps (model training excluded).
        self.seconds = {"whole": [], "stepping": []}
        self.peak_rss_mib = None  # the run's peak resident memory (builds since 2026-12-18 log it)
        # What computed it (provenance.csv, a row per start): the thread counts and the CPUs
        # (builds since 2026-12-22 name the CPU) of the starts whose work its files hold; a run
        # without the file names neither.
        self.threads, self.cpus = set(), set()
        path_p = os.path.join(path, "provenance.csv")
        if os.path.exists(path_p):
            for r in surviving_starts(read_csv(path_p), os.path.join(path, "log.txt")):
                if str(r.get("threads", "")).isdigit():
                    self.threads.add(int(r["threads"]))
                if r.get("cpu"):
                    self.cpus.add(r["cpu"])
        # MBPO's model rollouts (mujoco-pipeline.md §9.2-§9.3): the transitions each one pushed
        # (metrics.csv, at the env step it ran) and each epoch's horizon (at the epoch's end), the
        # start states per rollout and the termination rule of POMDP variants from the config.
        mbpo = cfg.get("mbpo") if isinstance(cfg.get("mbpo"), dict) else {}
        self.rollout_batch = int(mbpo.get("rollout_batch", 100000))
        self.pomdp_termination = str(mbpo.get("pomdp_termination", "never"))
        self.rollouts, self.horizons = [], {}
        path_m = os.path.join(path, "metrics.csv")
        if os.path.exists(path_m):
            epoch_s, stepping = {}, {}
            for r in read_csv(path_m):
                if r["phase"] == "mbpo" and r["metric"] == "rollout_transitions":
                    self.rollouts.append((int(r["step"]), float(r["value"])))
                elif r["phase"] == "mbpo" and r["metric"] == "rollout_horizon":
                    self.horizons[int(r["step"])] = int(float(r["value"]))
                elif r["phase"] == "time" and r["metric"] == "epoch_seconds":
                    epoch_s[int(r["step"])] = float(r["value"])
                elif r["phase"] == "time" and r["metric"] == "seconds_per_1000_steps":
                    stepping[int(r["step"])] = float(r["value"])
                elif r["phase"] == "time" and r["metric"] == "peak_rss_mib":
                    self.peak_rss_mib = max(self.peak_rss_mib or 0.0, float(r["value"]))
            steps = sorted(epoch_s)
            whole = [1000.0 * epoch_s[s] / (s - p) for p, s in zip([0] + steps, steps) if s > p]
            self.seconds["whole"] = whole[1:] if len(whole) > 1 else whole
            st = [stepping[s] for s in sorted(stepping)]
            self.seconds["stepping"] = st[1:] if len(st) > 1 else st
        path_p = os.path.join(path, "predictions.csv")
        self.predictions = read_csv(path_p) if os.path.exists(path_p) else None

    def rollout_ends(self):
        """(rollouts of horizon 2 or more, those of them in which some row terminated before the
        horizon): a rollout that ran to the horizon with every row pushed rollout_batch x horizon
        transitions. A rollout belongs to the epoch whose end is the first at or after its step."""
        ends = sorted(self.horizons)
        longer = ended = 0
        for step, transitions in self.rollouts:
            i = bisect.bisect_left(ends, step)
            if i == len(ends) or self.horizons[ends[i]] < 2:
                continue
            longer += 1
            ended += transitions < self.rollout_batch * self.horizons[ends[i]]
        return longer, ended

    def energy(self):
        """fraction of the window -> energy distance between predicted and real observations."""
        return {float(r["fraction"]): float(r["energy_distance"]) for r in self.predictions or []}


def surviving_starts(rows, log_path):
    """The rows of provenance.csv whose starts computed the run's files: from the last start
    that began from nothing on (a start that found no checkpoints, e.g. on a machine that did not
    keep them, replaces the numbers of the starts before it). The `resumed` column says so; rows
    of builds before it (empty) are told from log.txt when it has one start line per row: a start
    went on from a checkpoint when the loop logged "resuming after epoch" before the next start."""
    flags = [str(r.get("resumed") or "") for r in rows]
    if "" in flags and os.path.exists(log_path):
        starts = []
        with open(log_path, errors="replace") as f:
            for line in f:
                if " info mujoco-planning: " in line and " into " in line:
                    starts.append("no")
                elif " resuming after epoch " in line and starts:
                    starts[-1] = "yes"
        if len(starts) == len(rows):
            flags = [f or s for f, s in zip(flags, starts)]
    fresh = [i for i, f in enumerate(flags) if f == "no"]
    return rows[fresh[-1]:] if fresh else rows


def sweep_dir_of(run_dir):
    cells = os.path.dirname(os.path.abspath(run_dir.rstrip("/")))
    sweep = os.path.dirname(cells)
    if os.path.basename(cells) == "cells" and os.path.isfile(os.path.join(sweep, "sweep.csv")):
        return sweep
    return None


def cell_state(cell_dir, listed):
    """A sweep cell's state as its sweep-status says (sweep.csv's copy may be older), and for
    a cell that has begun, how many evaluations its eval.csv holds."""
    state = listed
    status = os.path.join(cell_dir, "sweep-status")
    if os.path.exists(status):
        for line in open(status):
            if line.startswith("state:"):
                state = line.split(":", 1)[1].strip()
    evals = os.path.join(cell_dir, "eval.csv")
    if os.path.exists(evals):
        n = len({r["env_steps"] for r in read_csv(evals)})
        return state, n
    return state, 0


def planned_cells(sweep):
    """(setting, method, seed, why it is not among the finished runs) of every cell of a sweep."""
    spec = read_yaml_map(os.path.join(sweep, "sweep.yaml"))
    fixed = spec.get("overrides") if isinstance(spec.get("overrides"), dict) else {}
    epochs_fixed = fixed.get("epochs")
    out = []
    for row in read_csv(os.path.join(sweep, "sweep.csv")):
        cell_dir = os.path.join(sweep, row["dir"])
        cfg_path = os.path.join(cell_dir, "config.yaml")
        resolved = os.path.exists(cfg_path)
        cfg = read_yaml_map(cfg_path if resolved else os.path.join(sweep, row["config"]))
        settings = dict(fixed)
        settings.update(dict(kv.split("=", 1) for kv in row["overrides"].split(" ") if "=" in kv))
        if not resolved:  # the config copy, then the sweep's overrides and the cell's, as `ndrl sweep` runs it
            env = cfg.get("env", "?")
            env = dict(env) if isinstance(env, dict) else {"name": env}
            for key, value in settings.items():
                if key == "method":
                    cfg["method"] = value
                elif key == "seed":
                    cfg["seed"] = value
                elif key == "env":
                    env = {"name": value}
                elif key.startswith("env."):
                    env[key[4:]] = value
                elif key == "planning.precision":
                    cfg["planning"] = dict(cfg["planning"]) if isinstance(cfg.get("planning"), dict) else {}
                    cfg["planning"]["precision"] = value
            cfg["env"] = env
        epochs = cfg.get("epochs") if resolved else settings.get("epochs", epochs_fixed or cfg.get("epochs"))
        state, evals = cell_state(cell_dir, row["status"])
        if state == "done":
            why = "finished but not given"
        elif state == "pending" or evals == 0:
            why = state
        else:
            why = f"{state}, {evals} of {epochs or '?'} evaluations"
        out.append((setting_of(cfg), method_of(cfg), str(cfg.get("seed", "?")), why, row["dir"]))
    return out


def missing_text(missing):
    """[(seed, why)] as "seeds 0, 2 pending; seed 1 running, 17 of 20 evaluations"."""
    by_why = {}
    for seed, why in missing:
        by_why.setdefault(why, []).append(str(seed))
    return "; ".join(f"seed{'s' if len(seeds) > 1 else ''} {', '.join(seeds)} {why}" for why, seeds in by_why.items())


class Group:
    """The runs of one (setting, method): `runs` those used (the finished ones, or all when none
    has finished), `missing` [(seed, why)] the planned seeds not used."""

    def __init__(self):
        self.runs, self.missing = [], []

    @property
    def n(self):
        return len(self.runs)

    @property
    def planned(self):
        return len(self.runs) + len(self.missing)

    def steps(self):
        """The evaluation steps every used run reached."""
        return sorted(set.intersection(*[set(r.steps) for r in self.runs])) if self.runs else []

    def per_seed(self, steps):
        """[seed][step] evaluation returns."""
        return np.array([[r.returns[s] for s in steps] for r in self.runs])

    def seeds_text(self, name):
        text = f"{name} {self.n}" + (f" of {self.planned}" if self.planned > self.n else "") + \
               (" seed" if self.planned == 1 else " seeds")
        if self.runs and not all(r.complete for r in self.runs):
            text += " (not finished)"
        if self.missing:
            text += f" ({missing_text(self.missing)})"
        return text


def build_groups(run_dirs, all_dirs=None):
    """(setting, method) -> Group of the runs; `all_dirs` (default run_dirs) may add sweep cells
    without results yet, whose sweeps count too."""
    runs = [Run(d) for d in run_dirs]
    groups = defaultdict(Group)
    given = defaultdict(list)
    for r in runs:
        given[(r.setting, r.method)].append(r)
    for key, rs in given.items():
        # one run per seed (the same seed given twice, e.g. from two sweeps: the longest counts)
        by_seed = {}
        for r in sorted(rs, key=lambda r: len(r.steps)):
            if str(r.seed) in by_seed:
                groups[key].missing.append((by_seed[str(r.seed)].seed, f"also in {by_seed[str(r.seed)].path}, "
                                            f"{len(by_seed[str(r.seed)].steps)} evaluations (left out)"))
            by_seed[str(r.seed)] = r
        rs = list(by_seed.values())
        finished = [r for r in rs if r.complete]
        groups[key].runs = sorted(finished or rs, key=lambda r: str(r.seed))
        groups[key].missing += [(r.seed, f"not finished, {len(r.steps)} of {r.epochs} evaluations")
                                for r in rs if finished and not r.complete]
    used = {(r.setting, r.method, str(r.seed)) for g in groups.values() for r in g.runs}
    seen = set()
    sweeps = sorted({s for s in (sweep_dir_of(d) for d in (all_dirs or run_dirs)) if s})
    for sweep in sweeps:
        for setting, method, seed, why, cell in planned_cells(sweep):
            if (setting, method, seed) in used or (setting, method, seed) in seen:
                continue
            if any(str(s) == seed for s, _ in groups[(setting, method)].missing):
                continue
            seen.add((setting, method, seed))
            groups[(setting, method)].missing.append((seed, why))
    return runs, groups, sweeps


# --- statistics ----------------------------------------------------------------------------------

def iqm(x):
    """Interquartile mean, weighted so that exactly the middle half of the mass counts (as
    ndrl::stats::interquartile_mean, also for n not divisible by 4)."""
    x = np.sort(np.asarray(x, float))
    n = len(x)
    lo, hi = n / 4, 3 * n / 4
    w = np.clip(np.minimum(hi, np.arange(1, n + 1)) - np.maximum(lo, np.arange(n)), 0, None)
    return float(np.sum(w * x) / (hi - lo))


def iqm_interval(x, resamples, confidence, seed=0):
    """The IQM and its percentile bootstrap interval over seeds (as `ndrl plot SWEEP_DIR`'s
    summary.csv computes it; a numpy stream, so the bounds differ from summary.csv's in the
    last digits of the resampling noise)."""
    x = np.asarray(x, float)
    rng = np.random.default_rng(seed)
    values = np.sort([iqm(x[rng.integers(0, len(x), len(x))]) for _ in range(resamples)])
    return iqm(x), float(np.quantile(values, (1 - confidence) / 2)), float(np.quantile(values, (1 + confidence) / 2))


def compare(a, b):
    """a and b: per-seed values of two groups. (sign, difference of means, standard error): sign
    +1 / -1 when a's mean is above / below b's by more than NOISE standard errors of the
    difference (sample variances over seeds), 0 within them; with one seed on a side there is no
    noise estimate (se None) and the sign is that of the difference."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = float(a.mean() - b.mean())
    se = None
    if len(a) > 1 and len(b) > 1:
        se = float(math.sqrt(a.var(ddof=1) / len(a) + b.var(ddof=1) / len(b)))
    if se is not None and abs(d) <= NOISE * se:
        return 0, d, se
    return (1 if d > 0 else -1 if d < 0 else 0), d, se


def diff_text(d, se):
    if se is None:
        return f"difference {d:+.0f} (one seed on a side: no noise estimate)"
    return f"difference {d:+.0f} +- {se:.0f} (standard error over seeds; within noise if |difference| <= {NOISE:g} se)"


def energy_verdict(better, worse):
    """better, worse: per seed, {fraction of the window: energy distance}. Whether `better`'s
    predictions match the real observations better at every fraction both have: (True, False or
    None, the label of None, the numbers). At each fraction the means are compared as compare()
    does (beyond NOISE standard errors over seeds, or by sign with one seed on a side): lower
    everywhere holds, higher everywhere does not, and otherwise the claim is undecided, either
    within noise (no fraction clearly higher) or with the sign changing between fractions."""
    fractions = sorted(set.intersection(*[set(d) for d in better + worse]))
    parts, signs = [], []
    for f in fractions:
        b, w = [d[f] for d in better], [d[f] for d in worse]
        sign, d, se = compare(b, w)
        signs.append(sign)
        noise = "one seed on a side: no noise estimate" if se is None else f"+- {se:.3f}"
        parts.append(f"{100 * f:.0f}%: {np.mean(b):.3f} +- {np.std(b):.3f} vs {np.mean(w):.3f} +- {np.std(w):.3f} "
                     f"(difference {d:+.3f} {noise})")
    text = ", ".join(parts) + (f" (standard errors over seeds; within noise if |difference| <= {NOISE:g} se)"
                               if any("no noise" not in p for p in parts) else "")
    if signs and all(x < 0 for x in signs):
        return True, None, text
    if signs and all(x > 0 for x in signs):
        return False, None, text
    if any(x < 0 for x in signs) and any(x > 0 for x in signs):
        return None, "undecided (lower at some fractions only)", text
    within = [f"{100 * f:.0f}%" for f, x in zip(fractions, signs) if x == 0]
    return None, f"undecided (within noise at {', '.join(within)})", text


def best_method_verdict(method, *measures):
    """Whether `method` is the best on every measure ({method: per-seed values} each, e.g. the final
    return and the mean over the curve), each rival compared as compare() does (beyond NOISE
    standard errors over seeds): (True, False or None, the label of None). It holds when it is above
    every rival on every measure; it does not when on every measure some rival is above it; a rival
    above it on some measures only leaves it "best on one measure only", and otherwise the gaps
    are within noise."""
    signs = [[compare(values[method], values[m])[0] for m in values if m != method] for values in measures]
    if all(x > 0 for v in signs for x in v):
        return True, None
    if all(any(x < 0 for x in v) for v in signs):
        return False, None
    if any(x < 0 for v in signs for x in v):
        return None, "undecided (best on one measure only)"
    return None, "undecided (within noise)"


def trailing_mean(values, k=SMOOTH):
    values = np.asarray(values, float)
    return np.array([values[max(0, i - k + 1):i + 1].mean() for i in range(len(values))])


def first_reach(steps, curve, target):
    return next((s for s, v in zip(steps, curve) if v >= target - 1e-9), None)


def median(values):
    return float(np.median(values)) if values else None


# --- figures -------------------------------------------------------------------------------------

def draw_learning_curves(groups, out):
    settings = sorted({s for (s, _), g in groups.items() if g.runs}, key=setting_order)
    if not settings:
        return
    rows = sorted({task_variant(s)[0] for s in settings}, key=lambda r: setting_order(r))
    cols = [v for v in VARIANTS if any(task_variant(s)[1] == v for s in settings)]
    fig, axes = plt.subplots(len(rows), len(cols), figsize=(4.6 * len(cols), 3.4 * len(rows)), squeeze=False)
    for ax in axes.flat:
        ax.set_visible(False)
    for setting in settings:
        row, variant = task_variant(setting)
        ax = axes[rows.index(row)][cols.index(variant)]
        ax.set_visible(True)
        for method in sorted((m for (s, m), g in groups.items() if s == setting and g.runs), key=method_order):
            g = groups[(setting, method)]
            steps = g.steps()
            values = g.per_seed(steps)
            mean, std = values.mean(0), values.std(0)
            seeds = f"{g.n}" + (f"/{g.planned}" if g.planned > g.n else "")
            color, style = line_style(method)
            line, = ax.plot(np.array(steps) / 1000, mean, color=color, ls=style, lw=1.6,
                            label=f"{NAMES.get(method, method)} ({seeds} seed{'s' if g.planned != 1 else ''})")
            ax.fill_between(np.array(steps) / 1000, mean - std, mean + std, color=line.get_color(), alpha=0.15, lw=0)
        ax.set_title(setting, fontsize=11)
        ax.set_xlabel("env steps (thousands)", fontsize=9)
        ax.set_ylabel("evaluation return", fontsize=9)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("Evaluation return: mean over seeds, std shaded", fontsize=11)
    fig.tight_layout()
    save(fig, out, "learning_curve")


def base_method(method):
    """The paper's method a variant ("N-SDE (bf16)") is of, or None."""
    return next((m for m in METHODS if method.startswith(NAMES[m] + " (")), None)


def method_order(method):
    """The paper's order; a variant right after its method, anything else last."""
    if method in METHODS:
        return METHODS.index(method)
    base = base_method(method)
    return METHODS.index(base) + 0.5 if base else len(METHODS)


def line_style(method):
    """(colour, line style): a variant takes its method's colour, dotted."""
    if method in METHODS:
        return COLORS.get(method), STYLES.get(method, "-")
    base = base_method(method)
    return (COLORS.get(base), ":") if base else (None, "-")


def draw_predictions(groups, out):
    """Appendix B: per setting, a row per model-based method with predictions (its lowest seed),
    a column per window fraction; the PCA is fitted to the run's real observations (all three
    fractions, standardised), so a row's panels share their axes."""
    drawn = []
    for setting in sorted({s for s, _ in groups}, key=setting_order):
        methods = [m for m in METHODS if (setting, m) in groups and any(r.predictions for r in groups[(setting, m)].runs)]
        if not methods:
            continue
        fractions = sorted({float(r["fraction"]) for m in methods for run in groups[(setting, m)].runs
                            for r in run.predictions or []})
        fig, axes = plt.subplots(len(methods), len(fractions), figsize=(3.6 * len(fractions), 3.1 * len(methods)),
                                 squeeze=False)
        for i, method in enumerate(methods):
            runs = [r for r in groups[(setting, method)].runs if r.predictions]
            run = runs[0]
            rows = run.predictions
            obs_keys = [k for k in rows[0] if k.startswith("obs_")]
            data = np.array([[float(r[k]) for k in obs_keys] for r in rows])
            real = np.array([r["source"] == "real" for r in rows])
            mean, std = data[real].mean(0), data[real].std(0) + 1e-8
            z = (data - mean) / std
            _, _, vt = np.linalg.svd(z[real], full_matrices=False)
            pcs = z @ vt[:2].T
            energies = [r.energy() for r in runs]
            for j, frac in enumerate(fractions):
                ax = axes[i][j]
                at = np.array([abs(float(r["fraction"]) - frac) < 1e-9 for r in rows])
                ax.scatter(pcs[at & real, 0], pcs[at & real, 1], s=6, alpha=0.6, color="black", label="real", lw=0)  # the real one in black, as everywhere
                ax.scatter(pcs[at & ~real, 0], pcs[at & ~real, 1], s=7, alpha=0.55, color=COLORS[method],
                           label=NAMES[method], lw=0)
                e = [en[frac] for en in energies if frac in en]
                spread = f" (mean of {len(e)} seeds {np.mean(e):.3f})" if len(e) > 1 else ""
                ax.set_title(f"{NAMES[method]}, {frac * 100:.0f}% of the window\nenergy distance "
                             f"{run.energy().get(frac, float('nan')):.3f}{spread}", fontsize=9)
                ax.tick_params(labelsize=7)
                if j == 0:
                    ax.set_ylabel(f"PC 2 (seed {run.seed})", fontsize=8)
                    ax.legend(fontsize=7, loc="best", markerscale=2)
                if i == len(methods) - 1:
                    ax.set_xlabel("PC 1", fontsize=8)
            # the row's panels on the row's common limits
            xs, ys = pcs[:, 0], pcs[:, 1]
            def pad(v):  # a model that diverges does not shrink the real cloud to a dot
                lo, hi = np.percentile(v, 0.5), np.percentile(v, 99.5)
                return lo - 0.05 * (hi - lo) - 0.1, hi + 0.05 * (hi - lo) + 0.1
            for ax in axes[i]:
                ax.set_xlim(*pad(xs))
                ax.set_ylim(*pad(ys))
        fig.suptitle(f"{setting}: {len(rows) // 2 // len(fractions)} real and predicted observations, first two "
                     "principal components of the real ones", fontsize=10)
        fig.tight_layout()
        save(fig, out, f"pca_{slug(setting)}")
        drawn.append(setting)
    return drawn


# --- the table -----------------------------------------------------------------------------------

TABLE_HEADER = ["setting", "method", "n_seeds", "planned_seeds", "env_steps", "final_mean", "final_std", "iqm",
                "iqm_low", "iqm_high", "curve_mean", "final_episode_length", "s_per_1000_steps",
                "s_per_1000_steps_no_model", "peak_rss_mib", "missing"]


def table_rows(groups, resamples, confidence):
    rows = []
    for (setting, method) in sorted(groups, key=lambda k: (setting_order(k[0]), method_order(k[1]))):
        g = groups[(setting, method)]
        missing = missing_text(g.missing)
        if not g.runs:
            rows.append([setting, NAMES.get(method, method), 0, g.planned] + [""] * 11 + [missing])
            continue
        steps = g.steps()
        finals = g.per_seed(steps)[:, -1]
        estimate, low, high = iqm_interval(finals, resamples, confidence)
        whole = median([v for r in g.runs for v in r.seconds["whole"]])
        stepping = median([v for r in g.runs for v in r.seconds["stepping"]])
        peaks = [r.peak_rss_mib for r in g.runs if r.peak_rss_mib]  # builds since 2026-12-18
        rows.append([setting, NAMES.get(method, method), g.n, g.planned, steps[-1], f"{finals.mean():.1f}",
                     f"{finals.std():.1f}", f"{estimate:.1f}", f"{low:.1f}", f"{high:.1f}",
                     f"{g.per_seed(steps).mean():.1f}", f"{np.mean([r.lengths[steps[-1]] for r in g.runs]):.0f}",
                     "" if whole is None else f"{whole:.1f}", "" if stepping is None else f"{stepping:.1f}",
                     f"{np.mean(peaks):.0f}" if peaks else "", missing])
    return rows


def write_table(rows, out, resamples, confidence):
    write_csv_atomic(os.path.join(out, "fig5_table.csv"), TABLE_HEADER, rows)
    lines = [f"| setting | method | seeds | env steps | final return (mean ± std) | IQM [{confidence:.0%} bootstrap "
             "interval] | s per 1,000 env steps | peak memory (MiB) |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        seeds = f"{r[2]}" + (f" of {r[3]}" if r[3] != r[2] else "")
        if not r[2]:
            lines.append(f"| {r[0]} | {r[1]} | 0 of {r[3]} | | not measured | | | |")
            continue
        lines.append(f"| {r[0]} | {r[1]} | {seeds} | {int(r[4]):,} | {float(r[5]):.0f} ± {float(r[6]):.0f} | "
                     f"{float(r[7]):.0f} [{float(r[8]):.0f}, {float(r[9]):.0f}] | {r[12]} | {r[14]} |")
    lines += ["", f"Final return: the mean evaluation return (25 episodes) at the last evaluation every seed reached; "
                  f"std over seeds (population); IQM over seeds with a percentile bootstrap interval ({resamples} "
                  "resamples). Wall time: median over the epochs after the first, whole epoch (model training and "
                  "evaluation included). Peak memory: the run's process, mean over seeds (runs of builds before "
                  "2026-12-18 do not record it)."]
    _write_atomic(os.path.join(out, "fig5_table.md"), "\n".join(lines) + "\n")
    print(os.path.join(out, "fig5_table.csv"))


# --- the claims ----------------------------------------------------------------------------------

class Setting:
    """The groups of one setting, as the claims read them."""

    def __init__(self, name, groups):
        self.name = name
        self.groups = {m: g for (s, m), g in groups.items() if s == name}

    def has(self, m):
        return m in self.groups and self.groups[m].n > 0

    def measured(self):
        """The paper's methods with finished runs here. A variant (e.g. "N-SDE (bf16)") or any other
        method has its curve and table row, but no part in the paper's claims."""
        return [m for m in METHODS if self.has(m)]

    def lacking(self, methods):
        """"not measured" text for the methods without runs, or None when all have runs."""
        missing = [m for m in methods if not self.has(m)]
        if not missing:
            return None
        parts = []
        for m in missing:
            g = self.groups.get(m)
            if g and g.missing:
                parts.append(f"no finished {NAMES.get(m, m)} run on {self.name} ({missing_text(g.missing)})")
            else:
                parts.append(f"no {NAMES.get(m, m)} run on {self.name} (none among the given runs or their sweeps)")
        return "; ".join(parts)

    def common(self, methods):
        """The evaluation steps every used run of `methods` reached."""
        sets = [set(self.groups[m].steps()) for m in methods]
        return sorted(set.intersection(*sets)) if sets else []

    def seeds(self, methods):
        return ", ".join(self.groups[m].seeds_text(NAMES.get(m, m)) for m in methods if m in self.groups)

    def budget(self, methods, steps):
        return f"at {steps[-1]:,} env steps; seeds: {self.seeds(methods)}"


def undecided_at(steps):
    return f"undecided at {fmt_steps(steps[-1])}"



def lsde_and_rivals(claims, s, name, claim):
    """The methods run on setting `s` and their common evaluation steps, when L-SDE and at least
    one other method were run there; otherwise records `claim` as not measured and gives None."""
    others = [m for m in s.measured() if m != "lsde"]
    if not s.has("lsde") or not others:
        claims.not_measured(claim, s.lacking(["lsde"]) or f"no method beside L-SDE on {name}")
        return None
    methods = s.measured()
    return methods, s.common(methods)

def claims_of(groups, run_dirs):
    """The Claims of spec §14 on these groups (setting, method) -> Group."""
    claims = Claims("mujoco-planning (Fig. 5 and Appendix B)", run_dirs)
    names = sorted({s for s, _ in groups}, key=setting_order)
    settings = {n: Setting(n, groups) for n in names}

    def at(name):
        return settings.get(name) or Setting(name, {})

    # §14 item 1, per setting, and over the 9 settings
    outcomes = []  # per setting: True, False or None
    for name in names:
        s = settings[name]
        claim = f"{name}: L-SDE gives the best asymptotic return (§14 item 1)"
        measured = lsde_and_rivals(claims, s, name, claim)
        if measured is None:
            continue
        methods, steps = measured
        final = {m: s.groups[m].per_seed(steps)[:, -1] for m in methods}
        ranking = ", ".join(f"{NAMES.get(m, m)} {final[m].mean():.0f} +- {final[m].std():.0f}"
                            for m in sorted(methods, key=lambda m: -final[m].mean()))
        best = max(methods, key=lambda m: final[m].mean())
        absent = [NAMES[m] for m in METHODS if not s.has(m)]
        text = (f"{s.budget(methods, steps)}: final returns (mean +- std over seeds) {ranking}"
                + (f"; methods without runs: {', '.join(absent)}" if absent else ""))
        if steps[-1] < PAPER_STEPS:
            claims.check(claim, None, f"asymptotic: the paper's curves run to {PAPER_STEPS:,} env steps; {text}",
                         undecided=undecided_at(steps))
            outcomes.append(None)
        else:
            claims.check(claim, best == "lsde", text)
            outcomes.append(best == "lsde")
    paper_settings = [t if v == "full" else f"{t} {v}" for t in TASKS for v in VARIANTS]
    not_run = [n for n in paper_settings if not at(n).has("lsde")]
    claims.check("L-SDE gives the best asymptotic return in every one of the 9 MuJoCo settings (§14 item 1)",
                 False if False in outcomes else None if (not_run or None in outcomes) else True,
                 "per setting above; settings without L-SDE runs: " + (", ".join(not_run) or "none"))

    # §14 item 2: SDE planners against their ODE counterparts
    for name in names:
        s = settings[name]
        for sde, ode in (("sde", "ode"), ("lsde", "lode")):
            if sde not in s.groups and ode not in s.groups:
                continue
            faster = f"{name}: {NAMES[sde]} learns faster than {NAMES[ode]} (higher mean return over the evaluations, §14 item 2)"
            higher = f"{name}: {NAMES[sde]} converges to a higher return than {NAMES[ode]} (§14 item 2)"
            missing = s.lacking([sde, ode])
            if missing:
                claims.not_measured(faster, missing)
                claims.not_measured(higher, missing)
                continue
            steps = s.common([sde, ode])
            a, b = s.groups[sde].per_seed(steps), s.groups[ode].per_seed(steps)
            sign, d, se = compare(a.mean(1), b.mean(1))
            claims.check(faster, None if sign == 0 else sign > 0,
                         f"{s.budget([sde, ode], steps)}: mean return over the {len(steps)} evaluations {NAMES[sde]} "
                         f"{a.mean():.0f} vs {NAMES[ode]} {b.mean():.0f}, {diff_text(d, se)}",
                         undecided="undecided (within noise)")
            fa, fb = a[:, -1], b[:, -1]
            text = (f"{s.budget([sde, ode], steps)}: final return {NAMES[sde]} {fa.mean():.0f} +- {fa.std():.0f} vs "
                    f"{NAMES[ode]} {fb.mean():.0f} +- {fb.std():.0f}")
            if steps[-1] < PAPER_STEPS:
                claims.check(higher, None, f"asymptotic: the paper's curves run to {PAPER_STEPS:,} env steps; {text}",
                             undecided=undecided_at(steps))
            else:
                sign, d, se = compare(fa, fb)
                claims.check(higher, None if sign == 0 else sign > 0, f"{text}, {diff_text(d, se)}",
                             undecided="undecided (within noise)")

    # §14 item 3: env steps to reach SAC's final return
    early = [n for n in names if task_variant(n)[0] in ("hopper", "walker2d")]
    for name in sorted(set(early) | {"hopper", "walker2d"}, key=setting_order):
        s = at(name)
        for m in ("sde", "lsde"):
            claim = f"{name}: {NAMES[m]} needs fewer env steps than SAC to reach SAC's final return (§14 item 3)"
            missing = s.lacking(["sac", m])
            if missing:
                claims.not_measured(claim, missing)
                continue
            reach, faster, text = reach_sac(s, [m])
            claims.check(claim, faster[m], text, undecided="undecided (within noise)")
    swimmers = [n for n in names if task_variant(n)[0] == "swimmer"]
    for name in swimmers or ["swimmer"]:
        s = at(name)
        claim = (f"{name}: no model-based planner needs fewer env steps than SAC to reach SAC's final return "
                 "(no model-based gain in swimmer, §14 item 3)")
        planners = [m for m in MODEL_BASED if s.has(m)]
        if not s.has("sac") or not planners:
            claims.not_measured(claim, s.lacking(["sac"] + (["sde", "lsde"] if not planners else [])))
            continue
        reach, faster, text = reach_sac(s, planners)
        absent = [NAMES[m] for m in MODEL_BASED if not s.has(m)]
        # no gain: no planner faster beyond noise, and none ahead of SAC on the mean curves either
        earlier = any(reach[m] is not None and reach[m] < reach["sac"] for m in planners)
        no_gain = False if any(faster[m] for m in planners) else (None if earlier else True)
        claims.check(claim, no_gain,
                     text + (f"; model-based methods without runs: {', '.join(absent)}" if absent else ""),
                     undecided="undecided (within noise)")

    # §14 item 4: L-SDE the best-performing method in the hopper POMDPs
    for name in ("hopper no-pos", "hopper no-vel"):
        s = at(name)
        claim = f"{name}: L-SDE is the best-performing method (highest final return and mean return over the curve, §14 item 4)"
        measured = lsde_and_rivals(claims, s, name, claim)
        if measured is None:
            continue
        methods, steps = measured
        final = {m: s.groups[m].per_seed(steps)[:, -1] for m in methods}
        curve = {m: s.groups[m].per_seed(steps).mean(1) for m in methods}
        rivals = [m for m in methods if m != "lsde"]
        holds, label = best_method_verdict("lsde", final, curve)
        absent = [NAMES[m] for m in METHODS if not s.has(m)]

        def ranked(values):
            order = sorted(values, key=lambda m: -values[m].mean())
            return ", ".join(f"{NAMES[m]} {values[m].mean():.0f}" for m in order)

        def against(values):
            return "; ".join(f"vs {NAMES[m]} {diff_text(*compare(values['lsde'], values[m])[1:])}" for m in rivals)
        claims.check(claim, holds,
                     f"{s.budget(methods, steps)}: final return {ranked(final)} (L-SDE {against(final)}); "
                     f"mean over the curve {ranked(curve)} (L-SDE {against(curve)})" +
                     (f"; methods without runs: {', '.join(absent)}" if absent else ""),
                     undecided=label)

    # §14 item 5: MBPO
    def mbpo_against_sdes(name, measure):
        s = at(name)
        what = "converges more slowly than the SDE planners N-SDE and L-SDE (lower mean return over the curve" \
            if measure == "curve" else "ends below the SDE planners N-SDE and L-SDE (lower final return"
        claim = f"{name}: MBPO {what}, §14 item 5)"
        sdes = [m for m in ("sde", "lsde") if s.has(m)]
        if not s.has("mbpo") or not sdes:
            claims.not_measured(claim, s.lacking(["mbpo", "sde", "lsde"]))
            return
        steps = s.common(["mbpo"] + sdes)
        value = (lambda m: s.groups[m].per_seed(steps).mean(1)) if measure == "curve" else \
            (lambda m: s.groups[m].per_seed(steps)[:, -1])
        signs, parts = [], []
        for m in sdes:
            sign, d, se = compare(value("mbpo"), value(m))
            signs.append(sign)
            parts.append(f"MBPO {value('mbpo').mean():.0f} vs {NAMES[m]} {value(m).mean():.0f}, {diff_text(d, se)}")
        holds = True if all(x < 0 for x in signs) else False if any(x > 0 for x in signs) else None
        lack = s.lacking(["sde", "lsde"])
        claims.check(claim, holds, f"{s.budget(['mbpo'] + sdes, steps)}: " + "; ".join(parts) +
                     (f"; {lack}" if lack else ""), undecided="undecided (within noise)")

    mbpo_against_sdes("hopper", "curve")
    s = at("walker2d")
    claim = "walker2d: MBPO (horizon 1) is roughly on par with L-SDE (their final mean +- std bands overlap, §14 item 5)"
    missing = s.lacking(["mbpo", "lsde"])
    if missing:
        claims.not_measured(claim, missing)
    else:
        steps = s.common(["mbpo", "lsde"])
        a, b = s.groups["mbpo"].per_seed(steps)[:, -1], s.groups["lsde"].per_seed(steps)[:, -1]
        gap, band = abs(a.mean() - b.mean()), a.std() + b.std()
        claims.check(claim, None if band == 0 else bool(gap <= band),
                     f"{s.budget(['mbpo', 'lsde'], steps)}: final return MBPO {a.mean():.0f} +- {a.std():.0f}, L-SDE "
                     f"{b.mean():.0f} +- {b.std():.0f}: gap {gap:.0f}, sum of the stds {band:.0f}",
                     undecided="undecided (one seed each: no spread)")
    mbpo_against_sdes("swimmer", "final")
    for name in ("hopper no-pos", "hopper no-vel"):
        mbpo_against_sdes(name, "final")
        s = at(name)
        claim = (f"{name}: MBPO fails completely (its final return no higher than the best return any method had at "
                 "the first evaluation, §14 item 5)")
        if not s.has("mbpo"):
            claims.not_measured(claim, s.lacking(["mbpo"]))
            continue
        methods = s.measured()
        steps = s.common(methods)
        first = {m: s.groups[m].per_seed(steps)[:, 0].mean() for m in methods}
        final = {m: s.groups[m].per_seed(steps)[:, -1].mean() for m in methods}
        lengths = [r.lengths[steps[-1]] for r in s.groups["mbpo"].runs]
        bar = max(first.values())
        # The paper's explanation (§14 item 5): termination in a partially observed task. Which
        # rule the runs' rollouts followed, and whether any rollout row ended before the horizon.
        runs = s.groups["mbpo"].runs
        ends = [r.rollout_ends() for r in runs if r.rollouts]
        rollouts = ""
        if ends:
            rules = sorted({r.pomdp_termination for r in runs if r.rollouts})
            longer, ended = sum(e[0] for e in ends), sum(e[1] for e in ends)
            rollouts = (f"; its model rollouts (mbpo.pomdp_termination {', '.join(rules)}; never is the code's rule, "
                        "§9.3): " + (f"rows ended before the horizon in {ended} of {longer} rollouts of horizon 2 or "
                                     "more" if longer else "no rollout of horizon 2 or more"))
        claims.check(claim, bool(final["mbpo"] <= bar),
                     f"{s.budget(methods, steps)}: MBPO {first['mbpo']:.0f} at {steps[0]:,} and {final['mbpo']:.0f} at "
                     f"{steps[-1]:,} (mean episode length {np.mean(lengths):.0f}); best first evaluation {bar:.0f} "
                     f"({NAMES.get(max(first, key=first.get))}); final returns " +
                     ", ".join(f"{NAMES.get(m, m)} {final[m]:.0f}" for m in methods) + rollouts)

    # Appendix B (§14 item 6): energy distances of the predictions
    for name, pairs in (("hopper", (("sde", "ode"), ("lsde", "lode"))), ("hopper no-pos", (("lsde", "sde"),)),
                        ("hopper no-vel", (("lsde", "sde"),))):
        s = at(name)
        for better, worse in pairs:
            claim = (f"{name}: {NAMES[better]}'s predicted observations match the real ones better than "
                     f"{NAMES[worse]}'s (lower energy distance at 20, 60 and 100% of the window; Appendix B, §14 item 6)")
            missing = s.lacking([better, worse])
            if missing:
                claims.not_measured(claim, missing)
                continue
            e = {m: [r.energy() for r in s.groups[m].runs if r.predictions] for m in (better, worse)}
            if not e[better] or not e[worse]:
                claims.not_measured(claim, "no predictions.csv in the " +
                                    " and ".join(NAMES[m] for m in (better, worse) if not e[m]) + f" runs of {name}")
                continue
            holds, label, text = energy_verdict(e[better], e[worse])
            claims.check(claim, holds,
                         f"energy distance (mean +- std over seeds; {NAMES[better]} {len(e[better])}, {NAMES[worse]} "
                         f"{len(e[worse])} seeds), {NAMES[better]} vs {NAMES[worse]}: " + text, undecided=label)

    # §14 item 7: wall time
    for name in sorted(set(names) | {"walker2d"}, key=setting_order):
        s = at(name)
        timed = [m for m in s.measured() if any(r.seconds["whole"] for r in s.groups[m].runs)]
        claim = (f"{name}: wall time per 1,000 env steps grows SAC < N-ODE < L-SDE < L-ODE ~ N-SDE << MBPO (§14 item 7; "
                 "the paper's walker2d ratios 1 : 2 : 3 : 4 : 4 : 18 on one A100)")
        if len(timed) < 2:
            if name == "walker2d" or s.measured():
                claims.not_measured(claim, (f"wall time of {NAMES.get(timed[0], timed[0])} only" if timed else
                                            f"no timed run on {name}") + "; it needs two methods or more")
            continue
        whole = {m: median([v for r in s.groups[m].runs for v in r.seconds["whole"]]) for m in timed}
        stepping = {m: median([v for r in s.groups[m].runs for v in r.seconds["stepping"]]) for m in timed}
        wrong = [f"{NAMES[a]} ({whole[a]:.1f} s) not below {NAMES[b]} ({whole[b]:.1f} s)"
                 for a in timed for b in timed
                 if a in TIME_RANK and b in TIME_RANK and TIME_RANK[a] < TIME_RANK[b] and whole[a] >= whole[b]]
        ref = whole.get("sac")
        # Seconds compare only between runs of one thread count (and one CPU, where the runs name it).
        threads = {m: sorted({t for r in s.groups[m].runs for t in r.threads}) for m in timed}
        cpus = sorted({c for m in timed for r in s.groups[m].runs for c in r.cpus})
        counts = sorted({t for m in timed for t in threads[m]})
        mixed = []
        if len(counts) > 1:
            mixed.append("threads per run " + ", ".join(
                f"{NAMES.get(m, m)} {'/'.join(map(str, threads[m])) or 'not recorded'}" for m in timed))
        if len(cpus) > 1:
            mixed.append("CPUs " + "; ".join(cpus))
        how = (f"{counts[0]} CPU thread(s) per run" if len(counts) == 1 else
               "CPU threads per run not recorded" if not counts else "runs of different thread counts")
        claims.check(claim, None if mixed else not wrong,
                     f"seconds per 1,000 env steps, median over the epochs after the first, whole epoch (model "
                     f"training and evaluation included; in brackets without model training); {how}; "
                     f"seeds: {s.seeds(timed)}: " +
                     ", ".join(f"{NAMES.get(m, m)} {whole[m]:.1f} s" + (f" = {whole[m] / ref:.1f}x SAC" if ref else "") +
                               (f" [{stepping[m]:.1f} s]" if stepping.get(m) is not None else "")
                               for m in sorted(timed, key=lambda m: whole[m])) +
                     (f"; out of order: {'; '.join(wrong)}" if wrong else "") +
                     (f"; not comparable: {'; '.join(mixed)}" if mixed else ""),
                     undecided="undecided (runs of different thread counts or CPUs)")

    # §10: MBPO's memory against the other methods of its setting (peak resident memory)
    for name in names:
        s = at(name)
        if not s.has("mbpo"):
            continue
        claim = (f"{name}: MBPO uses several times the memory of the other methods (peak resident memory at least "
                 "2x each; the paper: about 3x, §10)")
        peak = {m: [r.peak_rss_mib for r in s.groups[m].runs if r.peak_rss_mib] for m in s.measured()}
        peak = {m: float(np.mean(v)) for m, v in peak.items() if v}
        others = [m for m in peak if m != "mbpo"]
        if "mbpo" not in peak or not others:
            claims.not_measured(claim, "no peak memory recorded for " + (
                "MBPO" if "mbpo" not in peak else "any other method") + f" on {name} (runs of builds before 2026-12-18 "
                "do not record it)")
            continue
        ratios = {m: peak["mbpo"] / peak[m] for m in others}
        holds = True if min(ratios.values()) >= 2.0 else False if max(ratios.values()) < 1.5 else None
        claims.check(claim, holds,
                     "peak resident memory of the run's process, mean over seeds: MBPO " + f"{peak['mbpo']:.0f} MiB; " +
                     ", ".join(f"{NAMES.get(m, m)} {peak[m]:.0f} MiB (MBPO {ratios[m]:.1f}x)"
                               for m in sorted(others, key=lambda m: -peak[m])),
                     undecided="undecided (between 1.5x and 2x of some method)")

    # §14 item 8: the evaluation schedule
    runs = [r for g in groups.values() for r in g.runs]
    if runs:
        bad = [f"{r.path}: {', '.join(map(str, r.steps[:3]))}, ..." for r in runs
               if r.steps != [(r.epoch_length or r.steps[0]) * (i + 1) for i in range(len(r.steps))]]
        claims.check("every run evaluates once per epoch, the first time after one epoch of counted env steps "
                     "(5,000 at the paper's values; §14 item 8)",
                     not bad, f"{len(runs) - len(bad)} of {len(runs)} runs" + (f"; not: {'; '.join(bad)}" if bad else ""))
    return claims


def reach_sac(s, methods):
    """Env steps at which SAC and each method first reach SAC's final return, on the mean curves
    over seeds smoothed by a trailing mean of SMOOTH evaluations (a single lucky evaluation does
    not count); SAC's final return is its smoothed curve's last point. The verdict per method
    (`faster`: True, False, or None within noise) takes the same noise rule as the other
    comparisons, on each seed's own smoothed curve: the steps at which it first reaches that
    return, a seed that never does counted as one evaluation past the budget, against SAC's seeds
    likewise. With no noise at all (every seed alike) a tie is not fewer steps."""
    all_methods = ["sac"] + methods
    steps = s.common(all_methods)
    smooth = {m: trailing_mean(s.groups[m].per_seed(steps).mean(0)) for m in all_methods}
    target = smooth["sac"][-1]
    reach = {m: first_reach(steps, smooth[m], target) for m in all_methods}
    raw = {m: first_reach(steps, s.groups[m].per_seed(steps).mean(0), target) for m in all_methods}
    per_seed = {m: [first_reach(steps, trailing_mean(v), target) for v in s.groups[m].per_seed(steps)]
                for m in all_methods}
    past = steps[-1] + (steps[-1] - steps[-2] if len(steps) > 1 else steps[-1])  # "never", one evaluation on

    def counted(xs):
        return [past if x is None else x for x in xs]
    faster, diffs = {}, []
    for m in methods:
        sign, d, se = compare(counted(per_seed[m]), counted(per_seed["sac"]))
        faster[m] = True if sign < 0 else False if sign > 0 or se == 0 else None  # se 0 and sign 0: a tie
        spread = ("one seed on a side: no noise estimate" if se is None else
                  f"+- {se:,.0f}, standard error over seeds; within noise if |difference| <= {NOISE:g} se")
        diffs.append(f"{NAMES.get(m, m)} minus SAC {d:+,.0f} env steps ({spread})")

    def when(x):
        return "never" if x is None else f"{x:,}"
    text = (f"{s.budget(all_methods, steps)}: SAC's final return {target:.0f} (mean of its last {SMOOTH} evaluations); "
            f"first evaluation whose {SMOOTH}-evaluation trailing mean reaches it: " +
            ", ".join(f"{NAMES.get(m, m)} {when(reach[m])}" for m in all_methods) +
            "; per seed: " + ", ".join(f"{NAMES.get(m, m)} " + "/".join(when(x) for x in per_seed[m])
                                       for m in all_methods) +
            "; unsmoothed mean curves: " + ", ".join(f"{NAMES.get(m, m)} {when(raw[m])}" for m in all_methods) +
            f"; over seeds, never counted as {past:,}: " + "; ".join(diffs))
    return reach, faster, text


def aggregate_settings(sweeps):
    """(bootstrap resamples, confidence) of the sweeps' `aggregate` (the same for all, else the defaults)."""
    found = set()
    for sweep in sweeps:
        spec = read_yaml_map(os.path.join(sweep, "sweep.yaml")).get("aggregate")
        spec = spec if isinstance(spec, dict) else {}
        found.add((int(spec.get("bootstrap_resamples", 2000)), float(spec.get("confidence", 0.95))))
    return found.pop() if len(found) == 1 else (2000, 0.95)


def main():
    # A sweep cell without eval.csv yet (just started) is left to the sweep's list of what is missing.
    args = parse_args(__doc__, needs=("eval.csv",), may_lack=lambda run: sweep_dir_of(run) is not None)
    _, groups, sweeps = build_groups(args.run_dirs, args.given)
    draw_learning_curves(groups, args.out)
    draw_predictions(groups, args.out)
    resamples, confidence = aggregate_settings(sweeps)
    write_table(table_rows(groups, resamples, confidence), args.out, resamples, confidence)
    claims_of(groups, args.run_dirs).write(args.out)


if __name__ == "__main__":
    main()
