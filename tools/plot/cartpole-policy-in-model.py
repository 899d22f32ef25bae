"""Figures of the cartpole-policy-in-model experiment (the paper's Fig. 3c).

returns: histograms of the real-env returns of each policy (all given seeds pooled; the cap is
500); returns_by_seed: each seed's mean return per policy, with the mean and std over seeds.
claims.txt / claims.csv: spec §12 item 4 checked on the given seeds: the 1-Wasserstein distance
of each policy's return distribution to the oracle's, per seed and pooled.
"""
from collections import defaultdict
import os

import numpy as np

from common import Claims, parse_args, plt, read_csv, save, wasserstein1

NAMES = {"oracle": "model-free (oracle)", "ode": "in N-ODE", "sde": "in N-SDE", "ens": "in ensemble"}
COLORS = {"oracle": "black", "ode": "tab:blue", "sde": "tab:orange", "ens": "tab:green"}


def main():
    args = parse_args(__doc__, needs=("returns.csv", "summary.csv"))
    pooled = defaultdict(list)
    per_seed = defaultdict(dict)
    returns = defaultdict(lambda: defaultdict(list))  # run -> policy -> returns
    for run in args.run_dirs:
        for r in read_csv(os.path.join(run, "returns.csv")):
            pooled[r["policy"]].append(float(r["return"]))
            returns[run][r["policy"]].append(float(r["return"]))
        for r in read_csv(os.path.join(run, "summary.csv")):
            per_seed[r["policy"]][run] = float(r["mean_return"])
    policies = [p for p in ("oracle", "ode", "sde", "ens") if p in pooled]

    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    bins = np.linspace(0, 500, 26)
    for p in policies:
        # Outlined steps (the real-env oracle in black, thicker): overlapping policies stay readable.
        ax.hist(pooled[p], bins=bins, density=True, histtype="step", lw=2.0 if p == "oracle" else 1.3, color=COLORS[p],
                label=f"{NAMES[p]} (mean {np.mean(pooled[p]):.0f})")
    ax.set_xlabel("return in the real stochastic CartPole")
    ax.set_ylabel("density")
    ax.set_title(f"SAC policies, {len(args.run_dirs)} seed(s)")
    ax.legend(fontsize=8, loc="upper center")  # off the spike at the 500 cap
    save(fig, args.out, "returns")

    fig, ax = plt.subplots(figsize=(5, 3.2))
    for i, p in enumerate(policies):
        values = np.array(list(per_seed[p].values()))
        ax.scatter(np.full(len(values), i), values, color=COLORS[p], alpha=0.7)
        ax.errorbar([i + 0.15], [values.mean()], yerr=[values.std()], color="k", capsize=4, marker="_")
    ax.set_xticks(range(len(policies)))
    ax.set_xticklabels([NAMES[p] for p in policies], fontsize=8)
    ax.set_ylabel("mean real-env return per seed")
    ax.set_title(f"SAC policies, {len(args.run_dirs)} seed(s): each seed, mean ± std", fontsize=10)
    save(fig, args.out, "returns_by_seed")
    check_claims(args, returns, pooled, per_seed)


NEAR_OPTIMAL = 450  # mean return (cap 500) we would call near-optimal


def check_claims(args, returns, pooled, per_seed):
    claims = Claims("cartpole-policy-in-model", args.run_dirs)
    if "oracle" not in pooled:
        claims.write(args.out)
        return
    oracle = np.array(list(per_seed["oracle"].values()))
    claims.check(f"the model-free oracle is near-optimal (mean return >= {NEAR_OPTIMAL} of 500)",
                 bool(oracle.mean() >= NEAR_OPTIMAL),
                 f"oracle mean return {oracle.mean():.1f} +- {oracle.std():.1f} over seeds (" +
                 ", ".join(f"{v:.1f}" for v in oracle) + ")")
    if "ode" in pooled and "sde" in pooled:
        wins, text = 0, []
        for run in args.run_dirs:
            d = {p: wasserstein1(returns[run][p], returns[run]["oracle"]) for p in ("ode", "sde")}
            wins += d["sde"] < d["ode"]
            text.append(f"{os.path.basename(os.path.normpath(run))}: SDE {d['sde']:.1f} ODE {d['ode']:.1f}")
        pooled_d = {p: wasserstein1(pooled[p], pooled["oracle"]) for p in ("ode", "sde", "ens") if p in pooled}
        claims.check("the N-SDE policy's real-env return distribution is closer to the oracle's than the N-ODE "
                     "policy's (W1 between return distributions)", wins == len(args.run_dirs),
                     f"on {wins} of {len(args.run_dirs)} seeds; " + "; ".join(text) + "; pooled: " +
                     ", ".join(f"{p.upper()} {v:.1f}" for p, v in pooled_d.items()))
        means = {p: np.mean(list(per_seed[p].values())) for p in ("oracle", "ode", "sde")}
        claims.check("the N-ODE policy does clearly worse than the oracle (mean over seeds 10% or more below)",
                     bool(means["ode"] <= 0.9 * means["oracle"]),
                     f"mean returns over seeds: oracle {means['oracle']:.1f}, N-SDE {means['sde']:.1f}, "
                     f"N-ODE {means['ode']:.1f}")
    claims.write(args.out)


if __name__ == "__main__":
    main()
