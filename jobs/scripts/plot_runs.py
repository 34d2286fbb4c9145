#!/usr/bin/python3
"""Paper-ready figures of a comparison of stored benthic runs (Debian's /usr/bin/python3: h5py,
matplotlib, numpy).

  plot_runs.py --comparison DIR/NAME.json --out DIR/NAME     (what `benthic compare --plot` runs)
  plot_runs.py --out PREFIX INPUT...                          (groups by experiment and condition,
                                                               no tests)

The comparison file is `benthic compare`'s (groups, their run files and seeds, the generation of
the tests and the tests). Writes, each as PDF, SVG and PNG (300 dpi), sized for one journal
column (3.5 in wide, 8 pt text):
  PREFIX-survival.*      best survival over generations: per group the median as a step line, the
                         quartiles as a band, one thin line per run (the paper's Figure 1)
  PREFIX-final.*         best survival at the tests' generation: every run's point, the median
                         and quartiles, n, the generation and the tests' results
  PREFIX-archive.*       novelty archive size over generations, for the groups that have an
                         archive only (not written when none has)
  PREFIX-descriptors-GROUP.*  Nm0 descriptor space (survival x max cells) of each run of a group
                         whose runs store Nm0 (survival, nm0), and pooled: archive entries coloured
                         by their generation of entry (the survival condition, which keeps no
                         archive: every generation's population), the final population in black
Every group keeps one colour in every figure: the condition's (survival grey, nm0 blue, nm1
orange, nm2 green) when each condition is one group, else one per group. Only what the run files
declare complete (the `generations_done` attribute) is read.
"""
import argparse
import glob
import json
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

CONDITION_COLOURS = {"survival": "#555555", "nm0": "#0072B2", "nm1": "#E69F00", "nm2": "#009E73"}
# Okabe and Ito's colour-blind-safe palette, for groups that are not one per condition.
GROUP_COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
                 "#F0E442"]
COLUMN_WIDTH = 3.5  # inches: one journal column
SURVIVAL_LABEL = "best survival time (time units)"

plt.rcParams.update({
    "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "legend.fontsize": 7,
    "xtick.labelsize": 7, "ytick.labelsize": 7, "axes.spines.top": False,
    "axes.spines.right": False, "savefig.bbox": "tight", "savefig.pad_inches": 0.02,
    "pdf.fonttype": 42, "svg.fonttype": "none", "lines.solid_capstyle": "butt",
})


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_run(path):
    with h5py.File(path, "r") as f:
        if text(f.attrs.get("schema", "")) != "benthic-run":
            sys.exit(f"plot_runs.py: {path}: not a benthic run file")
        done = int(f.attrs["generations_done"])
        s = f["statistics"]
        run = {
            "file": path, "condition": text(f.attrs["condition"]), "seed": int(f.attrs["seed"]),
            "best": np.asarray(s["best"][:done]), "archive_size": np.asarray(s["archive_size"][:done]),
            "dimension": int(f.attrs["descriptor_dimension"]),
        }
        if done and run["dimension"] == 3:
            ind = f["individuals"]
            end = int(s["first_row"][done - 1] + s["rows"][done - 1])
            first_last = int(s["first_row"][done - 1])
            descriptor = np.asarray(ind["descriptor"][:end])
            run["population"] = descriptor
            run["population_generation"] = np.asarray(ind["generation"][:end])
            run["final"] = descriptor[first_last:end]
            size = int(s["archive_size"][done - 1])
            run["archive"] = np.asarray(f["archive/descriptor"][:size])
            run["archive_generation"] = np.asarray(f["archive/generation"][:size])
        return run


def comparison_of_inputs(inputs):
    """A comparison without tests from experiment directories or run files."""
    files = []
    for path in inputs:
        if os.path.isdir(path):
            found = sorted(glob.glob(os.path.join(path, "runs", "*.h5")))
            found += sorted(glob.glob(os.path.join(path, "*", "runs", "*.h5")))
            if not found:
                sys.exit(f"plot_runs.py: {path}: no runs/*.h5 in this directory")
            files.extend(found)
        elif os.path.isfile(path):
            files.append(path)
        else:
            sys.exit(f"plot_runs.py: {path}: no such file or directory")
    groups = {}
    for path in files:
        with h5py.File(path, "r") as f:
            key = (text(f.attrs["experiment"]), text(f.attrs["condition"]))
            seed = int(f.attrs["seed"])
        groups.setdefault(key, []).append({"file": os.path.abspath(path), "condition": key[1],
                                           "seed": seed})
    several = len({k[0] for k in groups}) > 1
    return {"groups": [{"label": f"{e}/{c}" if several else c, "condition": c,
                        "runs": sorted(runs, key=lambda r: r["seed"])}
                       for (e, c), runs in groups.items()],
            "tests": [], "generation": None, "warnings": []}


