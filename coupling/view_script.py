"""view.py: this run folder in ParaView, the fluid coloured by pressure, walls grey, moving
solids dark grey.  oceansph copies it into every run folder (from coupling/view_script.py);
it runs under ParaView's Python, not the toolkit's.

    pvpython view.py [--time T] [--png FILE]   # a screenshot, by default view.png beside run.xdmf
    xvfb-run -a -s -noreset pvpython view.py   # the same on a machine without a display
    cd RUNFOLDER && paraview --script=view.py  # the same pipeline in ParaView's window

run.xdmf is opened with ParaView's default XDMF 3 reader (Xdmf3ReaderS, what File > Open
picks); ``open_run(folder, legacy=True)`` opens it with the legacy XDMFReader instead.
"""
from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

KIND_FLUID, KIND_WALL, KIND_MOVING, KIND_BUFFER = 0, 1, 2, 3
WALL_GREY = (0.62, 0.62, 0.62)
MOVING_GREY = (0.3, 0.3, 0.3)


def run_facts(folder: Path) -> dict:
    """From run.xdmf: the snapshot ``times`` (s), their particle ``counts``, and ``dx`` (m, the
    particle spacing; None where the run did not record it)."""
    root = ET.parse(Path(folder) / "run.xdmf").getroot()
    grids = root.findall("./Domain/Grid/Grid")
    info = {i.get("Name"): i.get("Value") for i in root.findall("./Domain/Information")}
    return {"times": [float(g.find("Time").get("Value")) for g in grids],
            "counts": [int(g.find("Topology").get("NumberOfElements")) for g in grids],
            "dx": float(info["dx"]) if "dx" in info else None}


def open_run(folder: Path, legacy: bool = False):
    """The reader of ``folder``/run.xdmf (every point array is read by default): ParaView's
    default (OpenDataFile, Xdmf3ReaderS), or the legacy XDMFReader."""
    from paraview import simple

    path = str(Path(folder) / "run.xdmf")
    reader = simple.XDMFReader(FileNames=[path]) if legacy else simple.OpenDataFile(path)
    reader.UpdatePipelineInformation()
    return reader


def _kind_range(source, lo: int, hi: int):
    from paraview import simple

    sel = simple.Threshold(Input=source, Scalars=["POINTS", "kind"])
    sel.LowerThreshold, sel.UpperThreshold = lo, hi
    return sel


def show(reader, folder: Path, time: float | None = None, png: Path | None = None, width: int | None = 1600):
    """Show the run at ``time`` (s; the last snapshot when None) in a 2D view ``width`` pixels
    wide, as tall as the tank's shape asks (width None: the view keeps its size, as ParaView's
    window has it): fluid and open-boundary buffer coloured by p (Pa) over that snapshot's
    range, walls grey, moving solids dark grey, each particle a disc of the run's spacing.
    Saves a screenshot to ``png`` where given; returns the view."""
    from paraview import simple

    facts = run_facts(folder)
    times = list(reader.TimestepValues) if reader.TimestepValues else facts["times"]
    t = times[-1] if time is None else min(times, key=lambda v: abs(v - time))
    reader.UpdatePipeline(t)
    x0, x1, z0, z1 = reader.GetDataInformation().GetBounds()[:4]
    span_x, span_z = max(x1 - x0, 1e-9), max(z1 - z0, 1e-9)
    view = simple.GetActiveViewOrCreate("RenderView")
    if width is None:
        width, height = view.ViewSize
    else:
        height = int(min(1000, max(320, 1.15 * width * span_z / span_x + 140)))
        view.ViewSize = [width, height]
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    parts = [(_kind_range(reader, KIND_FLUID, KIND_FLUID), None), (_kind_range(reader, KIND_BUFFER, KIND_BUFFER), None),
             (_kind_range(reader, KIND_WALL, KIND_WALL), WALL_GREY), (_kind_range(reader, KIND_MOVING, KIND_MOVING), MOVING_GREY)]
    lut = simple.GetColorTransferFunction("p")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    fluid_display = None
    for source, colour in parts:
        source.UpdatePipeline(t)
        if source.GetDataInformation().GetNumberOfPoints() == 0:
            continue
        display = simple.Show(source, view)
        if facts["dx"] is not None:
            display.SetRepresentationType("Point Gaussian")
            display.ShaderPreset = "Plain circle"
            display.GaussianRadius = 0.55 * facts["dx"]  # discs that just touch
        else:
            display.SetRepresentationType("Points")
            display.PointSize = 3.0
        if colour is None:
            simple.ColorBy(display, ("POINTS", "p"))
            fluid_display = fluid_display or display
        else:
            display.ColorArrayName = ["POINTS", ""]
            display.AmbientColor = display.DiffuseColor = list(colour)
    if fluid_display is not None:
        fluid_display.RescaleTransferFunctionToDataRange(False, True)
        fluid_display.SetScalarBarVisibility(view, True)
        bar = simple.GetScalarBar(lut, view)
        bar.Title, bar.ComponentTitle = "p (Pa)", ""
        bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
        bar.Orientation, bar.WindowLocation = "Horizontal", "Upper Right Corner"
    label = simple.Text(Text=f"t = {t:.3f} s")
    text = simple.Show(label, view)
    text.Color, text.WindowLocation, text.FontSize = [0.0, 0.0, 0.0], "Upper Left Corner", 14
    view.InteractionMode = "2D"
    simple.Render(view)  # the first render resets the camera: place it after
    # the tank fills the width (or the height, less a band above it for the colour bar), at the bottom
    scale = 0.52 * max(span_z + 0.16 * span_x * height / width, span_x * height / width)  # half the view's height
    centre = [0.5 * (x0 + x1), z0 + 0.92 * scale, 0.0]
    view.CameraFocalPoint, view.CameraPosition, view.CameraViewUp = centre, centre[:2] + [10.0], [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale
    simple.Render(view)
    if png is not None:
        simple.SaveScreenshot(str(png), view, ImageResolution=[width, height])
    return view


def main(argv: list[str]) -> None:
    ap = argparse.ArgumentParser(prog="pvpython view.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--time", type=float, help="snapshot time (s); default the last one")
    ap.add_argument("--png", type=Path, help="screenshot file (default view.png in the run folder)")
    ap.add_argument("--legacy", action="store_true", help="open run.xdmf with the legacy XDMFReader")
    args = ap.parse_args(argv)
    folder = Path(__file__).resolve().parent
    png = args.png or folder / "view.png"
    show(open_run(folder, legacy=args.legacy), folder, args.time, png)
    print(f"screenshot: {png}")


if __name__ == "__main__":
    if "__file__" in globals():  # pvpython view.py
        main(sys.argv[1:])  # no sys.exit: under Xvfb, pvpython's exit through SystemExit ends in a GLX error
    else:  # paraview --script=view.py runs it without __file__, in the working folder: the pipeline in the window
        show(open_run(Path.cwd()), Path.cwd(), width=None)
