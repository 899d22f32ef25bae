"""Figures of the cartpole-transition experiment (the paper's Fig. 3a-b and Appendix A).

hist_<dim>: marginals of real, N-ODE and N-SDE paths at the evaluated time indices
(standardised units, 25 bins, densities); paths_<dim>: 50 sample paths against the real ones;
distance: W1 to the real marginal against the time fraction (mean over the given seeds, with the
first run's bootstrap interval when there is one seed). claims.txt / claims.csv: spec §12 items
1 and 3 checked on the given seeds (thresholds stated beside each verdict).
"""
from collections import defaultdict
import os

import numpy as np

from common import Claims, parse_args, plt, read_csv, run_seed, save

COLORS = {"real": "black", "ode": "tab:blue", "sde": "tab:orange", "ens": "tab:green"}


def load_paths(run_dir):
    rows = read_csv(os.path.join(run_dir, "paths.csv"))
    labels = [k for k in rows[0].keys() if k not in ("source", "window", "t")]
    by_source = defaultdict(list)
    for r in rows:
        by_source[r["source"]].append(r)
    out = {}
    for source, rs in by_source.items():
        windows = max(int(r["window"]) for r in rs) + 1
        T = max(int(r["t"]) for r in rs) + 1
        arr = np.zeros((windows, T, len(labels)))
        for r in rs:
            arr[int(r["window"]), int(r["t"])] = [float(r[k]) for k in labels]
        out[source] = arr
    return labels, out


def main():
    args = parse_args(__doc__, needs=("paths.csv", "distribution_match.csv"))
    labels, paths = load_paths(args.run_dirs[0])
    match = read_csv(os.path.join(args.run_dirs[0], "distribution_match.csv"))
    t_indices = sorted({int(r["t_index"]) for r in match})
    models = [m for m in ("ode", "sde", "ens") if m in paths]
    name = {"real": "real", "ode": "N-ODE", "sde": "N-SDE", "ens": "ensemble"}
    seed = run_seed(args.run_dirs[0])  # the marginals and paths are the first run's
    T = paths["real"].shape[1]
    dt = 0.02
    for d, label in enumerate(labels):
        fig, axes = plt.subplots(1, len(t_indices), figsize=(3.2 * len(t_indices), 2.8), sharey=True)
        for ax, t in zip(np.atleast_1d(axes), t_indices):
            values = [paths[s][:, t, d] for s in ["real"] + models]
            bins = np.histogram_bin_edges(np.concatenate(values), bins=25)
            for s, v in zip(["real"] + models, values):
                # Outlined steps, the real marginal in black and thicker: overlaps stay readable.
                ax.hist(v, bins=bins, density=True, histtype="step", lw=2.0 if s == "real" else 1.3, color=COLORS[s],
                        label=name[s])
            ax.set_title(f"T = {t + 1} ({100 * t / (T - 1):.0f}%)")
            ax.set_xlabel(f"{label} (standardised)")
        np.atleast_1d(axes)[0].set_ylabel("density")
        np.atleast_1d(axes)[0].legend(fontsize=8)
        fig.suptitle(f"{label}: marginals of {paths['real'].shape[0]} windows from the same start states, seed {seed}",
                     fontsize=10)
        fig.tight_layout()
        save(fig, args.out, f"hist_{label}")

        fig, axes = plt.subplots(1, len(models), figsize=(5 * len(models), 3.2), sharey=True)
        time = np.arange(T) * dt
        n = min(50, paths["real"].shape[0])
        for ax, m in zip(np.atleast_1d(axes), models):
            for w in range(n):
                ax.plot(time, paths["real"][w, :, d], color=COLORS["real"], alpha=0.35, lw=0.8,
                        label="real" if w == 0 else None)
                ax.plot(time, paths[m][w, :, d], color=COLORS[m], alpha=0.5, lw=0.8,
                        label=name[m] if w == 0 else None)
            ax.set_title(f"{label}: real vs {name[m]} ({n} paths, seed {seed})")
            ax.set_xlabel("t (s)")
            ax.legend(fontsize=8)
        save(fig, args.out, f"paths_{label}")

    # W1 against time fraction, per dimension, averaged over seeds.
    per_seed = [read_csv(os.path.join(r, "distribution_match.csv")) for r in args.run_dirs]
    fig, axes = plt.subplots(1, len(labels), figsize=(3.4 * len(labels), 2.8))
    for ax, (d, label) in zip(np.atleast_1d(axes), enumerate(labels)):
        for k, m in enumerate(models):
            rows = [[r for r in rs if r["model"] == m and int(r["dim"]) == d] for rs in per_seed]
            frac = np.array([float(r["time_fraction"]) for r in rows[0]])
            w1 = np.array([[float(r["w1"]) for r in rs] for rs in rows])
            mean = w1.mean(0)
            if len(per_seed) == 1:
                low = np.maximum(0, mean - np.array([float(r["w1_low"]) for r in rows[0]]))
                high = np.maximum(0, np.array([float(r["w1_high"]) for r in rows[0]]) - mean)
                ax.errorbar(frac, mean, yerr=[low, high], color=COLORS[m], marker="o", capsize=3, label=name[m])
            else:  # +-1 std over seeds as bars, each model a little to the side (bands hid one another)
                shift = (k - (len(models) - 1) / 2) * 0.012
                ax.errorbar(frac + shift, mean, yerr=w1.std(0), color=COLORS[m], marker="o", ms=3, capsize=2,
                            elinewidth=0.9, label=name[m])
        ax.set_title(f"{label}, " + (f"seed {run_seed(args.run_dirs[0])}, 95% bootstrap" if len(per_seed) == 1
                                      else f"{len(per_seed)} seeds, mean ± std"), fontsize=9)
        ax.set_xlabel("fraction of the window")
    np.atleast_1d(axes)[0].set_ylabel("W1 to the real marginal")
    np.atleast_1d(axes)[0].legend(fontsize=8)
    save(fig, args.out, "distance")
    check_claims(args, per_seed, labels)


