"""Check that ParaView shows every particle of a run folder, and take its screenshot.

    xvfb-run -a -s -noreset pvpython benchmarks/paraview_check.py RUNFOLDER [--time T] [--png FILE]

Runs under ParaView's Python (pvpython; Debian's `paraview` package), not the toolkit's.
It loads the run folder's own view.py (what `pvpython RUNFOLDER/view.py` runs), opens
run.xdmf with ParaView's default reader (OpenDataFile: Xdmf3ReaderS) and with the legacy
XDMFReader, and asserts for every snapshot: the reader's times are the snapshot times,
cells == points == the snapshot's particle count, and every array (velocity, rho, p, kind,
phase, group, ident) is there with one value per particle.  Then view.py's picture (fluid
coloured by pressure, walls grey) is saved to --png (default RUNFOLDER/paraview_check.png).
Prints one line per reader and snapshot; exits non-zero on the first mismatch.  Xvfb's
-noreset matters: pvpython lets go of the display once before it renders, and an Xvfb that
resets then refuses the next connection now and then ("bad X server connection").
"""
from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path

ARRAYS = ("velocity", "rho", "p", "kind", "phase", "group", "ident")


def load_view(folder: Path):
    """The run folder's view.py as a module."""
    spec = importlib.util.spec_from_file_location("run_view", folder / "view.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check_reader(view, folder: Path, legacy: bool) -> list[str]:
    """One line per snapshot; raises AssertionError on a mismatch."""
    from paraview import servermanager

    facts = view.run_facts(folder)
    reader = view.open_run(folder, legacy=legacy)
    name = reader.GetXMLName()
    times = list(reader.TimestepValues)
    assert len(times) == len(facts["times"]), f"{name}: {len(times)} times, run.xdmf has {len(facts['times'])}"
    lines = []
    for t, t_file, n in zip(times, facts["times"], facts["counts"]):
        assert abs(t - t_file) <= 1e-12 * max(1.0, abs(t_file)), f"{name}: time {t} for {t_file}"
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        points, cells = data.GetNumberOfPoints(), data.GetNumberOfCells()
        assert points == cells == n, f"{name} t={t}: {points} points, {cells} cells, {n} particles"
        pd = data.GetPointData()
        for a in ARRAYS:
            arr = pd.GetArray(a)
            assert arr is not None, f"{name} t={t}: no array {a}"
            assert arr.GetNumberOfTuples() == n, f"{name} t={t}: {a} has {arr.GetNumberOfTuples()} values of {n}"
        lines.append(f"{name:14s} t = {t:10.6f} s  points {points:7d}  cells {cells:7d}  arrays {len(ARRAYS)}")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(prog="pvpython benchmarks/paraview_check.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--time", type=float, help="time (s) of the screenshot; default the last snapshot")
    ap.add_argument("--png", type=Path, help="screenshot (default FOLDER/paraview_check.png)")
    args = ap.parse_args()
    folder = args.folder.resolve()
    view = load_view(folder)
    for legacy in (False, True):
        for line in check_reader(view, folder, legacy):
            print(line, flush=True)
    png = args.png or folder / "paraview_check.png"
    view.show(view.open_run(folder), folder, args.time, png)
    print(f"all snapshots complete in both readers; screenshot: {png}")


if __name__ == "__main__":
    main()  # no sys.exit: under Xvfb, pvpython's exit through SystemExit ends in a GLX error