def colours_of(groups):
    conditions = [g.get("condition", "") for g in groups]
    if all(c in CONDITION_COLOURS for c in conditions) and len(set(conditions)) == len(conditions):
        return [CONDITION_COLOURS[c] for c in conditions]
    return [GROUP_COLOURS[i % len(GROUP_COLOURS)] for i in range(len(groups))]


# Median lines cycle through these, so that groups whose medians coincide stay visible (and the
# figures read in grey).
LINE_STYLES = ["-", (0, (4, 1.5)), (0, (1, 1)), (0, (4, 1.5, 1, 1.5))]


def spread(values, width=0.3):
    """x offsets for a strip plot: equal (or nearly equal) values side by side, evenly spaced
    over `width`, centred; a value alone stays on the centre line. Deterministic."""
    values = np.asarray(values, dtype=float)
    span = float(values.max() - values.min()) if len(values) else 0.0
    tolerance = max(span * 0.015, 1e-9 * max(1.0, float(np.abs(values).max(initial=0.0))))
    offsets = np.zeros(len(values))
    order = np.argsort(values, kind="stable")
    start = 0
    while start < len(order):
        end = start + 1
        while end < len(order) and values[order[end]] - values[order[start]] <= tolerance:
            end += 1
        count = end - start
        if count > 1:
            step = min(width / (count - 1), 0.08)
            for k, index in enumerate(order[start:end]):
                offsets[index] = (k - (count - 1) / 2) * step
        start = end
    return offsets


def save(fig, prefix, name):
    written = []
    for ext in ("pdf", "svg", "png"):
        path = f"{prefix}-{name}.{ext}"
        fig.savefig(path, dpi=300)
        written.append(path)
    plt.close(fig)
    return written


def integer_generations(ax, length):
    ax.xaxis.set_major_locator(MaxNLocator(integer=True, nbins=6))
    ax.set_xlim(-0.5, max(length, 1) - 0.5)
    ax.set_xlabel("generation")


def steps(ax, values, **style):
    """Each generation's value as a step from g - 1/2 to g + 1/2 (the last one drawn whole)."""
    edges = np.arange(len(values) + 1) - 0.5
    ax.step(edges, np.append(values, values[-1]), where="post", **style)


def band(ax, low, high, **style):
    edges = np.arange(len(low) + 1) - 0.5
    ax.fill_between(edges, np.append(low, low[-1]), np.append(high, high[-1]), step="post", lw=0,
                    **style)


def runs_and_quartiles(ax, curves, colour, line_style, label):
    """One curve per run (thin), the band between the quartiles, the median (thick, labelled)."""
    for curve in curves:
        steps(ax, curve, color=colour, lw=0.5, alpha=0.4)
    q1, median, q3 = np.percentile(curves, [25, 50, 75], axis=0)
    band(ax, q1, q3, color=colour, alpha=0.2)
    steps(ax, median, color=colour, lw=1.6, ls=line_style, label=label)


def survival_figure(groups, colours, prefix):
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH, 2.5))
    longest = 1
    for i, (group, colour) in enumerate(zip(groups, colours)):
        runs = group["data"]
        length = min(len(r["best"]) for r in runs)
        if length == 0:
            continue
        longest = max(longest, length)
        curves = np.array([r["best"][:length] for r in runs])
        runs_and_quartiles(ax, curves, colour, LINE_STYLES[i % len(LINE_STYLES)],
                           f"{group['label']} (n={len(runs)})")
    integer_generations(ax, longest)
    ax.set_ylabel(SURVIVAL_LABEL)
    ax.legend(frameon=False, loc="best")
    ax.set_title("median (line), quartiles (band), runs (thin lines)", loc="left", fontsize=7)
    return save(fig, prefix, "survival")