# W1 in standardised units (the training windows' std is 1 in every dimension) below which a
# model "follows the real marginal", and the largest ODE-SDE gap still "almost the same".
FOLLOWS = 0.1
SAME = 0.05


def check_claims(args, per_seed, labels):
    claims = Claims("cartpole-transition", args.run_dirs)

    def w1(rs, model, label):  # [fractions], [W1] of one seed
        rows = [r for r in rs if r["model"] == model and r["label"] == label]
        return [float(r["time_fraction"]) for r in rows], np.array([float(r["w1"]) for r in rows])

    if "x_dot" in labels and all(any(r["model"] == "sde" for r in rs) for rs in per_seed):
        wins, text = 0, []
        for run, rs in zip(args.run_dirs, per_seed):
            frac, ode = w1(rs, "ode", "x_dot")
            _, sde = w1(rs, "sde", "x_dot")
            wins += bool(np.all(sde < ode))
            text.append(f"{os.path.basename(os.path.normpath(run))}: ODE " + "/".join(f"{v:.3f}" for v in ode) +
                        " SDE " + "/".join(f"{v:.3f}" for v in sde))
        fractions = "/".join(f"{100 * f:.0f}" for f in frac)
        claims.check("x_dot: the N-SDE's marginal is closer to the real one than the N-ODE's (lower W1) at every "
                     f"time fraction ({fractions}%)", wins == len(per_seed),
                     f"on {wins} of {len(per_seed)} seeds; W1 per fraction: " + "; ".join(text))
    for label in [l for l in ("x", "theta", "theta_dot") if l in labels]:
        ode = np.array([w1(rs, "ode", label)[1] for rs in per_seed]).mean(0)
        sde = np.array([w1(rs, "sde", label)[1] for rs in per_seed]).mean(0)
        follows = max(ode.max(), sde.max()) <= FOLLOWS
        same = np.abs(ode - sde).max() <= SAME
        claims.check(f"{label}: N-ODE and N-SDE match the real marginal (W1 <= {FOLLOWS}) and each other "
                     f"(|W1 gap| <= {SAME}), mean over seeds", follows and same,
                     "W1 ODE " + "/".join(f"{v:.3f}" for v in ode) + ", SDE " + "/".join(f"{v:.3f}" for v in sde) +
                     f"; largest gap {np.abs(ode - sde).max():.3f}, SDE/ODE at the last fraction {sde[-1] / ode[-1]:.2f}")
    claims.write(args.out)


if __name__ == "__main__":
    main()
