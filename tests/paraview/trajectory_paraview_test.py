"""Opens a benthic trajectory's XDMF file in ParaView, as a user would, and checks every frame:
its time, its number of points and cells (one Polyvertex cell per cell of the organism) and its
node arrays, against the HDF5 file beside it. Usage:
    /usr/bin/python3 trajectory_paraview_test.py /absolute/path/gen-NNNNN.xmf
(run by trajectory_paraview_test.cpp). Exits 1 listing every failed check. The Xdmf3 reader aborts
the process on any error, so one process checks one file."""

import os
import sys

import h5py
from paraview.simple import OpenDataFile

ARRAYS = ("id", "parent", "radius", "light", "nutrient", "state")


def main(xmf):
    failures = []
    h5_path = xmf[:-len(".xmf")] + ".h5"
    with h5py.File(h5_path, "r") as f:
        cells = f["index/cells"][:]
        clocks = f["index/clock"][:]
        frames = [(clocks[i], int(cells[i]), f"frames/{i:06d}") for i in range(len(cells))
                  if cells[i] > 0]
        expected_radius = {name: f[name + "/radius"][:] for _, _, name in frames}
    reader = OpenDataFile(xmf)
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    if len(times) != len(frames):
        failures.append(f"{len(times)} time steps, {len(frames)} frames with cells")
    for (clock, n, name), time in zip(frames, times):
        if abs(time - clock) > 1e-9 * max(1.0, abs(clock)):
            failures.append(f"{name}: time {time}, clock {clock}")
        # The reader's own output at that time (paraview.simple's UpdatePipeline treats time 0 as
        # "no time", and Fetch updates at the animation's time).
        reader.UpdatePipeline(time)
        data = reader.GetClientSideObject().GetOutputDataObject(0)
        if data.GetNumberOfPoints() != n:
            failures.append(f"{name}: {data.GetNumberOfPoints()} points, {n} cells")
        if data.GetNumberOfCells() != n:
            failures.append(f"{name}: {data.GetNumberOfCells()} cells, expected {n}")
        point_data = data.GetPointData()
        for array in ARRAYS:
            values = point_data.GetArray(array)
            if values is None or values.GetNumberOfTuples() != n:
                failures.append(f"{name}: point array {array} missing or of the wrong size")
        radius = point_data.GetArray("radius")
        if radius is not None and n > 0:
            last = radius.GetValue(n - 1)
            if last != expected_radius[name][n - 1]:
                failures.append(f"{name}: radius {last}, stored {expected_radius[name][n - 1]}")
    for failure in failures:
        print("FAILED:", failure)
    print(f"{len(frames)} frames checked, {len(failures)} failed checks")
    return 1 if failures else 0


if __name__ == "__main__":
    os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
    sys.exit(main(os.path.abspath(sys.argv[1])))
