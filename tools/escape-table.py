#!/usr/bin/python3
"""The escape from the first optimum, per run and per condition, beside the 2016 program's runs.

    /usr/bin/python3 tools/escape-table.py DIR [--reference tests/data/reference-2016/runs]
                                               [--generations 3,10,20,40] [--csv OUT.csv]

DIR is an experiment directory (DIR/runs/*.h5). For every run and generation it computes what the
2016 program's reference runs record (tests/data/reference-2016/README.md): the best survival,
the fraction of quiescent genomes (|survival - 6251/150| < 1e-4, elites included), the newly
evaluated genomes of more than 100 cells, and the first generation whose best exceeds 41.7
("escape"). It prints one line per run and a summary per condition, and the same for the reference
runs: survival_K.csv is the survival condition, survival_and_novelty_K.csv nm0.
Only generations whose rows are complete (< generations_done) are read.
"""
import argparse
import csv
import glob
import os
import sys

import h5py
import numpy as np

QUIESCENT = 6251.0 / 150.0
ESCAPE = 41.7


def run_rows(path):
    """Per generation: best, quiescent fraction, new genomes over 100 cells, rows."""
    with h5py.File(path, "r") as f:
        done = int(f.attrs["generations_done"])
        condition = f.attrs["condition"]
        seed = int(f.attrs["seed"])
        ind = f["individuals"]
        gen = ind["generation"][()]
        survival = ind["survival"][()]
        new = ind["needs_evaluation"][()].astype(bool)
        cells = ind["descriptor"][:, 1]  # Nm0 (also the survival condition's): max cells
    rows = []
    for g in range(done):
        m = gen == g
        s = survival[m]
        rows.append({
            "generation": g,
            "best": float(s.max()),
            "median": float(np.median(s)),
            "frac_quiescent": float(np.mean(np.abs(s - QUIESCENT) < 1e-4)),
            "new_over_100_cells": int(np.sum((cells[m] > 100) & new[m])),
        })
    return condition, seed, rows


def reference_rows(path):
    with open(path) as f:
        return [{
            "generation": int(r["generation"]),
            "best": float(r["best_survival"]),
            "median": float(r["median_survival"]),
            "frac_quiescent": float(r["frac_quiescent"]),
            "new_over_100_cells": int(r["n_new_over_100_cells"]),
        } for r in csv.DictReader(f)]


def first_escape(rows):
    for r in rows:
        if r["best"] > ESCAPE:
            return r["generation"]
    return None


def describe(label, runs, at):
    print(f"\n{label}")
    print(f"  {'run':<16} {'gens':>4} {'escape':>6}  " +
          "  ".join(f"q@{g:<3}" for g in at) + "  " + "  ".join(f">100@{g:<3}" for g in at))
    escapes = []
    for name, rows in runs:
        e = first_escape(rows)
        escapes.append(e)
        q = "  ".join(f"{rows[g]['frac_quiescent']:5.2f}" if g < len(rows) else "    -" for g in at)
        big = "  ".join(f"{rows[g]['new_over_100_cells']:7d}" if g < len(rows) else "      -"
                        for g in at)
        print(f"  {name:<16} {len(rows):>4} {str(e) if e is not None else 'none':>6}  {q}  {big}")
    lucky = sum(1 for e in escapes if e == 0)
    later = sorted(e for e in escapes if e not in (None, 0))
    never = sum(1 for e in escapes if e is None)
    print(f"  escaped at generation 0 (lucky start): {lucky}; later: {len(later)} "
          f"(generations {', '.join(map(str, later)) or '-'}); never within the generations "
          f"run: {never}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("directory")
    parser.add_argument("--reference", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "reference-2016", "runs"))
    parser.add_argument("--generations", default="3,10,20,40")
    parser.add_argument("--csv", help="also write every run's rows as one table")
    a = parser.parse_args()
    at = [int(g) for g in a.generations.split(",")]
    files = sorted(glob.glob(os.path.join(a.directory, "runs", "*.h5")))
    if not files:
        sys.exit(f"escape-table: {a.directory}/runs holds no run file")
    by_condition = {}
    table = []
    for path in files:
        condition, seed, rows = run_rows(path)
        by_condition.setdefault(condition, []).append((f"{condition}-{seed}", rows))
        table += [dict(run=f"{condition}-{seed}", condition=condition, seed=seed, **r) for r in rows]
    for condition, runs in sorted(by_condition.items()):
        describe(f"benthic, {condition} ({a.directory})", runs, at)
    for condition, pattern in (("survival", "survival_[0-9]*.csv"),
                               ("nm0", "survival_and_novelty_[0-9]*.csv")):
        refs = sorted(glob.glob(os.path.join(a.reference, pattern)))
        if refs:
            describe(f"2016 program, {condition} ({a.reference})",
                     [(os.path.basename(p)[:-4], reference_rows(p)) for p in refs], at)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            w.writerows(table)


if __name__ == "__main__":
    main()
