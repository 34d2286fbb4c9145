#!/usr/bin/python3
"""A movie of an organism's development from a benthic trajectory file (docs/hdf5-schema.md):
every frame (or --max-frames of them, evenly spaced) drawn as the side view (x-y, y up, the mud
below the ground y = 0) and the top view (x-z), on axes fixed for the whole movie, the time in
the top-left corner. Cells are discs of their dynamic radius, painted far to near and shaded by
depth (the farther, the paler) so that an organism of hundreds of cells keeps its shape; cells
in the mud (centre below y = 0) are drawn in orange, cells in the water in blue (--colour
state|light|nutrient colours them by that instead, still depth-shaded).

  organism_movie.py TRAJECTORY.h5 --out OUT.mp4|OUT.gif [--fps 12] [--max-frames 300]
                    [--colour place|state|light|nutrient] [--width 1000]

MP4 (H.264) and GIF are encoded by ffmpeg (Debian's `ffmpeg`); a GIF is written with Pillow when
ffmpeg is missing. Prints "wrote OUT" (`benthic replay --movie` reads the line).
"""
import argparse
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from draw_organism import MUD, STATE_COLOURS, WATER, bounds, read_frames  # noqa: E402

IN_MUD = "#d95f02"    # orange: a cell whose centre is below the ground (stands out on the mud)
IN_WATER = "#2166ac"  # blue: a cell in the water


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("trajectory")
    parser.add_argument("--out", required=True, help="OUT.mp4 or OUT.gif")
    parser.add_argument("--fps", type=float, default=12.0, help="frames per second (default 12)")
    parser.add_argument("--max-frames", type=int, default=300,
                        help="at most this many frames, evenly spaced (default 300)")
    parser.add_argument("--colour", choices=("place", "state", "light", "nutrient"),
                        default="place", help="place (mud or water, the default), state, or an "
                        "energy level")
    parser.add_argument("--width", type=int, default=1000, help="pixels (default 1000)")
    args = parser.parse_args(argv)
    if not args.out.endswith((".mp4", ".gif")):
        parser.error("--out must end in .mp4 or .gif")
    return args


def base_colours(frame, mode, top_value):
    n = len(frame["radius"])
    if mode == "place":
        return np.array([to_rgb(IN_MUD) if y < 0 else to_rgb(IN_WATER)
                         for y in frame["position"][:, 1]]).reshape(n, 3)
    if mode == "state":
        return np.array([to_rgb(STATE_COLOURS[int(s) % 2]) for s in frame["state"]]).reshape(n, 3)
    values = frame[mode] / (top_value if top_value > 0 else 1.0)
    return np.asarray(plt.get_cmap("viridis")(np.clip(values, 0, 1)))[:, :3].reshape(n, 3)


def draw_view(ax, frame, axes, depth, colours, depth_range):
    """Discs far to near (larger `depth` is nearer), paler with distance."""
    if not len(frame["radius"]):
        return
    d = frame["position"][:, depth]
    lo, hi = depth_range
    nearness = np.clip((d - lo) / (hi - lo), 0, 1) if hi > lo else np.ones_like(d)
    shade = 0.55 * (1 - nearness)  # 0 (near) .. 0.55 (far) of the way to white
    faces = colours * (1 - shade[:, None]) + shade[:, None]
    order = np.argsort(d, kind="stable")
    discs = [Circle((frame["position"][i, axes[0]], frame["position"][i, axes[1]]),
                    frame["radius"][i]) for i in order]
    collection = PatchCollection(discs, facecolors=faces[order], edgecolors="#333333",
                                 linewidths=0.3)
    ax.add_collection(collection)


