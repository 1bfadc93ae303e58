"""The co-simulation loop: a coupling scheme (coupling.schemes) advances the fluid and the
participant of each solid group; the loop samples probes on their schedules and writes the
run folder (run.h5, run.xdmf, probes.csv, and coupling.csv, the exchange log)."""
from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from fluid import FluidSolver, SimulationError

from .output import CouplingLog, RunWriter, column_units
from .participants import BodyParticipant, FluidParticipant, StructureParticipant
from .progress import Progress
from .schedule import Schedule, aligned_step, reached
from .schemes import CouplingScheme, make_scheme


@dataclass
class Scene:
    """Everything a run needs: the fluid, its participants, what to measure, how long.

    participants: the structure driving each solid group of the fluid, by group number
    (coupling.participants: BodyParticipant, PrescribedMotion, FixedStructure); every
    group needs one.  coupling: the scheme, "explicit" (default) or "implicit", or a
    scheme object; coupling_options: its keyword options (e.g. tol, max_iterations for
    "implicit"); coupling_schedule: when coupling.csv gets a row (default every step;
    None: no log).  align_to_outputs: shorten the step that would pass an output time (the
    snapshot_times, and the times of time-based schedules) so that it lands on it
    (coupling.schedule.aligned_step)."""

    name: str
    solver: FluidSolver
    t_end: float
    dt: float | None
    params: dict
    probes: list = field(default_factory=list)
    probe_schedule: Schedule = field(default_factory=lambda: Schedule(steps=10))
    snapshot_schedule: Schedule | None = None
    snapshot_times: tuple[float, ...] = ()
    participants: Mapping[int, StructureParticipant] = field(default_factory=dict)
    cfl: float = 0.25
    coupling: str | CouplingScheme = "explicit"
    coupling_options: dict = field(default_factory=dict)
    coupling_schedule: Schedule | None = field(default_factory=lambda: Schedule(steps=1))
    align_to_outputs: bool = True

    def __post_init__(self) -> None:
        if not self.t_end > 0:
            raise ValueError(f"t_end: must be positive, got {self.t_end}")
        if self.dt is not None:
            limit = self.solver.opt.max_stable_dt(0.0, cfl=self.cfl)
            if not self.dt > 0:
                raise ValueError(f"dt: must be positive, got {self.dt}")
            if self.dt > limit * (1 + 1e-9):
                raise ValueError(
                    f"dt: {self.dt:.4g} s is above the stability limit {limit:.4g} s of eqs. 17-19 "
                    f"(h = {self.solver.opt.h:.4g} m, c0 = {self.solver.opt.c_max:.4g} m/s, CFL {self.cfl})"
                )
        missing = [g for g in self.participants if not 0 <= g < self.solver.n_groups]
        if missing:
            raise ValueError(f"participants: no solid group {missing} in the scene")
        present = sorted(set(int(g) for g in self.solver.solid.group.tolist() if g >= 0))
        lacking = [g for g in present if g not in self.participants]
        if lacking:
            raise ValueError(f"participants: solid group(s) {lacking} have no participant (a structure held still "
                             f"is a coupling.FixedStructure)")
        self.scheme: CouplingScheme = make_scheme(self.coupling, **self.coupling_options)
        self.scheme.check(self.participants)


@dataclass
class RunResult:
    """What a run did; ``coupling``: the scheme's name, fluid steps per time step (mean,
    max), steps that did not converge, and wall seconds in the fluid's steps, in the
    scheme's advance (fluid included) and in writing coupling.csv."""

    folder: Path
    n_steps: int
    wall_s: float
    particle_steps_per_s: float
    error: str | None
    t: float
    coupling: dict = field(default_factory=dict)


@dataclass
class BodySeries:
    """A body's series in run.h5 and probes.csv: ``{name}_x, _z`` (m), ``_theta`` (rad),
    ``_vx, _vz`` (m/s), ``_omega`` (rad/s) of its centre of mass after the last step."""

    name: str
    body: BodyParticipant

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(f"{self.name}_{f}" for f in ("x", "z", "theta", "vx", "vz", "omega"))

    @property
    def units(self) -> tuple[str, ...]:
        return ("m", "m", "rad", "m/s", "m/s", "rad/s")

    def sample(self, solver) -> tuple[float, ...]:
        s = self.body.state
        return (s.x, s.z, s.theta, s.vx, s.vz, s.omega)


def participant_labels(participants: Mapping[int, StructureParticipant]) -> dict[int, str]:
    """Column prefix of each group: its participant's name, with the group number where
    two participants share a name."""
    names = [p.name for p in participants.values()]
    return {g: (p.name if names.count(p.name) == 1 else f"{p.name}{g}") for g, p in participants.items()}