def stars(p):
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else "n.s."


def test_lines(tests):
    lines = []
    for t in tests:
        parts = []
        if t.get("t_valid"):
            kind = "paired t" if t["paired"] else "Welch t"
            parts.append(f"{kind}({t['t_dof']:.3g}) = {t['t']:.3g}, p = {t['t_p_holm']:.3g} "
                         f"{stars(t['t_p_holm'])}")
        else:
            parts.append("t: not tested (no df)")
        if t.get("u_valid"):
            parts.append(f"U = {t['u']:.4g}, p = {t['u_p_holm']:.3g} {stars(t['u_p_holm'])}")
        parts.append(f"A12 = {t['a12']:.2f}")
        lines.append(f"{t['a']} vs {t['b']}: " + "; ".join(parts))
    if lines:
        lines.append("p Holm-corrected; * < 0.05, ** < 0.01, *** < 0.001, n.s. not significant")
    return lines


def final_figure(groups, colours, comparison, prefix):
    generation = comparison.get("generation")
    lengths = [len(r["best"]) for g in groups for r in g["data"]]
    if generation is None or generation < 0:
        generation = min(lengths) - 1
    tests = comparison.get("tests", [])
    lines = test_lines(tests)
    height = 2.4 + 0.14 * len(lines)
    # One column for up to four groups, two beyond.
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH if len(groups) <= 4 else 2 * COLUMN_WIDTH, height))
    for i, (group, colour) in enumerate(zip(groups, colours)):
        values = np.array([r["best"][generation] for r in group["data"]])
        x = i + spread(values)
        ax.scatter(x, values, s=12, color=colour, edgecolor="white", linewidth=0.4, zorder=3)
        q1, median, q3 = np.percentile(values, [25, 50, 75])
        ax.add_patch(plt.Rectangle((i - 0.25, q1), 0.5, q3 - q1, facecolor=colour, alpha=0.18,
                                   edgecolor="none", zorder=1))
        ax.plot([i - 0.28, i + 0.28], [median, median], color=colour, lw=1.2, zorder=2)
    ax.set_xticks(range(len(groups)))
    # "mr05/nm0" on two lines: labels of several experiments stay apart.
    labels = [g["label"].replace("/", "\n") + f"\nn={len(g['data'])}" for g in groups]
    ax.set_xticklabels(labels)
    ax.set_xlim(-0.6, len(groups) - 0.4)
    ax.set_ylabel(SURVIVAL_LABEL)
    ax.set_title(f"generation {generation}: runs (points), median (bar), quartiles (box)",
                 loc="left", fontsize=7)
    if lines:
        # Below the tick labels, whatever their number of lines (the saved figure grows to fit).
        tick_lines = max(label.count("\n") + 1 for label in labels)
        ax.annotate("\n".join(lines), xy=(0, 0), xycoords="axes fraction",
                    xytext=(0, -(tick_lines * 8.5 + 8)), textcoords="offset points", ha="left",
                    va="top", fontsize=6.5, annotation_clip=False)
    return save(fig, prefix, "final")


def archive_figure(groups, colours, prefix):
    with_archive = [(g, c) for g, c in zip(groups, colours)
                    if any(len(r["archive_size"]) and r["archive_size"][-1] > 0 for r in g["data"])]
    if not with_archive:
        return []
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH, 2.5))
    longest = 1
    for group, colour in with_archive:
        i = groups.index(group)
        runs = group["data"]
        length = min(len(r["archive_size"]) for r in runs)
        longest = max(longest, length)
        sizes = np.array([r["archive_size"][:length] for r in runs])
        runs_and_quartiles(ax, sizes, colour, LINE_STYLES[i % len(LINE_STYLES)],
                           f"{group['label']} (n={len(runs)})")
    integer_generations(ax, longest)
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("novelty archive size (entries)")
    ax.legend(frameon=False, loc="best")
    return save(fig, prefix, "archive")


def safe(name):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name)


def descriptor_points(run):
    """(points, generations of entry, kind) of a run: its archive, else its populations."""
    if len(run["archive"]):
        return run["archive"], run["archive_generation"], "archive entries"
    return run["population"], run["population_generation"], "individuals of every generation"