def render(frames, info, args):
    lo, hi = bounds(frames)  # one extent for the whole movie
    top_value = 1.0
    if args.colour in ("light", "nutrient"):
        top_value = max([float(f[args.colour].max()) for f in frames if len(f["radius"])] + [1e-9])
    width_in = 10.0
    aspect = 0.5
    dpi = args.width / width_in
    fig, (side, top) = plt.subplots(1, 2, figsize=(width_in, width_in * aspect), dpi=dpi)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.1, top=0.86, wspace=0.25)
    legend = ([Patch(color=IN_MUD, label="in the mud"), Patch(color=IN_WATER, label="in the water")]
              if args.colour == "place" else
              [Patch(color=c, label=n) for c, n in zip(STATE_COLOURS, ("quiescent", "growing"))]
              if args.colour == "state" else [])
    for frame in frames:
        for ax in (side, top):
            ax.clear()
        side.axhspan(lo[1], 0, color=MUD, zorder=0)
        side.axhspan(0, hi[1], color=WATER, zorder=0)
        side.axhline(0, color="#6b4f2a", linewidth=1.2, zorder=1)
        draw_view(side, frame, (0, 1), 2, base_colours(frame, args.colour, top_value), (lo[2], hi[2]))
        # Seen from above, nearer is higher (y).
        draw_view(top, frame, (0, 2), 1, base_colours(frame, args.colour, top_value), (lo[1], hi[1]))
        side.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), xlabel="x", ylabel="y (up)")
        top.set(xlim=(lo[0], hi[0]), ylim=(lo[2], hi[2]), xlabel="x", ylabel="z")
        side.set_title("side view (x-y), nearer cells darker", fontsize=9)
        top.set_title("top view (x-z), higher cells darker", fontsize=9)
        for ax in (side, top):
            ax.set_aspect("equal")
            ax.tick_params(labelsize=8)
        if legend:
            top.legend(handles=legend, loc="upper right", fontsize=7, framealpha=0.8)
        cells = len(frame["radius"])
        fig.texts.clear()
        fig.text(0.01, 0.97, f"t = {frame['clock']:8.2f}   {cells} cell{'' if cells == 1 else 's'}",
                 ha="left", va="top", fontsize=11, family="monospace",
                 bbox=dict(facecolor="white", edgecolor="#999999", boxstyle="round,pad=0.3"))
        fig.text(0.99, 0.97, f"run {info['run'] or '-'}, generation {int(info['generation'])}, "
                 f"genome {int(info['genome_id'])}", ha="right", va="top", fontsize=8)
        fig.canvas.draw()
        image = np.asarray(fig.canvas.buffer_rgba())[:, :, :3]
        yield np.ascontiguousarray(image)
    plt.close(fig)


def encode_ffmpeg(images, first, args):
    height, width = first.shape[:2]
    command = ["ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{width}x{height}", "-r", f"{args.fps:g}", "-i", "-"]
    if args.out.endswith(".mp4"):
        command += ["-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                    "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart", args.out]
    else:
        command += ["-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse", args.out]
    process = subprocess.Popen(command, stdin=subprocess.PIPE)
    process.stdin.write(first.tobytes())
    count = 1
    for image in images:
        process.stdin.write(image.tobytes())
        count += 1
    process.stdin.close()
    if process.wait() != 0:
        sys.exit("organism_movie.py: ffmpeg failed")
    return count


def encode_pillow(images, first, args):
    from PIL import Image
    frames = [Image.fromarray(first)] + [Image.fromarray(i) for i in images]
    frames[0].save(args.out, save_all=True, append_images=frames[1:],
                   duration=int(1000 / args.fps), loop=0)
    return len(frames)


def main(argv):
    args = parse_args(argv)
    info, frames = read_frames(args.trajectory)
    living = [f for f in frames if len(f["radius"])] or frames[:1]
    if len(living) > args.max_frames:
        picks = np.unique(np.round(np.linspace(0, len(living) - 1, args.max_frames)).astype(int))
        living = [living[i] for i in picks]
    images = render(living, info, args)
    first = next(images)
    if shutil.which("ffmpeg"):
        count = encode_ffmpeg(images, first, args)
    elif args.out.endswith(".gif"):
        count = encode_pillow(images, first, args)
    else:
        sys.exit("organism_movie.py: MP4 needs ffmpeg (apt-get install ffmpeg); a .gif does not")
    print(f"organism_movie.py: {count} frames, t = {living[0]['clock']:g} .. "
          f"{living[-1]['clock']:g}, {args.fps:g} frames/s", file=sys.stderr)
    print("wrote " + args.out)


if __name__ == "__main__":
    main(sys.argv[1:])
