"""Renders the last frame of a benthic trajectory with ParaView, as a user would: the XDMF file
opened, cells drawn as sphere glyphs of their radius coloured by light, saved as a PNG. Usage:
    tests/paraview/with_xvfb.sh pvbatch trajectory_paraview_render.py /absolute/path/gen-NNNNN.xmf OUT.png
(run by trajectory_paraview_test.cpp). Debian's ParaView has no EGL or OSMesa, so rendering needs
an X server: with_xvfb.sh gives it one. Exits 1 when no picture was written."""

import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, Glyph, OpenDataFile, ResetCamera,
                             SaveScreenshot, Show)


def main(xmf, png):
    reader = OpenDataFile(xmf)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    view = GetActiveViewOrCreate("RenderView")
    view.ViewTime = times[-1]
    reader.UpdatePipeline(times[-1])
    spheres = Glyph(Input=reader, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0  # the sphere source has diameter 1: scale by the diameter
    spheres.GlyphMode = "All Points"
    display = Show(spheres, view)
    ColorBy(display, ("POINTS", "light"))
    ResetCamera(view)
    SaveScreenshot(png, view, ImageResolution=[640, 480])
    if not os.path.exists(png) or os.path.getsize(png) == 0:
        print("FAILED: no picture written to", png)
        return 1
    print(f"rendered t = {times[-1]} to {png} ({os.path.getsize(png)} bytes)")
    return 0


if __name__ == "__main__":
    os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
    status = main(os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]))
    # ParaView 5.11's teardown under Xvfb fails with "GLXBadContext" (X_GLXMakeCurrent) after the
    # picture is written, and turns the exit status into 1: leave without the teardown.
    sys.stdout.flush()
    os._exit(status)
