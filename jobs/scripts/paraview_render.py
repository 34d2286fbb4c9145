"""Pictures of a benthic trajectory rendered by ParaView: a pvbatch script for users.

  pvbatch jobs/scripts/paraview_render.py TRAJECTORY.xmf --out DIR [--frames last|all|N]
          [--array state|light|nutrient|radius] [--resolution 1280x720]

TRAJECTORY.xmf is the XDMF file beside a trajectory (DIR/trajectories/<run>/gen-NNNNN.xmf,
`benthic replay --out OUT.h5` or `benthic simulate --record OUT.h5`; docs/hdf5-schema.md). Each
chosen frame is drawn as spheres of the cells' dynamic radius, coloured by --array (default state)
on one colour
scale for the whole trajectory, above a brown ground plane at y = 0, from one camera that keeps
every frame's organism in view, with the time in the top-left corner, and written as
DIR/frame-NNNNN.png (--frames: the last frame, the default; all; or N evenly spaced). A movie of
them: `ffmpeg -framerate 12 -i DIR/frame-%05d.png -pix_fmt yuv420p movie.mp4` (or `benthic
replay RUN.h5 --out OUT.h5 --movie OUT.mp4`, which draws with matplotlib, no ParaView needed).

Debian's ParaView renders through X only (no EGL, no OSMesa): on a machine without a display,
run it under a virtual one, `xvfb-run -a pvbatch jobs/scripts/paraview_render.py ...` (packages xvfb,
xauth), or tests/paraview/with_xvfb.sh pvbatch ... Opening the .xmf in the ParaView GUI works as
well: File > Open, Apply, then a Glyph filter (Sphere, scale array radius, factor 2).
"""
import argparse
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, Glyph, OpenDataFile, Plane, Render, SaveScreenshot, Show,
                             Text)


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("xmf")
    parser.add_argument("--out", required=True)
    parser.add_argument("--frames", default="last", help="last (default), all, or a number N")
    parser.add_argument("--array", default="state",
                        choices=("light", "nutrient", "state", "radius"))
    parser.add_argument("--resolution", default="1280x720")
    return parser.parse_args(argv)


def chosen_times(times, frames):
    if frames == "last" or not times:
        return times[-1:] if times else [0.0]
    if frames == "all":
        return times
    n = max(1, int(frames))
    if n >= len(times):
        return times
    return [times[round(i * (len(times) - 1) / (n - 1))] for i in range(n)] if n > 1 else times[-1:]


def main(args):
    reader = OpenDataFile(os.path.abspath(args.xmf))
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    picks = chosen_times(times, args.frames)
    # One colour range and one box for the whole trajectory.
    low, high = float("inf"), float("-inf")
    box = [float("inf"), float("-inf")] * 3
    for t in times or [0.0]:
        reader.UpdatePipeline(t)
        data = reader.GetPointDataInformation().GetArray(args.array)
        if data is not None:
            a, b = data.GetRange()
            low, high = min(low, a), max(high, b)
        bounds = reader.GetDataInformation().GetBounds()
        for k in range(3):
            box[2 * k] = min(box[2 * k], bounds[2 * k])
            box[2 * k + 1] = max(box[2 * k + 1], bounds[2 * k + 1])
    if low > high:
        low, high = 0.0, 1.0
    size = max(box[1] - box[0], box[3] - box[2], box[5] - box[4], 100.0)
    centre = [(box[0] + box[1]) / 2, (box[2] + box[3]) / 2, (box[4] + box[5]) / 2]

    view = GetActiveViewOrCreate("RenderView")
    width, height = (int(v) for v in args.resolution.split("x"))
    view.ViewSize = [width, height]
    view.Background = [0.86, 0.93, 0.97]  # the water
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    spheres = Glyph(Input=reader, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0  # the sphere source has diameter 1
    spheres.GlyphMode = "All Points"
    display = Show(spheres, view)
    display.SetScalarBarVisibility(view, False)  # the default colouring's bar
    ColorBy(display, ("POINTS", args.array))
    lut = GetColorTransferFunction(args.array)
    lut.RescaleTransferFunction(low, high if high > low else low + 1)
    lut.AutomaticRescaleRangeMode = "Never"
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = args.array
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    half = 0.75 * size
    ground = Plane(Origin=[centre[0] - half, 0, centre[2] - half],
                   Point1=[centre[0] + half, 0, centre[2] - half],
                   Point2=[centre[0] - half, 0, centre[2] + half])
    ground_display = Show(ground, view)
    ground_display.DiffuseColor = [0.78, 0.71, 0.55]  # the mud's surface
    ground_display.Opacity = 0.6
    label = Text()
    label_display = Show(label, view)
    label_display.WindowLocation = "Upper Left Corner"
    label_display.FontSize = 14
    label_display.Color = [0, 0, 0]
    # A fixed camera, looking along -z at the organism's box, slightly from above (set after a
    # first render: paraview.simple resets the camera on a view's first Render).
    Render(view)
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.5 * size, centre[1] + 0.7 * size, centre[2] + 2.0 * size]
    view.CameraViewUp = [0, 1, 0]
    os.makedirs(args.out, exist_ok=True)
    written = 0
    for index, t in enumerate(picks):
        view.ViewTime = t
        label.Text = f"t = {t:.2f}"
        Render(view)
        path = os.path.join(os.path.abspath(args.out), f"frame-{index:05d}.png")
        SaveScreenshot(path, view, ImageResolution=[width, height])
        if os.path.exists(path) and os.path.getsize(path) > 0:
            written += 1
            print("wrote " + path)
    return 0 if written == len(picks) else 1


if __name__ == "__main__":
    os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
    status = main(parse_args(sys.argv[1:]))
    # ParaView 5.11's teardown under Xvfb fails with "GLXBadContext" after the pictures are
    # written and turns the exit status into 1: leave without the teardown.
    sys.stdout.flush()
    os._exit(status)
