"""Shared helpers of the figure scripts: argument parsing, CSV reading, saving PNG and PDF."""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def parse_args(description, needs, may_lack=None):
    """The run directories and --out; `needs` are the result files the script reads from every
    run. A run without one of them (not finished yet) is bad input: one line on stderr and exit
    status 2 (which `ndrl plot` passes on), before the figure directory is made. A run for which
    `may_lack(run)` is true (e.g. a sweep cell, which the script reports as missing) is dropped
    from args.run_dirs instead; args.given keeps every run given."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("run_dirs", nargs="+", help="run directories of one experiment")
    parser.add_argument("--out", help="figure directory (default <first run dir>/figures)")
    args = parser.parse_args()
    args.given, kept = list(args.run_dirs), []
    for run in args.run_dirs:
        lacking = [name for name in needs if not has_rows(os.path.join(run, name))]
        if lacking and not (may_lack and may_lack(run)):
            if os.path.isfile(os.path.join(run, lacking[0])):
                print(f"ndrl: plot: '{run}' has no rows in {lacking[0]} yet (only its header; the run has not finished)",
                      file=sys.stderr)
            else:
                print(f"ndrl: plot: '{run}' has no {lacking[0]} yet (the run has not finished)", file=sys.stderr)
            sys.exit(2)
        if not lacking:
            kept.append(run)
    if not kept:
        print(f"ndrl: plot: none of the {len(args.run_dirs)} run(s) has {' and '.join(needs)} yet", file=sys.stderr)
        sys.exit(2)
    args.run_dirs = kept
    args.out = args.out or os.path.join(args.run_dirs[0], "figures")
    os.makedirs(args.out, exist_ok=True)
    return args


def has_rows(path):
    """Whether the CSV at `path` exists and holds a row below its header."""
    try:
        with open(path) as f:
            return sum(1 for line in f if line.strip() and not line.startswith("#")) > 1
    except OSError:
        return False


def run_seed(run_dir):
    """The seed in a run directory's config.yaml, as written there ("?" without one)."""
    try:
        with open(os.path.join(run_dir, "config.yaml")) as f:
            for line in f:
                if line.startswith("seed:"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "?"


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out_dir, name):
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        # no creation date in the PDF: the same files draw the same bytes (a replot of committed
        # results changes nothing)
        metadata = {"CreationDate": None} if ext == "pdf" else None
        fig.savefig(path + ".tmp", format=ext, dpi=130, bbox_inches="tight", metadata=metadata)
        os.replace(path + ".tmp", path)
    plt.close(fig)
    print(os.path.join(out_dir, name + ".png"))


class Claims:
    """The paper's claims checked on the given runs: a table of (claim, verdict, measurement)
    written atomically to <out>/claims.csv and, readable, to <out>/claims.txt."""

    def __init__(self, title, runs):
        self.title = title
        self.runs = runs
        self.rows = []

    def check(self, claim, holds, measured, undecided="undecided"):
        """holds: True, False, or None when the runs cannot decide it (the verdict is then
        `undecided`, e.g. "undecided at 100k" for a claim about a budget the runs did not reach)."""
        verdict = {True: "holds", False: "does not hold", None: undecided}[holds]
        self.rows.append((claim, verdict, measured))

    def not_measured(self, claim, missing):
        """A claim whose runs are missing; `missing` names them."""
        self.rows.append((claim, "not measured", missing))

    def write(self, out_dir):
        lines = [f"{self.title}: {len(self.runs)} run(s): " + " ".join(self.runs), ""]
        for claim, verdict, measured in self.rows:
            lines += [f"[{verdict}] {claim}", f"    {measured}"]
        _write_atomic(os.path.join(out_dir, "claims.txt"), "\n".join(lines) + "\n")
        write_csv_atomic(os.path.join(out_dir, "claims.csv"), ["claim", "verdict", "measured"], self.rows)
        print(os.path.join(out_dir, "claims.txt"))


def write_csv_atomic(path, header, rows):
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(path + ".tmp", path)


def _write_atomic(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def wasserstein1(x, y):
    """1-Wasserstein distance between two 1-D samples (the area between their empirical CDFs)."""
    import numpy as np

    x, y = np.sort(np.asarray(x, float)), np.sort(np.asarray(y, float))
    grid = np.sort(np.concatenate([x, y]))
    cdf_x = np.searchsorted(x, grid[:-1], side="right") / len(x)
    cdf_y = np.searchsorted(y, grid[:-1], side="right") / len(y)
    return float(np.sum(np.abs(cdf_x - cdf_y) * np.diff(grid)))


def spearman(x, y):
    """Spearman rank correlation (average ranks for ties)."""
    import numpy as np

    def ranks(v):
        v = np.asarray(v, float)
        order = v.argsort()
        r = np.empty(len(v))
        r[order] = np.arange(len(v))
        for value in np.unique(v):  # ties share their mean rank
            r[v == value] = r[v == value].mean()
        return r

    rx, ry = ranks(x), ranks(y)
    if rx.std() == 0 or ry.std() == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])
