"""Figures of the cartpole-adaptation experiment (the paper's Fig. 4).

adaptation: mean return against target pole length for each policy, the mean over the given
runs (seeds) with the std over seeds shaded, one panel per setting; data_efficiency: the
validation rollout MSE of the augmented model on 2k target transitions beside N-ODEs trained
from scratch on the same 2k and on far more target data. claims.txt / claims.csv: spec §12 items
5-8 checked on the mean-over-seeds curves, on the pole lengths each claim names (deterministic
1.8-3.2, stochastic 2.6-3.8). A gap of at most CLOSE (25 of the 500 cap) at one length is a tie:
"a beats b" needs a never behind by more than that and ahead by more than MARGIN on the mean; a
decline needs a rank trend and a fitted drop of more than DROP. "Nearly identical" allows no
length apart by more than CLOSE; the stochastic ensemble's "comparable, with occasional drops"
allows DROPS such lengths. The adaptation gain (item 8) is an adapted policy's mean margin over
the source, compared between the settings. adaptation_summary.csv: the figure's points, one row
per (setting, pole length, policy): the seeds, the mean over seeds of the per-seed mean returns,
their std over seeds (population, as shaded) and the lowest and highest seed.
"""
from collections import defaultdict
import os

import numpy as np

from common import Claims, parse_args, plt, read_csv, save, spearman, write_csv_atomic

NAMES = {"source": "non-adapted source", "ode": "N-ODE adapted", "sde": "N-SDE drift adapted",
         "ens": "ensemble adapted", "scratch": "SAC from scratch (2k)"}
COLORS = {"source": "0.35", "ode": "tab:blue", "sde": "tab:orange", "ens": "tab:green", "scratch": "tab:red"}


def main():
    args = parse_args(__doc__, needs=("adaptation.csv",))
    # (setting, policy) -> pole length -> [per-seed mean returns]
    curves = defaultdict(lambda: defaultdict(list))
    efficiency = defaultdict(list)  # (setting, model, train transitions) -> [per-seed raw MSEs]
    runs_of = defaultdict(int)  # setting -> runs (seeds)
    episodes = set()  # evaluation episodes per cell
    for run in args.run_dirs:
        rows = read_csv(os.path.join(run, "adaptation.csv"))
        run_settings = {r["setting"] for r in rows}  # one per run
        for r in rows:
            curves[(r["setting"], r["policy"])][float(r["pole_length"])].append(float(r["mean_return"]))
            episodes.add(int(float(r["episodes"])))
        for setting in run_settings:
            runs_of[setting] += 1
        path = os.path.join(run, "data_efficiency.csv")
        if os.path.exists(path) and len(run_settings) == 1:
            for r in read_csv(path):
                efficiency[(next(iter(run_settings)), r["model"], int(r["train_transitions"]))].append(
                    float(r["val_mse_raw"]))

    settings = sorted({s for s, _ in curves})
    fig, axes = plt.subplots(1, len(settings), figsize=(6.2 * len(settings), 4.4), squeeze=False)
    for ax, setting in zip(axes[0], settings):
        present = [p for p in NAMES if (setting, p) in curves]
        step = min(np.diff(sorted({L for p in present for L in curves[(setting, p)]})), default=0.2)
        for k, policy in enumerate(present):
            by_length = curves[(setting, policy)]
            lengths = np.array(sorted(by_length))
            mean = np.array([np.mean(by_length[L]) for L in lengths])
            std = np.array([np.std(by_length[L]) for L in lengths])
            # +-1 std over seeds as error bars, clipped to the returns an episode can have (0 to
            # the cap), each policy a little to the side so that overlapping ones stay apart
            # (filled bands of five policies hid one another).
            shift = (k - (len(present) - 1) / 2) * 0.12 * step
            low, high = mean - np.maximum(mean - std, 0), np.minimum(mean + std, 500) - mean
            ax.errorbar(lengths + shift, mean, yerr=[low, high], marker="o", ms=3, lw=1.3, elinewidth=0.9, capsize=2,
                        color=COLORS[policy], label=NAMES[policy])
        ax.set_xlabel("target pole length L (source L = 1)")
        ax.set_ylabel(f"mean return over {next(iter(episodes)):,} episodes (cap 500)" if len(episodes) == 1
                      else "mean return (cap 500)")
        ax.set_ylim(0, 520)
        ax.set_title(f"{setting} CartPole, {runs_of[setting]} seed(s): mean ± std over seeds")
        ax.grid(alpha=0.3, lw=0.5)
    legend = {}  # every policy once, in NAMES's order, below the panels, off the data
    for ax in axes[0]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            legend.setdefault(lab, h)
    order = [NAMES[p] for p in NAMES if NAMES[p] in legend]
    handles, labels = [legend[lab] for lab in order], order
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    save(fig, args.out, "adaptation")

    eff_settings = sorted({k[0] for k in efficiency})
    if eff_settings:
        fig, axes = plt.subplots(1, len(eff_settings), figsize=(5.5 * len(eff_settings), 3.4), squeeze=False)
        for ax, setting in zip(axes[0], eff_settings):
            keys = sorted((k for k in efficiency if k[0] == setting), key=lambda k: (k[1] != "augmented", k[2]))
            values = [np.mean(efficiency[k]) for k in keys]
            errors = [np.std(efficiency[k]) for k in keys]
            for i, (k, v, e) in enumerate(zip(keys, values, errors)):  # points: bars mislead on a log axis
                ax.errorbar([i], [v], yerr=[[min(e, 0.9 * v)], [e]], fmt="o", ms=7, capsize=4,
                            color="tab:blue" if k[1] == "augmented" else "0.4")
            ax.set_xticks(range(len(keys)))
            ax.set_xticklabels([f"{m}\n{n:,} transitions" for _, m, n in keys], fontsize=8)
            ax.set_ylabel("validation rollout MSE (raw units)")
            ax.set_yscale("log")
            ax.set_xlim(-0.5, len(keys) - 0.5)
            ax.set_title(f"{setting}: the augmented target model, {len(efficiency[keys[0]])} seed(s)", fontsize=9)
        fig.tight_layout()
        save(fig, args.out, "data_efficiency")
    write_csv_atomic(os.path.join(args.out, "adaptation_summary.csv"), SUMMARY_HEADER, summary_rows(curves))
    print(os.path.join(args.out, "adaptation_summary.csv"))
    claims_of(curves, efficiency, args.run_dirs).write(args.out)


