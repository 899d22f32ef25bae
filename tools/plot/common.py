"""Shared helpers of the figure scripts: argument parsing, CSV reading, saving PNG and PDF."""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def parse_args(description):
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("run_dirs", nargs="+", help="run directories of one experiment")
    parser.add_argument("--out", help="figure directory (default <first run dir>/figures)")
    args = parser.parse_args()
    args.out = args.out or os.path.join(args.run_dirs[0], "figures")
    os.makedirs(args.out, exist_ok=True)
    return args


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out_dir, name):
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(path + ".tmp", format=ext, dpi=130, bbox_inches="tight")
        os.replace(path + ".tmp", path)
    plt.close(fig)
    print(os.path.join(out_dir, name + ".png"))
