"""Reads an experiment directory with plain h5py, as a user would, and checks it against
docs/hdf5-schema.md: every documented dataset and attribute with its type and shape, and the
values that must agree with each other. Usage: /usr/bin/python3 h5py_schema_test.py DIR
(run by h5py_schema_test.cpp on a tiny experiment). Exits 1 listing every failed check."""

import json
import os
import re
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def text(value):
    return value.decode() if isinstance(value, (bytes, np.bytes_)) else value


def expect_dataset(group, name, dtype, shape):
    if not check(name in group, f"{group.file.filename}: {group.name}/{name} is missing"):
        return None
    d = group[name]
    where = f"{group.file.filename}: {d.name}"
    if dtype == "str":
        check(h5py.check_string_dtype(d.dtype) is not None, f"{where} is {d.dtype}, not text")
    else:
        check(d.dtype == np.dtype(dtype), f"{where} is {d.dtype}, expected {dtype}")
    check(d.shape == shape, f"{where} has shape {d.shape}, expected {shape}")
    return d


def check_common(f, schema):
    name = f.filename
    check(text(f.attrs.get("schema")) == schema, f"{name}: schema {f.attrs.get('schema')!r}")
    check(f.attrs.get("schema_version") == 1, f"{name}: schema_version")
    check(isinstance(text(f.attrs.get("program_version")), str), f"{name}: program_version")


def check_provenance(f):
    check(isinstance(f.attrs["host"], str), f"{f.filename}: host")
    check(f.attrs["ranks"].dtype == np.int32 and f.attrs["ranks"] >= 1, f"{f.filename}: ranks")
    check(re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", f.attrs["created"]) is not None,
          f"{f.filename}: created {f.attrs['created']!r}")


def check_experiment(directory):
    with h5py.File(os.path.join(directory, "experiment.h5"), "r") as e:
        check_common(e, "benthic-experiment")
        check_provenance(e)
        job = json.loads(e["job"][()])
        check(job["experiment"]["name"] == e.attrs["experiment"], "experiment name")
        check(job["evolution"]["generations"] == e.attrs["generations"], "generations")
        n = len(job["experiment"]["conditions"]) * job["experiment"]["runs_per_condition"]
        runs = e["runs"]
        expect_dataset(runs, "index", "uint64", (n,))
        expect_dataset(runs, "condition", "str", (n,))
        expect_dataset(runs, "seed", "uint64", (n,))
        expect_dataset(runs, "file", "str", (n,))
        expect_dataset(runs, "status", "str", (n,))
        expect_dataset(runs, "generations_done", "int32", (n,))
        check(list(runs["index"][:]) == list(range(n)), "runs/index")
        statuses = set(runs["status"].asstr()[...])
        check(statuses <= {"running", "finished", "stopped"}, f"statuses {statuses}")
        entries = list(zip(runs["file"].asstr()[...], runs["condition"].asstr()[...],
                           runs["seed"][:], runs["generations_done"][:]))
        return job, entries