SUMMARY_HEADER = ["setting", "pole_length", "policy", "seeds", "mean_return", "std_over_seeds", "min_seed",
                  "max_seed"]


def summary_rows(curves):
    """The figure's points: (setting, L, policy, seeds, mean, std, min, max) of the per-seed mean
    returns, sorted by setting, L and the figure's policy order."""
    order = list(NAMES)
    rows = []
    for (setting, policy), by_length in curves.items():
        for L, values in by_length.items():
            v = np.asarray(values, float)
            rows.append([setting, f"{L:g}", policy, len(v), f"{v.mean():.2f}", f"{v.std():.2f}", f"{v.min():.2f}",
                         f"{v.max():.2f}"])
    rows.sort(key=lambda r: (r[0], float(r[1]), order.index(r[2]) if r[2] in order else len(order)))
    return rows


RANGES = {"deterministic": (1.8, 3.2), "stochastic": (2.6, 3.8)}  # the lengths of Fig. 4a and 4b
CLOSE = 25  # a gap (of the 500 cap) within which two policies tie at one length
MARGIN = 5  # "a beats b": ahead by more than 1% of the cap on the mean over the lengths
DROPS = 2  # "comparable, with occasional drops": this many lengths may be apart by more than CLOSE
DECLINE = -0.5  # a decline is a clear rank trend over the lengths, not one dip in a flat curve
DROP = 25  # ... and the least-squares line over the lengths falls by more than this


