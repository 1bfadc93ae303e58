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

from .params import resolve
from .registry import get_study


def run_study(name: str, values: dict[str, Any], folder: Path, progress: bool = True) -> dict:
    """Run study ``name`` with parameter ``values`` into ``folder``; returns the summary.
    Parameters are checked (ParameterError) before anything is built."""
    study = get_study(name)
    params = resolve(study.params, values)
    t0 = time.perf_counter()
    scene = study.build(params)
    setup_s = time.perf_counter() - t0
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
    if result.error:
        figures["figures_partial"] = f"computed over the {result.t:.4g} s the run reached"
    return figures


def report_folder(folder: Path) -> dict:
    """Recompute a run folder's figures and plots from its run.h5 (the scene is rebuilt from
    the saved parameters; nothing is stepped) and update summary.json."""
    folder = Path(folder)
    with h5py.File(folder / "run.h5", "r") as f:
        saved = json.loads(f.attrs["parameters"])
        t_reached = float(f["series"]["time"][-1])
    summary = json.loads((folder / "summary.json").read_text())
    study = get_study(summary["study"])
    names = {fl.name for fl in dataclasses.fields(study.params)}
    params = resolve(study.params, {k: v for k, v in saved.items() if k in names})
    scene = study.build(params)
    result = RunResult(folder, summary["n_steps"], summary["wall_s"], summary["particle_steps_per_s"],
                       summary.get("error"), t_reached)
    summary |= _figures(study, params, scene, result, folder)
    write_summary(folder, summary)
    return summary
