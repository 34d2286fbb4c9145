#!/usr/bin/python3
"""Pictures of an organism from a benthic trajectory file (docs/hdf5-schema.md).

For each chosen time, one PNG with two views of the frame nearest to that time: the side view
(x-y, y up, the ground y = 0 marked, mud below and water above) and the top view (x-z). Cells are
drawn as discs of their dynamic radius, painted far to near and paler with distance (an organism
of hundreds of cells keeps its shape), coloured by their light or nutrient energy, by their state
(as in Figure 2 of Disset, Cussat-Blanc and Duthen), or by place (orange in the mud, blue in the
water). Every picture of one call shares one extent; --extent-of widens it to other trajectories'
frames, so that pictures of several organisms share their axes. Each written file is printed on a line
"wrote PATH" (`benthic replay --png` reads these lines).

Usage: /usr/bin/python3 jobs/scripts/draw_organism.py TRAJECTORY.h5 --out DIR [--times 10,50,100]
       [--colour light|nutrient|state|place] [--extent-of OTHER.h5 ...]
"""

import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.colors import ListedColormap, Normalize, to_rgb  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402

DEFAULT_PICTURES = 4
STATE_NAMES = ("quiescent", "growing")
STATE_COLOURS = ("#4c72b0", "#dd8452")
MUD = "#c8b48c"
WATER = "#dcecf8"
IN_MUD = "#d95f02"    # --colour place: a cell whose centre is below the ground
IN_WATER = "#2166ac"  # and one in the water
FARTHEST_SHADE = 0.55  # the farthest cell is this far from its colour toward white


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[1],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="example: /usr/bin/python3 jobs/scripts/draw_organism.py best.h5 --out pictures "
        "--times 10,50,100 --colour state",
    )
    parser.add_argument("trajectory", help="a trajectory file (benthic replay --out, or "
                        "DIR/trajectories/<run>/gen-NNNNN.h5)")
    parser.add_argument("--out", required=True, help="the directory of the PNG files (made if "
                        "missing)")
    parser.add_argument("--times", help="comma-separated times (default: %d evenly spaced frames, "
                        "up to the last one with cells)" % DEFAULT_PICTURES)
    parser.add_argument("--colour", choices=("light", "nutrient", "state", "place"),
                        default="light", help="what the colours show (default: light; place: "
                        "orange in the mud, blue in the water)")
    parser.add_argument("--extent-of", nargs="+", default=[], metavar="OTHER.h5",
                        help="also fit these trajectories' frames in the axes (common axes for "
                        "pictures of several organisms)")
    return parser.parse_args(argv)


def read_frames(path):
    """Every frame (step, clock, positions, radii, light, nutrient, state) and the file's info."""
    with h5py.File(path, "r") as f:
        if f.attrs.get("schema") != "benthic-trajectory":
            raise SystemExit("%s: not a benthic trajectory file" % path)
        info = {k: f.attrs[k] for k in ("run", "generation", "genome_id", "survival")}
        frames = []
        for index in range(int(f.attrs["frames"])):
            g = f["frames/%06d" % index]
            frames.append({
                "step": int(g.attrs["step"]),
                "clock": float(g.attrs["clock"]),
                "position": np.asarray(g["position"][...]).reshape(-1, 3),
                "radius": np.asarray(g["radius"][...]),
                "light": np.asarray(g["light"][...]),
                "nutrient": np.asarray(g["nutrient"][...]),
                "state": np.asarray(g["state"][...]),
            })
    if not frames:
        raise SystemExit("%s: the trajectory has no frame" % path)
    return info, frames


def choose(frames, times):
    """(time, frame) pairs: the frame nearest to each time (the earlier one on ties)."""
    clocks = np.array([f["clock"] for f in frames])
    if times is None:
        # Up to the last frame with cells: a dead organism's final frame is empty.
        living = [i for i, f in enumerate(frames) if len(f["radius"]) > 0]
        last = living[-1] if living else len(frames) - 1
        picks = np.unique(np.round(np.linspace(0, last, DEFAULT_PICTURES + 1)[1:]))
        return [(clocks[int(i)], frames[int(i)]) for i in picks]
    chosen = []
    for t in times:
        i = int(np.argmin(np.abs(clocks - t)))
        if t > clocks[-1]:
            print("time %g is after the last frame (t = %g): the last frame is drawn" %
                  (t, clocks[-1]), file=sys.stderr)
        chosen.append((t, frames[i]))
    return chosen


def bounds(frames):
    """One square-ish extent for every picture, the ground always in view."""
    lo = np.array([np.inf] * 3)
    hi = -lo
    for f in frames:
        if len(f["radius"]):
            r = f["radius"][:, None]
            lo = np.minimum(lo, (f["position"] - r).min(axis=0))
            hi = np.maximum(hi, (f["position"] + r).max(axis=0))
    if not np.all(np.isfinite(lo)):
        lo, hi = np.array([-50.0] * 3), np.array([50.0] * 3)
    lo[1], hi[1] = min(lo[1], 0.0), max(hi[1], 0.0)
    pad = 0.08 * max(hi - lo) + 5.0
    return lo - pad, hi + pad


def colour_values(frame, colour):
    if colour == "place":
        return (frame["position"][:, 1] < 0).astype(float)
    return frame[colour].astype(float)


