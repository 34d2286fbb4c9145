#!/usr/bin/python3
"""Plots of stored benthic runs (Debian's /usr/bin/python3: h5py, matplotlib).

  plot_runs.py --out PREFIX INPUT...

INPUT is an experiment directory (its runs/*.h5) or a run file. Writes, as PNG and SVG:
  PREFIX-survival.*      best survival over generations: median and quartile band per condition
                         (the paper's Figure 1)
  PREFIX-final.*         final-generation distributions of the best survival per condition
  PREFIX-archive.*       novelty archive size over generations (median per condition)
Only what the run files declare complete (the `generations_done` attribute) is read.
"""
import argparse
import collections
import glob
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def run_files(inputs):
    files = []
    for path in inputs:
        if os.path.isdir(path):
            found = sorted(glob.glob(os.path.join(path, "runs", "*.h5")))
            if not found:
                sys.exit(f"plot_runs.py: {path}: no runs/*.h5 in this directory")
            files.extend(found)
        elif os.path.isfile(path):
            files.append(path)
        else:
            sys.exit(f"plot_runs.py: {path}: no such file or directory")
    return files


def read_run(path):
    with h5py.File(path, "r") as f:
        if f.attrs.get("schema") not in ("benthic-run", b"benthic-run"):
            sys.exit(f"plot_runs.py: {path}: not a benthic run file")
        done = int(f.attrs["generations_done"])
        condition = f.attrs["condition"]
        condition = condition.decode() if isinstance(condition, bytes) else str(condition)
        stats = f["statistics"]
        return condition, np.asarray(stats["best"][:done]), np.asarray(stats["archive_size"][:done])


def by_condition(files):
    runs = collections.OrderedDict()
    for path in files:
        condition, best, archive = read_run(path)
        runs.setdefault(condition, []).append((best, archive))
    return runs


def save(fig, prefix, name):
    for ext in ("png", "svg"):
        fig.savefig(f"{prefix}-{name}.{ext}", dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="path prefix of the pictures")
    parser.add_argument("inputs", nargs="+")
    args = parser.parse_args()
    runs = by_condition(run_files(args.inputs))
    out_dir = os.path.dirname(args.out)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for condition, members in runs.items():
        length = min(len(best) for best, _ in members)
        curves = np.array([best[:length] for best, _ in members])
        q1, median, q3 = np.percentile(curves, [25, 50, 75], axis=0)
        generations = np.arange(length)
        ax.plot(generations, median, label=f"{condition} (n={len(members)})")
        ax.fill_between(generations, q1, q3, alpha=0.25)
    ax.set_xlabel("generation")
    ax.set_ylabel("best survival time")
    ax.set_title("Best survival: median and quartiles over runs")
    ax.legend()
    save(fig, args.out, "survival")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    finals = [[best[-1] for best, _ in members if len(best)] for members in runs.values()]
    ax.boxplot(finals, labels=list(runs.keys()))
    ax.set_ylabel("best survival at the last generation")
    ax.set_title("Final-generation distributions")
    save(fig, args.out, "final")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for condition, members in runs.items():
        length = min(len(archive) for _, archive in members)
        sizes = np.array([archive[:length] for _, archive in members])
        ax.plot(np.arange(length), np.median(sizes, axis=0), label=condition)
    ax.set_xlabel("generation")
    ax.set_ylabel("archive size (median over runs)")
    ax.set_title("Novelty archive size")
    ax.legend()
    save(fig, args.out, "archive")
    print(f"plot_runs.py: wrote {args.out}-survival, -final, -archive (.png, .svg); "
          f"curves: {len(runs)} conditions, {sum(len(m) for m in runs.values())} runs")


if __name__ == "__main__":
    main()
