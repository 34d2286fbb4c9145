#!/usr/bin/python3
"""Reads `benthic export`'s tables back with the csv module (and json for JSON lines) and checks
every number against the run files with h5py, bit for bit.

  export_readback.py DIR WHAT TABLE.csv|TABLE.jsonl
"""
import csv
import glob
import json
import math
import os
import struct
import sys

import h5py
import numpy as np


def bits(x):
    return struct.pack("<d", float(x))


def same(text_value, h5_value, where):
    if isinstance(h5_value, (float, np.floating)):
        value = float(text_value)
        if bits(value) != bits(h5_value) and not (math.isnan(value) and math.isnan(h5_value)):
            sys.exit(f"{where}: exported {text_value!r}, stored {float(h5_value)!r}")
    else:
        if str(text_value) != str(h5_value):
            sys.exit(f"{where}: exported {text_value!r}, stored {h5_value!r}")


def rows_of(table):
    if table.endswith(".jsonl"):
        with open(table) as f:
            rows = [json.loads(line) for line in f]
        return [{k: ("" if v is None else (repr(v) if isinstance(v, float) else str(v)))
                 for k, v in r.items()} for r in rows], list(rows[0].keys())
    with open(table, newline="") as f:
        reader = csv.DictReader(f)
        return list(reader), reader.fieldnames


def main():
    directory, what, table = sys.argv[1:4]
    rows, header = rows_of(table)
    runs = {}
    for path in sorted(glob.glob(os.path.join(directory, "runs", "*.h5"))):
        f = h5py.File(path, "r")
        runs[f"{f.attrs['condition']}-{f.attrs['seed']}"] = f
    by_run = {}
    for r in rows:
        by_run.setdefault(r["run"], []).append(r)
    assert set(by_run) <= set(runs), (set(by_run), set(runs))
    checked = 0
    for name, f in runs.items():
        mine = by_run.get(name, [])
        done = int(f.attrs["generations_done"])
        s = f["statistics"]
        if what == "generations":
            assert len(mine) == done, (name, len(mine), done)
            for g, r in enumerate(mine):
                for column in ("best", "q1", "median", "q3", "mean", "archive_size", "archive_added",
                               "evaluated", "reused", "failed", "evaluation_seconds",
                               "wall_seconds", "generation"):
                    same(r[column], s[column][g], f"{name} generation {g} {column}")
                    checked += 1
        elif what in ("individuals", "archive"):
            group = f["individuals"] if what == "individuals" else f["archive"]
            names = [str(n) for n in group["descriptor"].attrs["names"]]
            assert all(n in header for n in names), (names, header)
            count = (int(s["first_row"][done - 1] + s["rows"][done - 1]) if what == "individuals"
                     else int(s["archive_size"][done - 1]))
            assert len(mine) == count, (name, len(mine), count)
            descriptor = group["descriptor"][:count]
            for i, r in enumerate(mine):
                if what == "individuals":
                    for column in ("survival", "novelty", "seconds", "beta", "delta", "id",
                                   "generation", "result_source"):
                        same(r[column], group[column][i], f"{name} row {i} {column}")
                    same(r["parent_1"], group["parents"][i][0], f"{name} row {i} parent_1")
                    same(r["parent_2"], group["parents"][i][1], f"{name} row {i} parent_2")
                    op_names = list(group["operator"].attrs["names"])
                    same(r["operator"], op_names[group["operator"][i]], f"{name} row {i} operator")
                    checked += 10
                else:
                    same(r["generation"], group["generation"][i], f"{name} entry {i} generation")
                    same(r["genome"], group["genome"][i], f"{name} entry {i} genome")
                    checked += 2
                for k, n in enumerate(names):
                    same(r[n], descriptor[i][k], f"{name} row {i} {n}")
                    checked += 1
        elif what == "runs":
            assert len(mine) == 1
            r = mine[0]
            same(r["generations_done"], done, f"{name} generations_done")
            same(r["final_best"], s["best"][done - 1], f"{name} final_best")
            job = json.loads(f["job"][()])
            same(r["evolution.mutation_rate"], job["evolution"]["mutation_rate"], f"{name} job key")
            checked += 3
    print(f"export_readback.py: {what}: {len(rows)} rows, {checked} values identical")


if __name__ == "__main__":
    main()
