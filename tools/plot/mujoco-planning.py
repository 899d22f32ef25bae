"""Figures of the mujoco-planning experiment (the paper's Fig. 5 and Appendix B).

learning_curve: the mean evaluation return against counted env steps, one panel per env
setting, every method of the given runs on it, mean over seeds with the std over seeds shaded;
predictions (when the runs hold predictions.csv): the first two principal components of 200
predicted and real observations at 20, 60 and 100% of a model window, with the energy distance
between them. claims.txt / claims.csv: spec §14 checked on the given runs, at the budget they
reached (the paper's curves run to 500k env steps; claims about asymptotic returns stay
"undecided" below 250k), with the wall time per 1,000 env steps of each method.
"""
from collections import defaultdict
import os

import numpy as np

from common import Claims, parse_args, plt, read_csv, save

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
    args = parse_args(__doc__, needs=("eval.csv",))
    # env -> method -> seed -> (steps, mean returns)
    curves = defaultdict(lambda: defaultdict(dict))
    predictions = []
    energies = defaultdict(lambda: defaultdict(list))  # env -> method -> [(fraction -> energy)]
    # method -> {"stepping" (model training excluded), "whole"} -> seconds per 1,000 env steps,
    # epochs after the first
    seconds = defaultdict(lambda: defaultdict(list))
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
            rows = read_csv(path)
            predictions.append((f"{NAMES.get(cfg.get('method'), cfg.get('method'))}, {env_label(cfg)}", rows))
            energies[env_label(cfg)][cfg.get("method", "?")].append(
                {float(r["fraction"]): float(r["energy_distance"]) for r in rows})
        path = os.path.join(run, "metrics.csv")
        if os.path.exists(path):
            rows = read_csv(path)
            stepping = sorted((int(r["step"]), float(r["value"])) for r in rows if r["metric"] == "seconds_per_1000_steps")
            epochs = sorted((int(r["step"]), float(r["value"])) for r in rows if r["metric"] == "epoch_seconds")
            # whole epoch (model training and evaluation included) per 1,000 of its env steps
            whole = [1000.0 * v / (step - prev) for (prev, _), (step, v) in zip([(0, 0.0)] + epochs, epochs) if step > prev]
            method = cfg.get("method", "?")
            seconds[method]["stepping"] += [v for _, v in stepping[1:]]  # epoch 0 holds the first GAN
            seconds[method]["whole"] += whole[1:]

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
    check_claims(args, curves, energies, seconds)


ASYMPTOTIC = 250_000  # env steps below which claims about asymptotic returns stay undecided


def check_claims(args, curves, energies, seconds):
    claims = Claims("mujoco-planning", args.run_dirs)
    for env in sorted(curves):
        methods = curves[env]
        # Mean over seeds on the evaluation steps every run of the setting reached.
        common = sorted(set.intersection(*[set(st) for seeds in methods.values() for st, _ in seeds.values()]))
        if not common:
            continue
        mean = {m: np.array([np.mean([dict(zip(st, v))[s] for st, v in seeds.values()]) for s in common])
                for m, seeds in methods.items()}
        n_seeds = {m: len(seeds) for m, seeds in methods.items()}
        last = common[-1]
        budget = f"at {last:,} env steps ({', '.join(f'{NAMES.get(m, m)} {n_seeds[m]}' for m in sorted(mean))} seeds)"
        final = {m: v[-1] for m, v in mean.items()}
        ranking = ", ".join(f"{NAMES.get(m, m)} {final[m]:.0f}" for m in sorted(final, key=final.get, reverse=True))
        if "lsde" in final and len(final) > 1:
            best = max(final, key=final.get)
            claims.check(f"{env}: L-SDE gives the best asymptotic return (§14 items 1, 4)",
                         None if last < ASYMPTOTIC else best == "lsde", f"{budget}: {ranking}")
        for sde, ode in (("sde", "ode"), ("lsde", "lode")):
            if sde in mean and ode in mean:
                auc = (np.mean(mean[sde]), np.mean(mean[ode]))
                claims.check(f"{env}: {NAMES[sde]} learns faster and higher than {NAMES[ode]} (§14 item 2)",
                             None if last < ASYMPTOTIC else bool(final[sde] > final[ode] and auc[0] > auc[1]),
                             f"{budget}: final {final[sde]:.0f} vs {final[ode]:.0f}, mean over the curve {auc[0]:.0f} vs {auc[1]:.0f}")
        if "sac" in mean:
            target = final["sac"]
            reach = {m: next((s for s, v in zip(common, mean[m]) if v >= target), None) for m in mean}
            text = ", ".join(f"{NAMES.get(m, m)} {'never' if reach[m] is None else f'{reach[m]:,}'}" for m in sorted(mean))
            swimmer = env.startswith("swimmer")
            for m in ("sde", "lsde"):
                if m not in mean:
                    continue
                faster = reach[m] is not None and reach[m] < reach["sac"]
                claims.check(f"{env}: {NAMES[m]} needs fewer env steps than SAC to reach SAC's final return"
                             + (" (§14 item 3 says: no such advantage on swimmer)" if swimmer else " (§14 item 3)"),
                             (not faster) if swimmer else faster,
                             f"{budget}: SAC's return at {last:,} is {target:.0f}; first evaluation at or above it: {text}")
        if "mbpo" in mean and ("sde" in mean or "lsde" in mean):
            sdes = [m for m in ("sde", "lsde") if m in mean]
            claims.check(f"{env}: MBPO is below the SDE-based planners (§14 item 5; it fails completely in "
                         "hopper no-pos / no-vel)", bool(all(final["mbpo"] < final[m] for m in sdes)),
                         f"{budget}: MBPO {final['mbpo']:.0f}, " + ", ".join(f"{NAMES[m]} {final[m]:.0f}" for m in sdes))
        e = {m: {f: np.mean([d[f] for d in ds]) for f in ds[0]} for m, ds in energies.get(env, {}).items()}
        partial = "no-pos" in env or "no-vel" in env
        for better, worse in (("sde", "ode"), ("lsde", "lode"), ("lsde", "sde")):
            # §14 item 6 claims L-SDE over N-SDE only in the partially observed variants
            if better in e and worse in e and (partial or worse != "sde"):
                fr = sorted(set(e[better]) & set(e[worse]))
                claims.check(f"{env}: {NAMES[better]}'s predicted observations match the real ones better than "
                             f"{NAMES[worse]}'s (energy distance, §14 item 6)",
                             bool(all(e[better][f] < e[worse][f] for f in fr)),
                             ", ".join(f"{100 * f:.0f}%: {e[better][f]:.3f} vs {e[worse][f]:.3f}" for f in fr))
    if seconds:
        def medians(kind):
            return {m: float(np.median(v[kind])) for m, v in seconds.items() if v[kind]}
        whole, stepping = medians("whole"), medians("stepping")
        ref = whole.get("sac")
        claims.check("wall time per 1,000 env steps grows SAC < N-ODE < L-SDE < L-ODE ~ N-SDE << MBPO (§14 item 7, "
                     "walker2d ratios 1 : 2 : 3 : 4 : 4 : 18)", None,
                     "median over epochs after the first, all given runs, whole epoch (model training and "
                     "evaluation included; in brackets without model training): " +
                     ", ".join(f"{NAMES.get(m, m)} {v:.1f} s" + (f" = {v / ref:.1f}x SAC" if ref else "") +
                               (f" [{stepping[m]:.1f} s]" if m in stepping else "")
                               for m, v in sorted(whole.items(), key=lambda kv: kv[1])))
    claims.write(args.out)


if __name__ == "__main__":
    main()