def run_scene(scene: Scene, folder: Path, progress: bool = True) -> RunResult:
    """Run ``scene`` to its t_end, writing run.h5, run.xdmf, probes.csv and coupling.csv
    into ``folder``.  A guard failure stops the run; what was written stays readable and
    the error is returned."""
    solver = scene.solver
    fluid = FluidParticipant(solver)
    scheme = scene.scheme
    scheme.initialize(fluid, scene.participants)
    labels = participant_labels(scene.participants)
    probes = list(scene.probes) + [BodySeries(labels[g], p) for g, p in scene.participants.items()
                                   if isinstance(p, BodyParticipant)]
    names = tuple(n for p in probes for n in p.names)
    doubled = sorted({n for n in names if names.count(n) > 1})
    if doubled:
        raise ValueError(f"probes: columns {doubled} appear twice (a body's series is named after its participant)")
    bar = Progress(scene.t_end, solver.n_particles, enabled=progress)
    error = None
    iterations: list[int] = []
    not_converged = 0
    coupling_wall = 0.0
    log_wall = 0.0
    t0 = time.perf_counter()
    log = None
    try:
        with RunWriter(folder, scene.params | {"coupling": getattr(scheme, "name", str(scene.coupling))},
                       names, column_units(probes)) as out:
            if scene.coupling_schedule is not None and scene.participants:
                log = CouplingLog(folder, labels, {g: p.takes_loads for g, p in scene.participants.items()})
            _sample(probes, solver, out)
            scene.probe_schedule.due(0, 0.0)  # the sample at t = 0 is the schedule's first
            if scene.snapshot_schedule is not None and scene.snapshot_schedule.due(0, 0.0):
                out.snapshot(0.0, [solver.fluid, solver.solid])
            dt = scene.dt
            extra = sorted(scene.snapshot_times)
            try:
                while solver.t < scene.t_end - 1e-12:
                    step_dt = dt if dt is not None else solver.opt.max_stable_dt(solver.u_max, scene.cfl)
                    step_dt = min(step_dt, scene.t_end - solver.t)
                    if scene.align_to_outputs:
                        step_dt = aligned_step(solver.t, step_dt, _output_times(scene, extra))
                    w0 = time.perf_counter()
                    report = scheme.advance(step_dt)
                    coupling_wall += time.perf_counter() - w0
                    iterations.append(report.iterations)
                    not_converged += not report.converged
                    if log is not None and scene.coupling_schedule.due(solver.n_steps, solver.t):
                        w0 = time.perf_counter()
                        log.row(solver.t, step_dt, report, fluid.loads(),
                                {g: p.kinematics(solver.t) for g, p in scene.participants.items()})
                        log_wall += time.perf_counter() - w0
                    if scene.probe_schedule.due(solver.n_steps, solver.t):
                        _sample(probes, solver, out)
                    snap = scene.snapshot_schedule is not None and scene.snapshot_schedule.due(solver.n_steps, solver.t)
                    while extra and reached(solver.t, extra[0]):
                        extra.pop(0)
                        snap = True
                    if snap:  # once, where a listed time falls on the schedule's
                        out.snapshot(solver.t, [solver.fluid, solver.solid])
                    bar.update(solver.n_steps, solver.t, step_dt, solver.u_max)
            except SimulationError as err:
                error = str(err)
                out.snapshot(solver.t, [solver.fluid, solver.solid])
            bar.update(solver.n_steps, solver.t, dt or 0.0, solver.u_max, force=True)
    finally:
        if log is not None:
            log.close()
        scheme.finalize()
    wall = time.perf_counter() - t0
    rate = solver.n_particles * solver.n_steps / wall if wall > 0 else 0.0
    its = np.array(iterations) if iterations else np.zeros(1)
    summary = {"scheme": getattr(scheme, "name", type(scheme).__name__),
               "iterations_mean": float(its.mean()), "iterations_max": int(its.max()),
               "steps_not_converged": int(not_converged), "fluid_wall_s": fluid.wall_s,
               "coupling_wall_s": coupling_wall, "log_wall_s": log_wall}
    return RunResult(Path(folder), solver.n_steps, wall, rate, error, solver.t, summary)


def _output_times(scene: Scene, extra: list[float]) -> tuple[float | None, ...]:
    """The next time (s) each output wants: the first listed snapshot time not yet written,
    each time-based schedule's next time (None for step schedules), and t_end."""
    schedules = (scene.probe_schedule, scene.snapshot_schedule, scene.coupling_schedule)
    return (extra[0] if extra else None, scene.t_end) + tuple(s.next_time() for s in schedules if s is not None)


def _sample(probes: list, solver: FluidSolver, out: RunWriter) -> None:
    values: tuple[float, ...] = ()
    for p in probes:
        values += p.sample(solver)
    out.series_row(solver.t, values)


def write_summary(folder: Path, summary: dict) -> None:
    """summary.json, with numpy scalars turned into plain numbers."""
    def plain(v):
        if isinstance(v, (np.floating, np.integer)):
            return v.item()
        if isinstance(v, float) and not np.isfinite(v):
            return None
        return v

    (Path(folder) / "summary.json").write_text(json.dumps({k: plain(v) for k, v in summary.items()}, indent=2) + "\n")
