"""Figures of the cartpole-adaptation experiment (the paper's Fig. 4).

adaptation: mean return against target pole length for each policy, the mean over the given
runs (seeds) with the std over seeds shaded, one panel per setting; data_efficiency: the
validation rollout MSE of the augmented model on 2k target transitions beside N-ODEs trained
from scratch on the same 2k and on far more target data.
"""
from collections import defaultdict
import os

import numpy as np

from common import parse_args, plt, read_csv, save

NAMES = {"source": "non-adapted source", "ode": "N-ODE adapted", "sde": "N-SDE drift adapted",
         "ens": "ensemble adapted", "scratch": "SAC from scratch (2k)"}
COLORS = {"source": "0.35", "ode": "tab:blue", "sde": "tab:orange", "ens": "tab:green", "scratch": "tab:red"}


def main():
    args = parse_args(__doc__)
    # (setting, policy) -> pole length -> [per-seed mean returns]
    curves = defaultdict(lambda: defaultdict(list))
    efficiency = defaultdict(list)
    for run in args.run_dirs:
        for r in read_csv(os.path.join(run, "adaptation.csv")):
            curves[(r["setting"], r["policy"])][float(r["pole_length"])].append(float(r["mean_return"]))
        path = os.path.join(run, "data_efficiency.csv")
        if os.path.exists(path):
            for r in read_csv(path):
                efficiency[(r["model"], int(r["train_transitions"]))].append(float(r["val_mse_raw"]))

    settings = sorted({s for s, _ in curves})
    fig, axes = plt.subplots(1, len(settings), figsize=(6.2 * len(settings), 3.8), squeeze=False)
    for ax, setting in zip(axes[0], settings):
        for policy in NAMES:
            if (setting, policy) not in curves:
                continue
            by_length = curves[(setting, policy)]
            lengths = sorted(by_length)
            mean = np.array([np.mean(by_length[L]) for L in lengths])
            std = np.array([np.std(by_length[L]) for L in lengths])
            ax.plot(lengths, mean, marker="o", ms=3, color=COLORS[policy], label=NAMES[policy])
            ax.fill_between(lengths, mean - std, mean + std, color=COLORS[policy], alpha=0.2)
        ax.set_xlabel("target pole length L (source L = 1)")
        ax.set_ylabel("mean return (cap 500)")
        ax.set_ylim(0, 520)
        ax.set_title(f"{setting} CartPole, {len(args.run_dirs)} seed(s)")
        ax.legend(fontsize=8)
    save(fig, args.out, "adaptation")

    if efficiency:
        keys = sorted(efficiency, key=lambda k: (k[0] != "augmented", k[1]))
        fig, ax = plt.subplots(figsize=(5.5, 3.4))
        values = [np.mean(efficiency[k]) for k in keys]
        errors = [np.std(efficiency[k]) for k in keys]
        ax.bar(range(len(keys)), values, yerr=errors, color=["tab:blue" if k[0] == "augmented" else "0.6" for k in keys],
               capsize=4)
        ax.set_xticks(range(len(keys)))
        ax.set_xticklabels([f"{m}\n{n:,} transitions" for m, n in keys], fontsize=8)
        ax.set_ylabel("validation rollout MSE (raw units)")
        ax.set_yscale("log")
        ax.set_title("data efficiency of the augmented target model")
        save(fig, args.out, "data_efficiency")


if __name__ == "__main__":
    main()