def base_colours(frame, colour, norm_range):
    """Each cell's colour (RGB) before depth shading, and the mappable of a colour bar (or None)."""
    values = colour_values(frame, colour)
    if colour == "place":
        return np.array([to_rgb(IN_MUD) if v else to_rgb(IN_WATER) for v in values]), None
    if colour == "state":
        cmap, norm = ListedColormap(STATE_COLOURS), Normalize(-0.5, 1.5)
        return np.asarray(cmap(norm(values)))[:, :3], None
    cmap, norm = plt.get_cmap("viridis"), Normalize(*norm_range)
    return np.asarray(cmap(norm(values)))[:, :3], ScalarMappable(norm=norm, cmap=cmap)


def draw_view(ax, frame, axes, depth, colours, depth_range, edge, value_colours=None):
    """Discs of the cells projected on two axes, far to near (larger `depth` is nearer), the far
    ones paler: depth stays readable when hundreds of cells overlap."""
    d = frame["position"][:, depth]
    lo, hi = depth_range
    nearness = np.clip((d - lo) / (hi - lo), 0.0, 1.0) if hi > lo else np.ones_like(d)
    # Energy colours carry values: shade them less, so that a far cell's value stays readable.
    farthest = FARTHEST_SHADE if value_colours is None else 0.35
    shade = (farthest * (1.0 - nearness))[:, None]
    faces = colours * (1.0 - shade) + shade
    order = np.argsort(d, kind="stable")
    discs = [Circle((frame["position"][i, axes[0]], frame["position"][i, axes[1]]),
                    frame["radius"][i]) for i in order]
    collection = PatchCollection(discs, facecolors=faces[order], linewidths=0.5,
                                 edgecolors=[edge(i) for i in order])
    ax.add_collection(collection)
    return collection


def draw(frame, time, info, colour, extent, norm_range, path):
    lo, hi = extent
    fig, (side, top) = plt.subplots(1, 2, figsize=(12, 6), constrained_layout=True)
    y_below = frame["position"][:, 1] < 0

    # Side view: x to the right, y up; mud below the ground line, water above.
    side.axhspan(lo[1], 0, color=MUD, zorder=0)
    side.axhspan(0, hi[1], color=WATER, zorder=0)
    side.axhline(0, color="#6b4f2a", linewidth=1.5, zorder=1, label="ground (y = 0)")
    mappable = None
    if len(frame["radius"]):
        colours, mappable = base_colours(frame, colour, norm_range)
        draw_view(side, frame, (0, 1), 2, colours, (lo[2], hi[2]), lambda i: "#333333", mappable)
        # Top view: x to the right, z up the page, higher cells nearer; cells in the mud get a
        # brown outline.
        draw_view(top, frame, (0, 2), 1, colours, (lo[1], hi[1]),
                  lambda i: "#6b4f2a" if y_below[i] else "#333333", mappable)
    else:
        for ax in (side, top):
            ax.text(0.5, 0.5, "no cells", transform=ax.transAxes, ha="center", va="center")
    side.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), xlabel="x", ylabel="y (up)",
             title="side view (x-y), nearer cells darker")
    top.set(xlim=(lo[0], hi[0]), ylim=(lo[2], hi[2]), xlabel="x", ylabel="z",
            title="top view (x-z), higher cells darker; brown outline: in the mud")
    for ax in (side, top):
        ax.set_aspect("equal")
    side.legend(loc="upper right", fontsize="small")

    if colour == "state":
        top.legend(handles=[Patch(color=c, label=n) for c, n in zip(STATE_COLOURS, STATE_NAMES)],
                   loc="upper right", fontsize="small", title="state")
    elif colour == "place":
        top.legend(handles=[Patch(color=IN_MUD, label="in the mud"),
                            Patch(color=IN_WATER, label="in the water")],
                   loc="upper right", fontsize="small")
    elif mappable is not None:
        fig.colorbar(mappable, ax=[side, top], shrink=0.8, label=colour + " energy")
    asked = "" if time is None or time == frame["clock"] else "; asked for t = %g" % time
    cells = len(frame["radius"])
    fig.suptitle("run %s, generation %d, genome %d (stored survival %.3f)\n"
                 "t = %.3f (step %d%s), %d cell%s" %
                 (info["run"] or "-", info["generation"], info["genome_id"], info["survival"],
                  frame["clock"], frame["step"], asked, cells, "" if cells == 1 else "s"))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv):
    args = parse_args(argv)
    times = None
    if args.times:
        try:
            times = [float(t) for t in args.times.split(",") if t.strip()]
        except ValueError:
            raise SystemExit("--times: '%s' is not a comma-separated list of numbers" % args.times)
        if not times:
            raise SystemExit("--times: no time given")
    info, frames = read_frames(args.trajectory)
    chosen = choose(frames, times)
    drawn = [f for _, f in chosen]
    others = [f for path in args.extent_of for f in read_frames(path)[1]]
    extent = bounds(drawn + others)
    values = [colour_values(f, args.colour) for f in drawn if len(f["radius"])]
    top_value = max([float(v.max()) for v in values] + [0.0])
    norm_range = (0.0, top_value if top_value > 0 else 1.0)  # one scale for every picture
    os.makedirs(args.out, exist_ok=True)
    stem = os.path.splitext(os.path.basename(args.trajectory))[0]
    for time, frame in chosen:
        path = os.path.join(args.out, "%s-t%010.3f.png" % (stem, time))
        draw(frame, time if times else None, info, args.colour, extent, norm_range, path)
        print("wrote " + path)


if __name__ == "__main__":
    main(sys.argv[1:])