def claims_of(curves, efficiency, run_dirs):
    """curves: (setting, policy) -> {L: [per-seed mean returns]}; efficiency: (setting, model,
    transitions) -> [per-seed validation MSEs]. Returns the Claims on the mean-over-seeds curves."""
    claims = Claims("cartpole-adaptation", run_dirs)
    lead_rule = f"never behind by more than {CLOSE}, ahead by more than {MARGIN} on the mean"

    def leads(gaps):  # the per-length gaps a - b: does a beat b?
        return bool(gaps.min() >= -CLOSE and gaps.mean() > MARGIN)

    def curve(setting, policy):  # {L: mean over seeds} on the claim's range
        low, high = RANGES[setting]
        by_length = curves.get((setting, policy), {})
        return {L: float(np.mean(v)) for L, v in sorted(by_length.items()) if low - 1e-9 <= L <= high + 1e-9}

    def gaps_of(setting, a, b):  # the lengths both curves have, and the gaps a - b there
        ca, cb = curve(setting, a), curve(setting, b)
        common = [L for L in ca if L in cb]
        return common, np.array([ca[L] - cb[L] for L in common])

    def beats(setting, a, b):
        common, gaps = gaps_of(setting, a, b)
        if not common:
            return
        ahead, behind = int(np.sum(gaps > CLOSE)), int(np.sum(gaps < -CLOSE))
        worst = common[int(np.argmin(gaps))]
        claims.check(f"{setting}: {NAMES[a]} beats {NAMES[b]} over L in {RANGES[setting]} ({lead_rule})", leads(gaps),
                     f"mean margin {gaps.mean():+.1f}; ahead by > {CLOSE} at {ahead}, within {CLOSE} at "
                     f"{len(common) - ahead - behind}, behind by > {CLOSE} at {behind} of {len(common)} lengths; "
                     f"smallest margin {gaps.min():+.1f} at L = {worst:g}")

    def close(setting, a, b):
        common, gaps = gaps_of(setting, a, b)
        if not common:
            return
        gaps = np.abs(gaps)
        worst = common[int(np.argmax(gaps))]
        claims.check(f"{setting}: {NAMES[a]} and {NAMES[b]} are nearly identical (|gap| <= {CLOSE} at every L)",
                     bool(gaps.max() <= CLOSE),
                     f"mean |gap| {gaps.mean():.1f}, largest {gaps.max():.1f} at L = {worst:g}")

    def comparable(setting, a, b):  # the paper's "comparable, with occasional drops" (item 7)
        common, gaps = gaps_of(setting, a, b)
        if not common:
            return
        apart = [(L, g) for L, g in zip(common, gaps) if abs(g) > CLOSE]
        claims.check(f"{setting}: {NAMES[a]} and {NAMES[b]} are comparable (|gap| <= {CLOSE} at all but at most "
                     f"{DROPS} lengths, mean |gap| <= {CLOSE})",
                     bool(len(apart) <= DROPS and np.abs(gaps).mean() <= CLOSE),
                     f"mean |gap| {np.abs(gaps).mean():.1f}; apart by > {CLOSE} at " +
                     (", ".join(f"L = {L:g} ({g:+.0f})" for L, g in apart) or "no length"))

    def declines(setting, p):
        c = curve(setting, p)
        if len(c) < 3:
            return
        lengths, values = np.array(list(c)), np.array(list(c.values()))
        rho = spearman(lengths, values)
        drop = -np.polyfit(lengths, values, 1)[0] * (lengths[-1] - lengths[0])
        trend = "flat: the same return at every length" if np.isnan(rho) else f"rho {rho:+.2f}, fitted drop {drop:.1f}"
        claims.check(f"{setting}: {NAMES[p]} declines with L (Spearman rank correlation <= {DECLINE}, "
                     f"fitted drop > {DROP})",
                     bool(rho <= DECLINE and drop > DROP),
                     f"{trend}; " + ", ".join(f"{L:g}: {v:.0f}" for L, v in c.items()))

    for setting in sorted({s for s, _ in curves}):
        if setting not in RANGES:
            continue
        adapted = [p for p in ("ode", "sde", "ens") if (setting, p) in curves]
        for p in adapted:
            beats(setting, p, "source")
            beats(setting, p, "scratch")
        if setting == "stochastic":
            beats(setting, "source", "scratch")
        if "ode" in adapted and "sde" in adapted:
            close(setting, "ode", "sde")
        if "ode" in adapted and "ens" in adapted:
            (comparable if setting == "stochastic" else close)(setting, "ode", "ens")
        for p in adapted + ["source", "scratch"]:
            declines(setting, p)
    det, sto = curve("deterministic", "source"), curve("stochastic", "source")
    common = [L for L in det if L in sto]
    if common:
        gaps = np.array([sto[L] - det[L] for L in common])
        claims.check(f"the stochastic source policy is more robust to longer poles than the deterministic one "
                     f"({lead_rule})", leads(gaps),
                     f"mean margin {gaps.mean():+.1f}; " +
                     ", ".join(f"L {L:g}: stoch {sto[L]:.0f} det {det[L]:.0f}" for L in common))
    # Item 8's second half: each adapted policy run in both settings gains more over the
    # non-adapted source (mean margin over each setting's own lengths) in the stochastic one.
    for p in ("ode", "sde", "ens"):
        gain = {}
        for setting in ("deterministic", "stochastic"):
            common, gaps = gaps_of(setting, p, "source")
            if common:
                gain[setting] = float(gaps.mean())
        if len(gain) == 2:
            claims.check(f"{NAMES[p]} gains more over the non-adapted source in the stochastic setting than in the "
                         f"deterministic one (by more than {MARGIN} on the mean margin)",
                         gain["stochastic"] - gain["deterministic"] > MARGIN,
                         f"mean margin stochastic {gain['stochastic']:+.1f} over L in {RANGES['stochastic']}, "
                         f"deterministic {gain['deterministic']:+.1f} over L in {RANGES['deterministic']}")
    for setting in sorted({k[0] for k in efficiency}):
        augmented = [k for k in efficiency if k[:2] == (setting, "augmented")]
        larger = [k for k in efficiency if k[:2] == (setting, "scratch-large")]
        if augmented and larger:
            a, l = np.mean(efficiency[augmented[0]]), np.mean(efficiency[larger[0]])
            claims.check(f"{setting}: the augmented model on {augmented[0][2]:,} target transitions reaches a validation "
                         f"loss similar to (within 1.5x of) an N-ODE from scratch on {larger[0][2]:,}",
                         bool(a <= 1.5 * l),
                         f"validation rollout MSE (raw units) augmented {a:.3g}, scratch-large {l:.3g}")
    return claims


if __name__ == "__main__":
    main()
