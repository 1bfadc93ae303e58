"""``oceansph``: list the studies, run one, export a body model as an FMU."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .params import ParameterError, parse_overrides, read_toml


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="oceansph", description="2D SPH toolkit for wave-structure interaction.")
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="list the studies", description="List the studies that `oceansph run` knows.")
    run = sub.add_parser("run", help="run a study", description=(
        "Run a study by name or from a TOML scene file (with study = \"NAME\"). Writes run.h5 + run.xdmf "
        "(ParaView), probes.csv, summary.json and PNG plots into the run folder."))
    run.add_argument("study", help="study name (see `oceansph list`) or path to a .toml scene file")
    run.add_argument("--dx", type=float, help="particle spacing (m)")
    run.add_argument("--t-end", type=float, help="simulated time (s)")
    run.add_argument("--out", type=Path, help="run folder (default runs/STUDY)")
    run.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                     help="set any study parameter (repeatable); `oceansph list --params` shows them")
    run.add_argument("--quick", action="store_true", help="the study's quick settings (coarse, short)")
    run.add_argument("--quiet", action="store_true", help="no progress line")
    rep = sub.add_parser("report", help="recompute a run folder's figures and plots",
                         description="Recompute summary.json figures and PNG plots of a run folder from its run.h5.")
    rep.add_argument("folder", type=Path)
    ani = sub.add_parser("animate", help="a run folder's snapshots as a movie (or one frame as a PNG)",
                         description=(
        "Draw a run folder's snapshots with matplotlib: walls grey, moving solids dark grey with each solid "
        "group outlined, the fluid coloured by FIELD on a scale fixed over all frames (1st-99th percentile), "
        "the time on each frame. An .mp4 needs ffmpeg on PATH (else a .gif is written); a .png is the one "
        "snapshot nearest --time."))
    ani.add_argument("folder", type=Path, help="run folder (holds run.h5)")
    ani.add_argument("--field", default="p", choices=("p", "rho", "speed", "kind", "phase"),
                     help="what colours the fluid: p (Pa), rho (kg/m^3), speed |u| (m/s), kind, phase (default p)")
    ani.add_argument("--out", type=Path, help="FILE.mp4, FILE.gif or FILE.png (default FOLDER/movie_FIELD.mp4, "
                                              ".gif without ffmpeg)")
    ani.add_argument("--fps", type=float, default=10.0, help="frames per second (default 10)")
    ani.add_argument("--time", type=float, help="with --out FILE.png: the snapshot nearest this time (s; default the last)")
    ani.add_argument("--zmax", type=float, help="top of the view (m; default a little above the highest fluid)")
    ani.add_argument("--quiet", action="store_true", help="no progress line")
    lst = sub.choices["list"]
    lst.add_argument("--params", action="store_true", help="show each study's parameters and defaults")
    exp = sub.add_parser("export-fmu", help="export a rigid-body model as an FMI 2.0 co-simulation FMU",
                         description="Write the body model with its parameters as an FMI 2.0 co-simulation FMU.")
    from bodies import export_cli

    export_cli.add_arguments(exp)
    return ap


def _list(show_params: bool) -> int:
    import dataclasses

    from .registry import all_studies

    for name, study in all_studies().items():
        print(f"{name:18s} {study.description}")
        if show_params:
            for f in dataclasses.fields(study.params):
                print(f"    {f.name} = {f.default!r}")
    return 0


def _run(args: argparse.Namespace) -> int:
    from .registry import get_study
    from .runner import run_study

    values: dict = {}
    name = args.study
    if name.endswith(".toml"):
        name, values = read_toml(Path(name))
    try:
        study = get_study(name)
    except KeyError as err:
        print(f"error: {err.args[0]}", file=sys.stderr)
        return 2
    if args.quick:
        values |= study.quick
    if args.dx is not None:
        values["dx"] = args.dx
    if args.t_end is not None:
        values["t_end"] = args.t_end
    values |= parse_overrides(args.overrides)
    folder = args.out or Path("runs") / name
    summary = run_study(name, values, folder, progress=not args.quiet)
    keys = [k for k in summary if k not in ("parameters",)]
    print(json.dumps({k: summary[k] for k in keys}, indent=2))
    print(f"run folder: {folder}")
    if summary["status"] != "completed":
        print(f"error: {summary['error']}", file=sys.stderr)
        return 1
    return 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "list":
            return _list(args.params)
        if args.command == "run":
            return _run(args)
        if args.command == "report":
            from .runner import report_folder

            summary = report_folder(args.folder)
            print(json.dumps({k: v for k, v in summary.items() if k != "parameters"}, indent=2))
            return 0
        if args.command == "animate":
            from .animate import animate

            print(animate(args.folder, args.field, args.out, args.fps, args.time, args.zmax, progress=not args.quiet))
            return 0
        from bodies import export_cli

        return export_cli.run(args)
    except ParameterError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
