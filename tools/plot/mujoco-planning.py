"""Figures of the mujoco-planning experiment (the paper's Fig. 5 and Appendix B).

learning_curve: the mean evaluation return against counted env steps, one panel per env
setting, every method of the given runs on it, mean over seeds with the std over seeds shaded;
predictions (when the runs hold predictions.csv): the first two principal components of 200
predicted and real observations at 20, 60 and 100% of a model window, with the energy distance
between them.
"""
from collections import defaultdict
import os

import numpy as np

from common import parse_args, plt, read_csv, save

COLORS = {"sac": "0.3", "ode": "tab:blue", "sde": "tab:orange", "lode": "tab:green", "lsde": "tab:red", "mbpo": "tab:purple"}
NAMES = {"sac": "SAC", "ode": "N-ODE", "sde": "N-SDE", "lode": "L-ODE", "lsde": "L-SDE", "mbpo": "MBPO"}


def top_level(path):
    """The top-level scalar keys of a run's config.yaml (enough to group runs)."""
    keys = {}
    with open(path) as f:
        for line in f:
            if line[:1].isalpha() and ":" in line:
                key, _, value = line.partition(":")
                keys[key.strip()] = value.strip()
    return keys


def env_label(cfg):
    label = cfg.get("env", "?")
    density = None
    with open(cfg["_path"]) as f:
        for line in f:
            if line.strip().startswith("fluid_density:"):
                density = line.split(":")[1].strip()
    return f"{label} (fluid density {density})" if density not in (None, "") else label


def main():
    args = parse_args(__doc__)
    # env -> method -> seed -> (steps, mean returns)
    curves = defaultdict(lambda: defaultdict(dict))
    predictions = []
    for run in args.run_dirs:
        cfg = top_level(os.path.join(run, "config.yaml"))
        cfg["_path"] = os.path.join(run, "config.yaml")
        by_step = defaultdict(list)
        for r in read_csv(os.path.join(run, "eval.csv")):
            by_step[int(r["env_steps"])].append(float(r["return"]))
        steps = sorted(by_step)
        curves[env_label(cfg)][cfg.get("method", "?")][cfg.get("seed", run)] = (steps, [np.mean(by_step[s]) for s in steps])
        path = os.path.join(run, "predictions.csv")
        if os.path.exists(path):
            predictions.append((f"{NAMES.get(cfg.get('method'), cfg.get('method'))}, {env_label(cfg)}", read_csv(path)))

    envs = sorted(curves)
    fig, axes = plt.subplots(1, len(envs), figsize=(5.5 * len(envs), 3.6), squeeze=False)
    for ax, env in zip(axes[0], envs):
        for method, seeds in sorted(curves[env].items()):
            n = min(len(s) for s, _ in seeds.values())
            steps = np.array(list(seeds.values())[0][0][:n])
            values = np.array([v[:n] for _, v in seeds.values()])
            mean, std = values.mean(0), values.std(0)
            ax.plot(steps, mean, color=COLORS.get(method), label=f"{NAMES.get(method, method)} ({len(seeds)} seeds)")
            ax.fill_between(steps, mean - std, mean + std, color=COLORS.get(method), alpha=0.2)
        ax.set_xlabel("env steps")
        ax.set_ylabel("evaluation return")
        ax.set_title(env, fontsize=9)
        ax.legend(fontsize=7)
    save(fig, args.out, "learning_curve")

    for i, (title, rows) in enumerate(predictions):
        obs_keys = [k for k in rows[0] if k.startswith("obs_")]
        data = np.array([[float(r[k]) for k in obs_keys] for r in rows])
        mean, std = data.mean(0), data.std(0) + 1e-8
        z = (data - mean) / std
        _, _, vt = np.linalg.svd(z - z.mean(0), full_matrices=False)
        pcs = z @ vt[:2].T
        fractions = sorted({r["fraction"] for r in rows}, key=float)
        fig, axes = plt.subplots(1, len(fractions), figsize=(4 * len(fractions), 3.6), squeeze=False)
        for ax, frac in zip(axes[0], fractions):
            for source, color in (("real", "0.4"), ("model", "tab:red")):
                mask = np.array([r["fraction"] == frac and r["source"] == source for r in rows])
                ax.scatter(pcs[mask, 0], pcs[mask, 1], s=6, alpha=0.5, color=color, label=source)
            energy = next(r["energy_distance"] for r in rows if r["fraction"] == frac)
            ax.set_title(f"{float(frac) * 100:.0f}% of the window: energy distance {float(energy):.3f}", fontsize=8)
            ax.set_xlabel("PC 1")
            ax.set_ylabel("PC 2")
            ax.legend(fontsize=7)
        fig.suptitle(title, fontsize=9)
        save(fig, args.out, f"predictions_{i}")


if __name__ == "__main__":
    main()
