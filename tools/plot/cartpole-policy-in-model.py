"""Figures of the cartpole-policy-in-model experiment (the paper's Fig. 3c).

returns: histograms of the real-env returns of each policy (all given seeds pooled; the cap is
500); returns_by_seed: each seed's mean return per policy, with the mean and std over seeds.
"""
from collections import defaultdict
import os

import numpy as np

from common import parse_args, plt, read_csv, save

NAMES = {"oracle": "model-free (oracle)", "ode": "in N-ODE", "sde": "in N-SDE", "ens": "in ensemble"}
COLORS = {"oracle": "0.3", "ode": "tab:blue", "sde": "tab:orange", "ens": "tab:green"}


def main():
    args = parse_args(__doc__)
    pooled = defaultdict(list)
    per_seed = defaultdict(dict)
    for run in args.run_dirs:
        for r in read_csv(os.path.join(run, "returns.csv")):
            pooled[r["policy"]].append(float(r["return"]))
        for r in read_csv(os.path.join(run, "summary.csv")):
            per_seed[r["policy"]][run] = float(r["mean_return"])
    policies = [p for p in ("oracle", "ode", "sde", "ens") if p in pooled]

    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    bins = np.linspace(0, 500, 26)
    for p in policies:
        ax.hist(pooled[p], bins=bins, density=True, alpha=0.45, color=COLORS[p],
                label=f"{NAMES[p]} (mean {np.mean(pooled[p]):.0f})")
    ax.set_xlabel("return in the real stochastic CartPole")
    ax.set_ylabel("density")
    ax.set_title(f"SAC policies, {len(args.run_dirs)} seed(s)")
    ax.legend(fontsize=8)
    save(fig, args.out, "returns")

    fig, ax = plt.subplots(figsize=(5, 3.2))
    for i, p in enumerate(policies):
        values = np.array(list(per_seed[p].values()))
        ax.scatter(np.full(len(values), i), values, color=COLORS[p], alpha=0.7)
        ax.errorbar([i + 0.15], [values.mean()], yerr=[values.std()], color="k", capsize=4, marker="_")
    ax.set_xticks(range(len(policies)))
    ax.set_xticklabels([NAMES[p] for p in policies], fontsize=8)
    ax.set_ylabel("mean real-env return per seed")
    save(fig, args.out, "returns_by_seed")


if __name__ == "__main__":
    main()
