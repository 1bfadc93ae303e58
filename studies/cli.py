"""``oceansph``: list the studies, run one (and resume, report, animate it), sweep one on Dask, export a body model as an FMU."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .cost import MAX_PARTICLES, MAX_WALL_HOURS
from .params import ParameterError, check_scene_types, parse_overrides, read_toml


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
    run.add_argument("--overwrite", action="store_true",
                     help="clear the run folder first when it holds an earlier run (without it such a folder "
                          "is refused, so that no run is lost or mixed with another)")
    run.add_argument("--force", action="store_true",
                     help=f"run even when the cost estimate is beyond {MAX_WALL_HOURS:g} h or "
                          f"{MAX_PARTICLES:,} particles on this machine")
    run.add_argument("--checkpoint-every", type=float, metavar="T",
                     help="write the whole state every T s of simulated time (and when stopped by a signal), "
                          "so that `oceansph resume FOLDER` can go on")
    run.add_argument("--dry-run", action="store_true",
                     help="check the parameters and print the cost estimate; build and run nothing")
    res = sub.add_parser("resume", help="go on with a stopped or killed run from its checkpoint",
                         description="Go on with the run in FOLDER from its last checkpoint (a run started with "
                                     "--checkpoint-every): the result equals the uninterrupted run's to the last bit. "
                                     "SIGINT / SIGTERM stop a run after its current step with status 'interrupted' "
                                     "(exit 130 / 143).")
    res.add_argument("folder", type=Path)
    res.add_argument("--checkpoint-every", type=float, metavar="T", help="checkpoint interval (default: the run's)")
    res.add_argument("--quiet", action="store_true", help="no progress line")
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
    from . import sweep

    sweep.add_arguments(sub.add_parser("sweep", help="run a study over a grid of parameters on Dask", description=(
        "Run every combination of the --grid values (or a sweep file's [grid]) as one run folder each under "
        "--out, on a Dask LocalCluster or the cluster at --scheduler; every point is checked before anything "
        "runs; rerunning the same command skips the completed points. Writes OUT/sweep.csv (a row per point) "
        "and, with --plot-y, OUT/sweep.png.")))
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


def _scene_values(study: str) -> tuple[str, dict]:
    """(study name, parameters) of a study name or a scene file's path."""
    if study.endswith(".toml") or "/" in study or Path(study).exists():
        return read_toml(Path(study))
    return study, {}


def _run(args: argparse.Namespace) -> int:
    from .registry import get_study
    from .runner import exit_status, prepare, run_study

    name, values = _scene_values(args.study)
    try:
        study = get_study(name)
    except KeyError as err:
        raise ParameterError(err.args[0]) from None
    check_scene_types(study.params, values)
    if args.quick:
        values |= study.quick
    overrides = parse_overrides(args.overrides)
    for flag, key in ((args.dx, "dx"), (args.t_end, "t_end")):
        if flag is None:
            continue
        if key in overrides and _differs(overrides[key], flag):
            raise ParameterError(f"{key}: --{key.replace('_', '-')} {flag:g} and --set {key}={overrides[key]} disagree")
        values[key] = flag
    values |= overrides
    if args.dry_run:
        ready = prepare(name, values, force=args.force)
        for w in ready.warnings:
            print(f"warning: {w}", file=sys.stderr)
        print(ready.plan.describe().replace("cost:", "cost (estimated before the build):"))
        return 0
    folder = args.out or Path("runs") / name
    summary = run_study(name, values, folder, progress=not args.quiet, overwrite=args.overwrite, force=args.force,
                        checkpoint_every=args.checkpoint_every, announce=_say)
    return _finish(summary, folder)


def _differs(text: str, value: float) -> bool:
    try:
        return float(text) != value
    except ValueError:
        return True


def _say(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def _finish(summary: dict, folder: Path) -> int:
    from .runner import exit_status

    keys = [k for k in summary if k not in ("parameters",)]
    print(json.dumps({k: summary[k] for k in keys}, indent=2))
    print(f"run folder: {folder}")
    if summary["status"] == "interrupted":
        print(f"interrupted: {summary['error']}; summary.json and run.h5 hold the run so far"
              + (f"; `oceansph resume {folder}` goes on" if summary.get("checkpoint_every") else ""), file=sys.stderr)
    elif summary["status"] != "completed":
        print(f"error: {summary['error']}", file=sys.stderr)
    return exit_status(summary)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "list":
            return _list(args.params)
        if args.command == "run":
            return _run(args)
        if args.command == "resume":
            from .runner import resume_study

            return _finish(resume_study(args.folder, progress=not args.quiet, checkpoint_every=args.checkpoint_every,
                                        announce=_say), args.folder)
        if args.command == "report":
            from .runner import report_folder

            summary = report_folder(args.folder)
            print(json.dumps({k: v for k, v in summary.items() if k != "parameters"}, indent=2))
            return 0
        if args.command == "sweep":
            from .sweep import cli as sweep_cli

            return sweep_cli(args)
        if args.command == "animate":
            from .animate import animate

            print(animate(args.folder, args.field, args.out, args.fps, args.time, args.zmax, progress=not args.quiet))
            return 0
        from bodies import export_cli

        return export_cli.run(args)
    except ParameterError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