def descriptor_figures(groups, prefix):
    written = []
    for group in groups:
        runs = [r for r in group["data"] if "final" in r]
        if not runs:
            continue
        last = max(int(r["population_generation"].max()) for r in runs)
        panels = runs + [None]  # the last panel pools the group
        columns = min(3, len(panels))
        rows = (len(panels) + columns - 1) // columns
        fig, axes = plt.subplots(rows, columns, figsize=(COLUMN_WIDTH * 2, 2.0 * rows + 0.4),
                                 sharex=True, sharey=True, squeeze=False)
        all_points = np.vstack([np.vstack([descriptor_points(r)[0], r["final"]]) for r in runs])
        x_max = max(float(all_points[:, 0].max()), 1.0) * 1.05
        y_max = max(float(all_points[:, 1].max()), 1.0) * 1.08
        # Organisms of one cell and of hundreds: cell counts on a log scale (they are >= 1).
        log_cells = y_max > 60
        kind = ""
        scatter = None
        for ax, run in zip(axes.flat, panels):
            members = runs if run is None else [run]
            for r in members:
                points, generations, kind = descriptor_points(r)
                # Rasterised in the PDF and SVG: a paper-sized survival run is 60,000 points.
                scatter = ax.scatter(points[:, 0], points[:, 1], c=generations, cmap="viridis",
                                     vmin=0, vmax=max(last, 1), s=7, linewidths=0, alpha=0.85,
                                     rasterized=True)
                ax.scatter(r["final"][:, 0], r["final"][:, 1], s=12, facecolors="none",
                           edgecolors="black", linewidths=0.5)
            ax.set_title("pooled: " + f"{len(runs)} runs" if run is None
                         else f"{run['condition']}-{run['seed']}", loc="left", fontsize=7)
            ax.set_xlim(-0.03 * x_max, x_max)
            if log_cells:
                ax.set_yscale("log")
                ax.set_ylim(0.7, y_max * 1.6)
                ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(
                    lambda v, _: f"{v:g}"))
            else:
                ax.set_ylim(-0.04 * y_max, y_max)
                ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        for ax in axes.flat[len(panels):]:
            ax.set_visible(False)
        for ax in axes[-1, :]:
            ax.set_xlabel("Nm0 survival (time units)")
        for ax in axes[:, 0]:
            ax.set_ylabel("Nm0 max cells" + (" (log scale)" if log_cells else ""))
        colour_meaning = "generation of entry" if kind == "archive entries" else "generation"
        fig.suptitle(f"{group['label']}: {kind} coloured by {colour_meaning}; "
                     f"final population (generation {last}) circled in black",
                     x=0.0, ha="left", fontsize=7.5)
        fig.tight_layout(rect=(0, 0, 0.9, 0.95))
        cax = fig.add_axes([0.92, 0.15, 0.015, 0.7])
        bar = fig.colorbar(scatter, cax=cax)
        bar.set_label(colour_meaning)
        bar.locator = MaxNLocator(integer=True)
        bar.update_ticks()
        written += save(fig, prefix, "descriptors-" + safe(group["label"]))
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="path prefix of the figures")
    parser.add_argument("--comparison", help="benthic compare's comparison file (JSON)")
    parser.add_argument("inputs", nargs="*")
    args = parser.parse_args()
    if args.comparison:
        with open(args.comparison) as f:
            comparison = json.load(f)
    elif args.inputs:
        comparison = comparison_of_inputs(args.inputs)
    else:
        sys.exit("plot_runs.py: give --comparison FILE or inputs")
    groups = comparison["groups"]
    for g in groups:
        g["data"] = [read_run(r["file"]) for r in g["runs"]]
    out_dir = os.path.dirname(args.out)
    if out_dir:
        os.makedirs(out_dir, exist_ok=True)
    colours = colours_of(groups)
    written = survival_figure(groups, colours, args.out)
    written += final_figure(groups, colours, comparison, args.out)
    written += archive_figure(groups, colours, args.out)
    written += descriptor_figures(groups, args.out)
    for path in written:
        print(f"wrote {path}")
    print(f"plot_runs.py: {len(groups)} groups, {sum(len(g['data']) for g in groups)} runs, "
          f"{len(written) // 3} figures")


if __name__ == "__main__":
    main()