def check_run(directory, job, entry):
    path, condition, seed, done_in_experiment = entry
    population = job["evolution"]["population"]
    with h5py.File(os.path.join(directory, path), "r") as f:
        check_common(f, "benthic-run")
        check_provenance(f)
        check(f.attrs["condition"] == condition and f.attrs["seed"] == seed, f"{path}: run")
        check(json.loads(f["job"][()]) == job, f"{path}: job")
        G = int(f.attrs["generations_done"])
        D = int(f.attrs["descriptor_dimension"])
        check(G == done_in_experiment, f"{path}: {G} generations, experiment says {done_in_experiment}")
        check(D == {"survival": 3, "nm0": 3, "nm1": 10}.get(condition, D), f"{path}: D = {D}")

        s = f["statistics"]
        for name in ("best", "q1", "median", "q3", "mean", "evaluation_seconds", "wall_seconds"):
            expect_dataset(s, name, "float64", (G,))
        for name in ("archive_size", "archive_added", "evaluated", "reused", "failed",
                     "first_row", "rows"):
            expect_dataset(s, name, "uint64", (G,))
        expect_dataset(s, "generation", "int32", (G,))
        check(list(s["generation"][:]) == list(range(G)), f"{path}: statistics/generation")
        check(all(s["rows"][:] == population), f"{path}: statistics/rows")
        check(list(s["first_row"][:]) == [g * population for g in range(G)], f"{path}: first_row")

        R = G * population
        ind = f["individuals"]
        for name in ("survival", "novelty", "seconds", "beta", "delta"):
            expect_dataset(ind, name, "float64", (R,))
        for name in ("id", "result_source", "protein_offset"):
            expect_dataset(ind, name, "uint64", (R,))
        for name in ("needs_evaluation", "failed"):
            expect_dataset(ind, name, "uint8", (R,))
        expect_dataset(ind, "generation", "int32", (R,))
        expect_dataset(ind, "operator", "int8", (R,))
        expect_dataset(ind, "protein_count", "uint32", (R,))
        expect_dataset(ind, "parents", "uint64", (R, 2))
        expect_dataset(ind, "descriptor", "float64", (R, D))
        expect_dataset(ind, "failure_reason", "str", (R,))
        check(ind["survival"].maxshape == (None,) and ind["descriptor"].maxshape == (None, D),
              f"{path}: columns are extendible")
        check(ind["survival"].compression == "gzip" and ind["survival"].fletcher32,
              f"{path}: columns are compressed and checksummed")
        descriptor_names = list(ind["descriptor"].attrs["names"])
        if condition == "nm1":
            expected = [f"nm1_s{k}_{v}" for k in range(5) for v in ("cells", "min_y")]
        elif condition == "nm2":
            side = int(round((D // 5) ** 0.5))
            expected = [f"nm2_s{k}_r{r}_c{c}" for k in range(5) for r in range(side)
                        for c in range(side)]
        else:
            expected = ["nm0_survival", "nm0_max_cells", "nm0_lowest_centre"]
        check(descriptor_names == expected, f"{path}: descriptor names {descriptor_names[:4]}")
        check(list(f["archive/descriptor"].attrs["names"]) == expected,
              f"{path}: archive descriptor names")
        names = list(ind["operator"].attrs["names"])
        check(names == ["initial", "copy", "mutation", "crossover", "crossover+mutation", "elite"],
              f"{path}: operator names {names}")

        generation = ind["generation"][:]
        check(all(generation == np.repeat(np.arange(G), population)), f"{path}: generation column")
        ids = ind["id"][:]
        check(list(ids) == list(range(1, R + 1)), f"{path}: ids in order from 1")
        parents = ind["parents"][:]
        operator = ind["operator"][:]
        check(all(operator[:population] == 0) and not parents[:population].any(),
              f"{path}: generation 0 is initial, without parents")
        check(all((parents < ids[:, None]).ravel()), f"{path}: parents are older")
        check(all(operator[population::population] == 5), f"{path}: an elite leads each generation")
        needs = ind["needs_evaluation"][:]
        source = ind["result_source"][:]
        check(all(source[needs == 1] == ids[needs == 1]), f"{path}: a simulated genome is its source")
        check(all(source[needs == 0] < ids[needs == 0]), f"{path}: reused results are older")
        survival = ind["survival"][:]
        failed = ind["failed"][:].astype(bool)
        descriptor = ind["descriptor"][:]
        reasons = ind["failure_reason"].asstr()[...]
        check(all((reasons != "") == failed), f"{path}: a failure has a reason")
        if D == 3:  # Nm0's first value is the survival time, which a failure zeroes
            check(np.array_equal(descriptor[~failed, 0], survival[~failed]), f"{path}: Nm0[0]")
        for g in range(G):
            rows = survival[g * population:(g + 1) * population]
            check(s["best"][g] == rows.max(), f"{path}: best of generation {g}")
            check(np.isclose(s["median"][g], np.median(rows)), f"{path}: median of generation {g}")
            check(s["evaluated"][g] == needs[g * population:(g + 1) * population].sum(),
                  f"{path}: evaluated in generation {g}")
        if condition == "survival":
            check(not ind["novelty"][:].any(), f"{path}: no novelty without novelty search")

        p = f["proteins"]
        offset, count = ind["protein_offset"][:], ind["protein_count"][:]
        P = int(offset[-1] + count[-1]) if R else 0
        for name in ("id", "enh", "inh"):
            expect_dataset(p, name, "int32", (P,))
        expect_dataset(p, "genome_row", "uint64", (P,))
        expect_dataset(p, "kind", "int8", (P,))
        expect_dataset(p, "index", "uint32", (P,))
        check(list(p["kind"].attrs["names"]) == ["input", "output", "regulatory"], f"{path}: kinds")
        check(all(offset[1:] == offset[:-1] + count[:-1]), f"{path}: protein offsets follow")
        genome_row, kind, index = p["genome_row"][:], p["kind"][:], p["index"][:]
        check(all(genome_row == np.repeat(np.arange(R), count)), f"{path}: genome_row")
        inputs = 10 if job["grn"]["bias_input"] else 9
        for r in (0, R - 1):
            k = kind[offset[r]:offset[r] + count[r]]
            i = index[offset[r]:offset[r] + count[r]]
            check((k == 0).sum() == inputs and (k == 1).sum() == 13, f"{path}: row {r}'s proteins")
            check(all(i == np.concatenate([np.arange((k == c).sum()) for c in range(3)])),
                  f"{path}: row {r}'s protein order")
        tags = np.stack([p[t][:] for t in ("id", "enh", "inh")])
        check(tags.min() >= 0 and tags.max() <= 32, f"{path}: tags in [0, 32]")
        beta = ind["beta"][:]
        check(all((beta >= 0.5) & (beta <= 2.0)), f"{path}: beta in [0.5, 2]")

        a = f["archive"]
        A = int(s["archive_size"][G - 1]) if G else 0
        expect_dataset(a, "descriptor", "float64", (A, D))
        expect_dataset(a, "genome", "uint64", (A,))
        expect_dataset(a, "generation", "int32", (A,))
        check(sum(s["archive_added"][:]) == A, f"{path}: archive_added sums to the archive")
        if condition == "survival":
            check(A == 0, f"{path}: the survival condition archives nothing")
        else:
            check(A > 0, f"{path}: a novelty run archives behaviours")
            for e in range(A):  # an archived behaviour is its genome's descriptor
                row = int(a["genome"][e]) - 1
                check(np.array_equal(a["descriptor"][e], descriptor[row]), f"{path}: archive {e}")
                check(a["generation"][e] == generation[row], f"{path}: archive {e}'s generation")
        return G


def check_checkpoints(directory, job, run_name, G):
    folder = os.path.join(directory, "checkpoints", run_name)
    names = sorted(os.listdir(folder))
    kept = job["output"]["checkpoints_kept"]
    check(len(names) == min(kept, G), f"{folder}: {names}")
    check(names[-1] == f"gen-{G:05d}.ckpt.h5", f"{folder}: newest {names[-1]}")
    with h5py.File(os.path.join(folder, names[-1]), "r") as c:
        check_common(c, "benthic-checkpoint")
        check(c.attrs["generation"] == G and c.attrs["checksum"].dtype == np.uint64,
              f"{folder}: attributes")
        check(json.loads(c["job"][()]) == job, f"{folder}: job")
        population = job["evolution"]["population"]
        expect_dataset(c["individuals"], "survival", "float64", (population,))
        check(c["individuals/survival"].chunks is None, f"{folder}: contiguous datasets")


def check_trajectories(directory, job, run_name, G):
    folder = os.path.join(directory, "trajectories", run_name)
    every = job["output"]["trajectory_every"]
    due = sorted({g for g in range(G) if g % every == 0} | {G - 1})
    expected = [f"gen-{g:05d}{ext}" for g in due for ext in (".h5", ".xmf")]
    check(sorted(os.listdir(folder)) == sorted(expected), f"{folder}: {os.listdir(folder)}")
    for g in due:
        h5_path = os.path.join(folder, f"gen-{g:05d}.h5")
        with h5py.File(h5_path, "r") as t:
            check_common(t, "benthic-trajectory")
            check(t.attrs["generation"] == g and t.attrs["run"] == run_name, f"{h5_path}: run")
            check(t.attrs["frame_interval"] == job["output"]["frame_interval"], f"{h5_path}: interval")
            F = int(t.attrs["frames"])
            expect_dataset(t["index"], "step", "int32", (F,))
            expect_dataset(t["index"], "clock", "float64", (F,))
            cells = expect_dataset(t["index"], "cells", "int32", (F,))[:]
            check(json.loads(t["genome"][()])["format"] == "benthic-genome", f"{h5_path}: genome")
            check(json.loads(t["job"][()]) == job, f"{h5_path}: job")
            check(len(t["frames"]) == F, f"{h5_path}: frames")
            for f in (0, F - 1):
                frame = t["frames"][f"{f:06d}"]
                n = int(cells[f])
                check(frame.attrs["cells"] == n, f"{h5_path}: frame {f} cells")
                expect_dataset(frame, "position", "float64", (n, 3))
                for name in ("radius", "light", "nutrient"):
                    expect_dataset(frame, name, "float64", (n,))
                for name in ("id", "parent", "connectivity"):
                    expect_dataset(frame, name, "int32", (n,))
                expect_dataset(frame, "state", "uint8", (n,))
            check(list(t["frames/000000/parent"][:]) == [-1], f"{h5_path}: the seed has no parent")
            xmf = ET.parse(os.path.join(folder, f"gen-{g:05d}.xmf")).getroot()
            collection = xmf.find("Domain/Grid")
            check(collection.get("CollectionType") == "Temporal", f"{h5_path}: temporal collection")
            grids = collection.findall("Grid")
            check(len(grids) == int((cells > 0).sum()), f"{h5_path}: one grid per frame with cells")
            for grid in grids[:2] + grids[-1:]:
                check(grid.find("Topology").get("TopologyType") == "Polyvertex", "topology")
                for item in grid.iter("DataItem"):
                    file_name, dataset = item.text.split(":")
                    check(file_name == os.path.basename(h5_path), f"{h5_path}: xmf file name")
                    shape = tuple(int(x) for x in item.get("Dimensions").split())
                    check(dataset in t and t[dataset].shape == shape, f"{h5_path}: {dataset} {shape}")


def main(directory):
    job, entries = check_experiment(directory)
    with open(os.path.join(directory, "status.json")) as f:
        status = json.load(f)
    check(status["state"] == "finished" and status["runs_done"] == len(entries), "status.json")
    for entry in entries:
        run_name = os.path.basename(entry[0])[:-3]
        G = check_run(directory, job, entry)
        check_checkpoints(directory, job, run_name, G)
        check_trajectories(directory, job, run_name, G)
        check(not os.path.exists(os.path.join(directory, entry[0] + ".mirror")),
              f"{entry[0]}: a finished run has no mirror")
    for failure in failures:
        print("FAILED:", failure)
    print(f"{len(failures)} failed checks")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
