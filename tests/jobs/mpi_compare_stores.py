"""Compares the stored results of one job made several times (tests/jobs/mpi_ranks_test.sh).

    /usr/bin/python3 mpi_compare_stores.py REFERENCE_DIR OTHER_DIR...
    /usr/bin/python3 mpi_compare_stores.py --alter DIR DATASET   (changes DATASET's first element
                                                                in DIR's first run file holding one)

Every HDF5 file under REFERENCE_DIR must exist in each OTHER_DIR with the same datasets and
attributes, compared by content (strings by their characters, numbers bit for bit), except the
timings and who made the file when. A run file must hold every dataset a user analyses, so that a
schema change cannot quietly take one out of the comparison. Exit status 1 on any difference.
"""
import pathlib
import sys

import h5py
import numpy

# What may differ between two makings of one job: the timings, and the host, rank count and time
# of the session (a checkpoint's checksum covers its timings). Everything else must be identical.
CIRCUMSTANTIAL_DATASETS = {"seconds", "evaluation_seconds", "wall_seconds"}
CIRCUMSTANTIAL_ATTRIBUTES = {"host", "ranks", "created", "checksum"}

# What a user analyses in a run file (docs/hdf5-schema.md): population, genomes, survival,
# descriptors, novelty, archive, statistics.
ANALYSED = (
    ["job"]
    + ["individuals/" + n for n in (
        "generation", "id", "parents", "operator", "needs_evaluation", "result_source",
        "survival", "novelty", "descriptor", "failed", "failure_reason", "beta", "delta",
        "protein_offset", "protein_count")]
    + ["proteins/" + n for n in ("genome_row", "kind", "index", "id", "enh", "inh")]
    + ["statistics/" + n for n in (
        "generation", "best", "q1", "median", "q3", "mean", "archive_size", "archive_added",
        "evaluated", "reused", "failed", "first_row", "rows")]
    + ["archive/descriptor", "archive/genome", "archive/generation"]
)


def text_of(x):
    """One element as text: never the bytes that hold it, which for h5py's variable-length
    strings and sequences are pointers."""
    if isinstance(x, bytes):
        return "b:" + x.decode("utf-8", "surrogateescape")
    if isinstance(x, str):
        return "s:" + x
    if isinstance(x, (numpy.ndarray, numpy.void, tuple, list)):
        return "a:" + repr([text_of(y) for y in numpy.asarray(x, dtype=object).ravel().tolist()])
    if isinstance(x, (float, numpy.floating)):
        return "f:" + numpy.float64(x).tobytes().hex()
    return type(x).__name__ + ":" + str(x)


def canonical(value):
    """A value as comparable text: numbers by dtype, shape and bits; anything holding strings or
    variable-length data (h5py gives object or structured arrays, bytes, str) element by element."""
    a = numpy.asarray(value)
    if a.dtype.kind in "OSUV":
        objects = numpy.asarray(value, dtype=object)
        return "text" + repr(objects.shape) + repr([text_of(x) for x in objects.ravel().tolist()])
    return a.dtype.str + repr(a.shape) + a.tobytes().hex()


def items(path):
    found = {}

    def add_attributes(name, obj):
        for key, value in obj.attrs.items():
            if key not in CIRCUMSTANTIAL_ATTRIBUTES:
                found[name + "@" + key] = canonical(value)

    def visit(name, obj):
        add_attributes(name, obj)
        if isinstance(obj, h5py.Dataset) and name.split("/")[-1] not in CIRCUMSTANTIAL_DATASETS:
            found[name] = canonical(obj[()])

    with h5py.File(path, "r") as f:
        add_attributes("/", f)
        f.visititems(visit)
    return found


def h5_files(directory):
    return {p.relative_to(directory) for p in directory.rglob("*.h5")}


def main(arguments):
    reference, *others = map(pathlib.Path, arguments)
    files = sorted(h5_files(reference))
    problems = []
    runs = [f for f in files if f.parts[0] == "runs"]
    if not runs:
        problems.append(f"{reference}: no runs/*.h5")
    for file in runs:
        missing = [n for n in ANALYSED if n not in items(reference / file)]
        if missing:
            problems.append(f"{reference / file}: lacks {', '.join(missing)}")
    compared = 0
    for other in others:
        extra = sorted(map(str, h5_files(other) - set(files)))
        if extra:
            problems.append(f"{other} has files {reference} lacks: {', '.join(extra)}")
        for file in files:
            a = items(reference / file)
            b = items(other / file) if (other / file).exists() else {}
            compared += len(a)
            differing = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
            if differing:
                problems.append(
                    f"{other / file} differs from {reference / file}: {', '.join(differing[:20])}")
    if problems:
        print("\n".join(problems))
        return 1
    print(f"all {len(files)} stored HDF5 files of {reference} identical in",
          " ".join(str(o) for o in others), f"({compared} datasets and attributes compared)")
    return 0


def alter(directory, name):
    """Changes the first element of `name` in the first run file where it has one: the check
    that the comparison sees a change, strings included."""
    for path in sorted((pathlib.Path(directory) / "runs").glob("*.h5")):
        with h5py.File(path, "r+") as f:
            d = f[name]
            if d.shape[0] == 0:
                continue
            if h5py.check_string_dtype(d.dtype):
                d[0] = "altered by hand"
            else:
                d[0] = d[0] + 1
            print(f"altered {path}:{name}[0]")
            return 0
    print(f"no run file of {directory} has an element of {name}")
    return 1


if __name__ == "__main__":
    if sys.argv[1:2] == ["--alter"]:
        sys.exit(alter(*sys.argv[2:4]))
    sys.exit(main(sys.argv[1:]))
