"""Figures of a sweep directory, from the summary.csv and curves.csv that `ndrl plot SWEEP_DIR`
has just written (the numbers are computed in C++; this script only draws them).

curve_<a>: mean +- std across seeds against x, shaded as in the paper, for the curve metrics
a/b/c (one panel per c, one line per b and group: W1 per state dim, a line per model), a/b (one
panel per group, one line per b: returns per setting, a line per policy) and a (one panel per
env=... setting of the group, or per folder of its config label, one line per rest of the group:
learning curves, a line per method). A group is the cells that differ only in their seed.
iqm: the interquartile mean with its bootstrap interval for every scalar metric that is not a
point of a curve (e.g. each policy's return), one row per (group, metric).
"""
import argparse
from collections import OrderedDict
import os

import numpy as np

from common import plt, read_csv, save


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("sweep_dir", nargs=1, help="sweep directory (holds sweep.yaml, summary.csv, curves.csv)")
    parser.add_argument("--out", help="figure directory (default <sweep dir>/figures)")
    args = parser.parse_args()
    args.sweep_dir = args.sweep_dir[0]
    args.out = args.out or os.path.join(args.sweep_dir, "figures")
    os.makedirs(args.out, exist_ok=True)
    return args


def panel_and_line(group):
    """Where a learning curve of `group` goes: the panel is its env=... setting, else the folder of
    its config label (config=hopper-no-pos/sac: panel hopper-no-pos, line sac), else one panel;
    the line is the rest of the group."""
    settings = group.split(" ") if group else []
    for i, s in enumerate(settings):
        if s.startswith("env="):
            return s[4:], " ".join(settings[:i] + settings[i + 1:]) or "all"
    for i, s in enumerate(settings):
        if s.startswith("config=") and "/" in s:
            folder, name = s[len("config="):].rsplit("/", 1)
            return folder, " ".join(settings[:i] + [name] + settings[i + 1:])
    return "", group or "all"


def draw_curves(rows, out_dir):
    # figure -> panel -> line -> [(x, mean, std)]
    figures = OrderedDict()
    for r in rows:
        parts = r["metric"].split("/")
        figure, group = parts[0], r["group"] if r["group"] != "all" else ""
        if len(parts) > 2:  # w1/<model>/<dim>: a panel per dim, a line per model (and group)
            panel, line = parts[-1], " ".join(["/".join(parts[1:-1]), group]).strip()
        elif len(parts) == 2:  # return/<policy>: a panel per group (e.g. setting), a line per policy
            panel, line = group, parts[1]
        else:  # return (a learning curve): a panel per env setting, a line per method
            panel, line = panel_and_line(group)
        figures.setdefault(figure, OrderedDict()).setdefault(panel, OrderedDict()).setdefault(line, []).append(
            (float(r["x"]), float(r["mean"]), float(r["std"]), int(float(r["n_seeds"]))))
    for figure, panels in figures.items():
        learning_curve = "/" not in figure and figure == "return" and not any(
            r["metric"].startswith("return/") for r in rows)
        fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4), squeeze=False)
        for ax, (panel, lines) in zip(axes[0], panels.items()):
            xs = sorted({p[0] for points in lines.values() for p in points})
            step = min(np.diff(xs), default=1.0) if len(xs) > 1 else 1.0
            seeds = sorted({p[3] for points in lines.values() for p in points})
            for k, (line, points) in enumerate(lines.items()):
                x, mean, std, _ = (np.array(v) for v in zip(*sorted(points)))
                if learning_curve:  # many points: the usual mean line with a light band
                    ax.plot(x, mean, lw=1.3, label=line)
                    ax.fill_between(x, mean - std, mean + std, alpha=0.12, lw=0)
                else:  # error bars, each line a little to the side (bands hid one another)
                    shift = (k - (len(lines) - 1) / 2) * 0.1 * step
                    ax.errorbar(x + shift, mean, yerr=std, marker="o", ms=3, lw=1.2, elinewidth=0.8, capsize=2,
                                label=line)
            n = f"{seeds[0]} seed(s)" if len(seeds) == 1 else f"{seeds[0]}-{seeds[-1]} seeds"
            ax.set_title(f"{panel} ({n})" if panel else n, fontsize=9)
            ax.set_ylabel(figure)
            ax.set_xlabel(x_label(figure, learning_curve))
            ax.grid(alpha=0.3, lw=0.5)
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.suptitle(f"{figure}: mean +- std across seeds", fontsize=9, y=1.03)  # above the panel titles
        save(fig, out_dir, "curve_" + figure.replace("/", "_"))


def x_label(figure, learning_curve):
    """The x axis of a curve figure, by the experiment's metric (see aggregate.cpp)."""
    if learning_curve:
        return "env steps"
    if figure in ("w1", "energy"):
        return "fraction of the window"
    if figure == "return":
        return "target pole length L"
    return "x"


def draw_iqm(rows, curve_metrics, out_dir):
    rows = [r for r in rows if not any(r["metric"].startswith(c + "/") for c in curve_metrics)]
    if not rows:
        return
    labels = [r["metric"] + ("" if r["group"] == "all" else f" [{r['group']}]") for r in rows]
    iqm = np.array([float(r["iqm"]) for r in rows])
    low = np.array([float(r["iqm_low"]) for r in rows])
    high = np.array([float(r["iqm_high"]) for r in rows])
    fig, ax = plt.subplots(figsize=(6.5, 0.35 * len(rows) + 1.2))
    y = np.arange(len(rows))[::-1]
    ax.errorbar(iqm, y, xerr=[iqm - low, high - iqm], fmt="o", capsize=3)
    ax.set_yticks(y)
    ax.set_yticklabels(labels, fontsize=8)
    ax.set_xlabel("interquartile mean across seeds (bootstrap interval)")
    save(fig, out_dir, "iqm")


def main():
    args = parse_args()
    curves = read_csv(os.path.join(args.sweep_dir, "curves.csv"))
    summary = read_csv(os.path.join(args.sweep_dir, "summary.csv"))
    draw_curves(curves, args.out)
    draw_iqm(summary, {r["metric"] for r in curves}, args.out)


if __name__ == "__main__":
    main()
