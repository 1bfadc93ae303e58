"""Run a study by name: resolve parameters, build, run, report, write summary.json."""
from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import h5py

from coupling import RunResult, run_scene, write_summary
from coupling.output import read_series

from .params import resolve
from .registry import get_study


def run_study(name: str, values: dict[str, Any], folder: Path, progress: bool = True) -> dict:
    """Run study ``name`` with parameter ``values`` into ``folder``; returns the summary.
    Parameters are checked (ParameterError) before anything is built."""
    study = get_study(name)
    params = resolve(study.params, values)
    if study.prepare is not None:
        params = study.prepare(params, Path(folder))
    t0 = time.perf_counter()
    scene = study.build(params)
    setup_s = time.perf_counter() - t0
    Path(folder).mkdir(parents=True, exist_ok=True)
    # a run in progress has a summary too, so that `oceansph report` can read what it wrote so far
    write_summary(Path(folder), {"study": name, "status": "running", "error": None,
                                 "n_particles": scene.solver.n_particles, "n_fluid": scene.solver.fluid.n,
                                 "dx": params.dx, "t_end": scene.t_end, "parameters": asdict(params)})
    result = run_scene(scene, folder, progress=progress)
    solver = scene.solver
    summary: dict[str, Any] = {
        "study": name,
        "status": "failed" if result.error else "completed",
        "error": result.error,
        "n_particles": solver.n_particles,
        "n_fluid": solver.fluid.n,
        "n_steps": result.n_steps,
        "t_reached": result.t,
        "wall_s": result.wall_s,
        "setup_s": setup_s,
        "particle_steps_per_s": result.particle_steps_per_s,
        "dx": params.dx,
        "dt": scene.dt if scene.dt is not None else f"eqs. 17-19, CFL {scene.cfl:g}",
        "t_end": scene.t_end,
        "coupling": result.coupling,
    }
    summary |= _figures(study, params, scene, result, Path(folder))
    summary["parameters"] = asdict(params)
    write_summary(Path(folder), summary)
    return summary


def _figures(study, params, scene, result: RunResult, folder: Path) -> dict:
    """The study's figures and plots from what the run wrote (also after a stopped run:
    then over the time it reached, and marked partial)."""
    if result.n_steps == 0:
        return {}
    try:
        figures = study.report(params, scene, result, folder)
    except Exception as err:  # a report must not hide the run's own outcome
        return {"report_error": f"{type(err).__name__}: {err}"}
    if result.error or result.t < scene.t_end - 1e-9:
        figures["figures_partial"] = f"computed over the {result.t:.4g} s the run reached (of {scene.t_end:g} s)"
    return figures


def report_folder(folder: Path) -> dict:
    """Recompute a run folder's figures and plots from its run.h5 (the scene is rebuilt from
    the saved parameters; nothing is stepped) and update summary.json.  Also for a run that is
    still going or was killed (summary status "running"): then over the time its files reach,
    the figures marked partial."""
    folder = Path(folder)
    with h5py.File(folder / "run.h5", "r", locking=False) as f:  # a live run holds the file open
        saved = json.loads(f.attrs["parameters"])
    series = read_series(folder)
    t_reached = float(series["time"][-1])
    summary = json.loads((folder / "summary.json").read_text())
    study = get_study(summary["study"])
    names = {fl.name for fl in dataclasses.fields(study.params)}
    params = resolve(study.params, {k: v for k, v in saved.items() if k in names})
    scene = study.build(params)
    result = RunResult(folder, summary.get("n_steps", int(series["time"].size)), summary.get("wall_s", 0.0),
                       summary.get("particle_steps_per_s", 0.0), summary.get("error"), t_reached)
    summary["t_reached"] = t_reached
    summary |= _figures(study, params, scene, result, folder)
    write_summary(folder, summary)
    return summary
