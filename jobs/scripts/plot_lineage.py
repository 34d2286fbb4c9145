#!/usr/bin/python3
"""The lineage of a genome, drawn (Debian's /usr/bin/python3: h5py, matplotlib).

  plot_lineage.py RUN.h5 LINEAGE.csv --out PREFIX

LINEAGE.csv is `benthic lineage --csv`'s table (one row per ancestor, oldest first). Writes
PREFIX.pdf, .svg and .png: the survival of each ancestor along the lineage (a step per
generation), each marked by the operator that made it, beside the run's best and median survival
per generation in grey; a second panel gives the ancestors' largest number of cells when the run
stores Nm0.
"""
import argparse
import csv

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

MARKERS = {"initial": ("o", "#000000"), "copy": ("s", "#56B4E9"), "mutation": ("^", "#D55E00"),
           "crossover": ("D", "#009E73"), "crossover+mutation": ("P", "#CC79A7"),
           "elite": ("*", "#E69F00")}

plt.rcParams.update({
    "font.size": 8, "axes.labelsize": 8, "legend.fontsize": 6.5, "xtick.labelsize": 7,
    "ytick.labelsize": 7, "axes.spines.top": False, "axes.spines.right": False,
    "savefig.bbox": "tight", "pdf.fonttype": 42, "svg.fonttype": "none",
})


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("lineage")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    with open(args.lineage, newline="") as f:
        rows = list(csv.DictReader(f))
    with h5py.File(args.run, "r") as f:
        done = int(f.attrs["generations_done"])
        best = f["statistics/best"][:done]
        median = f["statistics/median"][:done]
        condition = f.attrs["condition"]
        seed = int(f.attrs["seed"])
    generation = np.array([int(r["generation"]) for r in rows])
    survival = np.array([float(r["survival"]) for r in rows])
    has_cells = all(r["cells"] != "" for r in rows)
    panels = 2 if has_cells else 1
    fig, axes = plt.subplots(panels, 1, figsize=(3.5, 2.4 * panels), sharex=True, squeeze=False)
    ax = axes[0, 0]
    ax.plot(np.arange(done), best, color="#999999", lw=1.0, drawstyle="steps-post",
            label="run: best")
    ax.plot(np.arange(done), median, color="#999999", lw=1.0, ls=(0, (2, 1.5)),
            drawstyle="steps-post", label="run: median")
    ax.plot(generation, survival, color="#0072B2", lw=1.2, drawstyle="steps-post", zorder=2,
            label="lineage")
    for op, (marker, colour) in MARKERS.items():
        mask = np.array([r["operator"] == op for r in rows])
        if mask.any():
            ax.scatter(generation[mask], survival[mask], marker=marker, color=colour, s=22,
                       edgecolor="black", linewidth=0.3, zorder=3, label=op)
    ax.set_ylabel("survival time (time units)")
    ax.set_title(f"{condition}-{seed}: ancestors of genome {rows[-1]['id']} "
                 f"(generation {rows[-1]['generation']})", loc="left", fontsize=7.5)
    ax.legend(frameon=False, ncol=2, loc="best")
    if has_cells:
        cells = np.array([float(r["cells"]) for r in rows])
        ax2 = axes[1, 0]
        ax2.plot(generation, cells, color="#0072B2", lw=1.2, drawstyle="steps-post")
        for op, (marker, colour) in MARKERS.items():
            mask = np.array([r["operator"] == op for r in rows])
            if mask.any():
                ax2.scatter(generation[mask], cells[mask], marker=marker, color=colour, s=22,
                            edgecolor="black", linewidth=0.3, zorder=3)
        ax2.set_ylabel("max cells (Nm0)")
        if cells.max() > 60:
            ax2.set_yscale("log")
            ax2.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        else:
            ax2.yaxis.set_major_locator(MaxNLocator(integer=True))
    bottom = axes[-1, 0]
    bottom.set_xlabel("generation")
    bottom.xaxis.set_major_locator(MaxNLocator(integer=True, nbins=6))
    bottom.set_xlim(-0.5, max(done - 0.5, 0.5))
    for ext in ("pdf", "svg", "png"):
        fig.savefig(f"{args.out}.{ext}", dpi=300)
        print(f"wrote {args.out}.{ext}")


if __name__ == "__main__":
    main()
