"""Participants: the fluid and what drives each of its solid groups.

In the spirit of preCICE's adapter API (Bungartz et al. 2016, Comput. Fluids 141, 250;
Chourdakis et al. 2022, Open Res. Europe 2, 51), every participant has ``initialize``,
``advance(dt)``, read/write of the exchanged data, ``save_state`` / ``restore_state``
(preCICE's checkpoints) and ``finalize``.  The exchanged data are

- loads, written by the fluid and read by a structure: (Fx, Fz, My) of the fluid on a
  group, N/m and N m/m, the moment about the group's reference point (a body's centre of
  mass), counter-clockwise;
- kinematics, written by a structure and read by the fluid: ``GroupKinematics`` (centre,
  angle, their rates and accelerations) at any time of the step just advanced.

Structures: ``BodyParticipant`` (any ``bodies.BodySolver``), ``PrescribedMotion`` (the
piston), ``FixedStructure`` (loads only).  The fluid: ``FluidParticipant``.  A coupling
scheme (coupling.schemes) decides the order of the calls.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable, Mapping, Protocol, runtime_checkable

import numpy as np

from bodies import BodySolver, BodySpec, BodyState, make_solver
from fluid import FluidSolver, FluidState, GroupKinematics

Loads = tuple[float, float, float]
"""(Fx, Fz, My): N/m, N/m, N m/m."""

NO_LOADS: Loads = (0.0, 0.0, 0.0)


@runtime_checkable
class StructureParticipant(Protocol):
    """What drives one solid group of the fluid.

    ``moves``: whether the fluid must take this group's kinematics (False: the group's
    particles stay where they were built); ``takes_loads``: whether the fluid's loads
    change its motion (the coupling schemes iterate only on those).
    """

    name: str
    moves: bool
    takes_loads: bool

    def initialize(self, t0: float) -> None:
        """Start at time t0 (s)."""

    def read_loads(self, loads: Loads) -> None:
        """The load (Fx, Fz, My) to hold over the next ``advance`` (N/m, N m/m)."""

    def advance(self, dt: float) -> None:
        """Advance over [t, t + dt] (s)."""

    def kinematics(self, t: float) -> GroupKinematics:
        """The group's pose, rates and accelerations at t (s), within the step just advanced."""

    def save_state(self) -> object:
        """An opaque checkpoint."""

    def restore_state(self, checkpoint: object) -> None:
        """Return to a checkpoint of save_state."""

    def finalize(self) -> None:
        """Release what the participant holds."""


def _still(centre: tuple[float, float], theta: float) -> GroupKinematics:
    return GroupKinematics(centre=(float(centre[0]), float(centre[1])), theta=float(theta))


@dataclass
class FixedStructure:
    """A structure held still (a submerged beam, a box held at its draft): loads only.

    centre (m), theta (rad): its reference point and angle as built, reported as its
    kinematics; the fluid never moves its particles."""

    centre: tuple[float, float]
    theta: float = 0.0
    name: str = "structure"
    moves: bool = field(default=False, init=False)
    takes_loads: bool = field(default=False, init=False)

    def initialize(self, t0: float) -> None:
        """Nothing to start."""

    def read_loads(self, loads: Loads) -> None:
        """A fixed structure ignores the loads (the fluid's log keeps them)."""

    def advance(self, dt: float) -> None:
        """Nothing moves."""

    def kinematics(self, t: float) -> GroupKinematics:
        """The pose as built, at rest."""
        return _still(self.centre, self.theta)

    def save_state(self) -> None:
        return None

    def restore_state(self, checkpoint: object) -> None:
        """Stateless."""

    def finalize(self) -> None:
        """Nothing held."""


@dataclass
class PrescribedMotion:
    """A group moved along a prescribed path (a piston): ``motion(t)`` returns (position,
    velocity, acceleration) of the reference point along ``axis`` (0: x, a piston; 1: z)
    in m, m/s, m/s^2, added to ``centre`` (m)."""

    centre: tuple[float, float]
    motion: Callable[[float], tuple[float, float, float]]
    axis: int = 0
    name: str = "prescribed"
    moves: bool = field(default=True, init=False)
    takes_loads: bool = field(default=False, init=False)

    def __post_init__(self) -> None:
        if self.axis not in (0, 1):
            raise ValueError(f"axis: must be 0 (x) or 1 (z), got {self.axis}")

    def initialize(self, t0: float) -> None:
        """Nothing to start: the path is a function of time."""

    def read_loads(self, loads: Loads) -> None:
        """A prescribed motion ignores the fluid's loads."""

    def advance(self, dt: float) -> None:
        """Nothing to integrate."""

    def kinematics(self, t: float) -> GroupKinematics:
        """Pose, rates and accelerations of the group at time t (s)."""
        s, v, a = (float(q) for q in self.motion(t))
        c = [float(self.centre[0]), float(self.centre[1])]
        vel = [0.0, 0.0]
        acc = [0.0, 0.0]
        c[self.axis] += s
        vel[self.axis] = v
        acc[self.axis] = a
        return GroupKinematics(centre=(c[0], c[1]), velocity=(vel[0], vel[1]), acceleration=(acc[0], acc[1]))

    def save_state(self) -> None:
        return None

    def restore_state(self, checkpoint: object) -> None:
        """Stateless."""

    def finalize(self) -> None:
        """Nothing held."""


INTERFACE_SIZE = 9
"""Interface state of a body: (x, z, theta, vx, vz, omega, ax, az, alpha) at a step's end."""


def _state_vector(s: BodyState) -> np.ndarray:
    return np.array([s.x, s.z, s.theta, s.vx, s.vz, s.omega, s.ax, s.az, s.alpha])


def hermite(s0: BodyState, s1: BodyState, t0: float, dt: float, t: float) -> GroupKinematics:
    """Kinematics at t in [t0, t0 + dt] between the end states s0 (at t0) and s1 (at t0 + dt).

    Pose and rates from the cubic Hermite interpolant of (q, v) at both ends (the dense
    output of a one-step method: Hairer, Norsett & Wanner 1993, Solving ODEs I, 2nd ed.,
    Springer, sec. II.6, eq. 6.7), O(dt^4) in the pose and O(dt^3) in the rates; the
    accelerations linear between the ends, O(dt^2).  Exact at both ends.
    """
    tau = 1.0 if dt <= 0.0 else (t - t0) / dt
    if tau > 1.0 - 1e-9:  # t0 + dt - t0 may differ from dt in the last bit
        tau = 1.0
    elif tau < 1e-9:
        tau = 0.0
    if tau == 1.0:
        q, v, a = s1.position, s1.velocity, s1.acceleration
    elif tau == 0.0:
        q, v, a = s0.position, s0.velocity, s0.acceleration
    else:
        t2, t3 = tau * tau, tau * tau * tau
        h00, h10, h01, h11 = 2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + tau, -2 * t3 + 3 * t2, t3 - t2
        d00, d10, d01, d11 = 6 * t2 - 6 * tau, 3 * t2 - 4 * tau + 1, -6 * t2 + 6 * tau, 3 * t2 - 2 * tau
        q0, v0, a0 = s0.position, s0.velocity, s0.acceleration
        q1, v1, a1 = s1.position, s1.velocity, s1.acceleration
        q = tuple(h00 * q0[i] + h10 * dt * v0[i] + h01 * q1[i] + h11 * dt * v1[i] for i in range(3))
        v = tuple((d00 * q0[i] + d01 * q1[i]) / dt + d10 * v0[i] + d11 * v1[i] for i in range(3))
        a = tuple((1.0 - tau) * a0[i] + tau * a1[i] for i in range(3))
    return GroupKinematics(centre=(q[0], q[1]), theta=q[2], velocity=(v[0], v[1]), omega=v[2],
                           acceleration=(a[0], a[1]), alpha=a[2])


class BodyParticipant:
    """A floating body: any ``bodies.BodySolver`` (rigid, pymunk, fmu, a user class)
    driven by the fluid's load on its group.

    The group's reference point in the fluid must be the body's centre of mass (the
    moments the fluid reports are about it) and its initial angle the body's; the
    coupling layer checks both before a run.  ``read_loads`` sets the load the solver
    holds constant over the next ``advance``; ``kinematics(t)`` interpolates between the
    states at the ends of the step just advanced (``hermite``).  ``length`` (m) scales
    the angle in the implicit scheme's residual (default: the radius of gyration
    sqrt(I/m) of the solver's spec, else 1 m).
    """

    moves = True
    takes_loads = True

    def __init__(self, solver: BodySolver, name: str = "body", length: float | None = None) -> None:
        if not isinstance(solver, BodySolver):
            raise ValueError(f"solver: {type(solver).__name__} does not meet the bodies.BodySolver protocol")
        self.solver = solver
        self.name = name
        spec = getattr(solver, "spec", None)
        if length is None:
            length = math.sqrt(spec.inertia / spec.mass) if isinstance(spec, BodySpec) else 1.0
        if not (length > 0 and math.isfinite(length)):
            raise ValueError(f"length: must be positive (m), got {length}")
        self.length = float(length)
        self._load: Loads = NO_LOADS
        self._start = solver.state
        self._end = solver.state
        self._t0 = 0.0
        self._dt = 0.0

    @classmethod
    def from_spec(cls, solver: str, spec: BodySpec, name: str = "body", **options: object) -> "BodyParticipant":
        """A participant around ``bodies.make_solver(solver, spec, **options)``."""
        return cls(make_solver(solver, spec, **options), name=name)

    @property
    def can_save_state(self) -> bool:
        """Whether the solver can checkpoint (an FMU needs canGetAndSetFMUstate)."""
        return bool(getattr(self.solver, "can_rollback", True))

    @property
    def state(self) -> BodyState:
        """The body's state at the end of the last step."""
        return self.solver.state

    @property
    def load(self) -> Loads:
        """The load held over the last step (N/m, N/m, N m/m)."""
        return self._load

    @property
    def centre(self) -> tuple[float, float]:
        s = self.solver.state
        return (s.x, s.z)

    @property
    def theta(self) -> float:
        return self.solver.state.theta

    def initialize(self, t0: float) -> None:
        """Start at t0 (s) from the solver's current state."""
        self._t0, self._dt = float(t0), 0.0
        self._start = self._end = self.solver.state

    def read_loads(self, loads: Loads) -> None:
        """The load (Fx, Fz, My about the centre of mass) to hold over the next step."""
        fx, fz, my = loads
        self._load = (float(fx), float(fz), float(my))

    def advance(self, dt: float) -> None:
        """One step of the body solver over dt (s) under the load read last."""
        start = self.solver.state
        self.solver.advance(dt, self._load[:2], self._load[2])
        self._t0 = self._t0 + self._dt
        self._start, self._end, self._dt = start, self.solver.state, float(dt)

    def kinematics(self, t: float) -> GroupKinematics:
        """Pose, rates and accelerations at t (s) within the step just advanced."""
        return hermite(self._start, self._end, self._t0, self._dt, t)

    def interface_state(self) -> np.ndarray:
        """(x, z, theta, vx, vz, omega, ax, az, alpha) the fluid sees at the step's end (a copy)."""
        return _state_vector(self._end)

    def set_interface_state(self, values: np.ndarray) -> None:
        """Let the fluid see ``values`` (as interface_state) at the step's end: the implicit
        scheme's relaxed iterate.  The solver's own state is untouched."""
        v = [float(x) for x in values]
        self._end = BodyState(*v, t=self._end.t)

    def save_state(self) -> tuple:
        """A checkpoint: the solver's own and the participant's step window."""
        return (self.solver.save_state(), self._start, self._end, self._t0, self._dt, self._load)

    def restore_state(self, checkpoint: object) -> None:
        """Return to a checkpoint of save_state."""
        solver_cp, self._start, self._end, self._t0, self._dt, self._load = checkpoint  # type: ignore[misc]
        self.solver.restore_state(solver_cp)

    def finalize(self) -> None:
        """Close the solver where it holds resources (an FMU)."""
        close = getattr(self.solver, "close", None)
        if callable(close):
            close()


class FluidSide(Protocol):
    """The fluid participant as the coupling schemes see it (FluidParticipant, or a stand-in
    that computes loads from the kinematics, for tests)."""

    @property
    def t(self) -> float:
        """Simulated time (s)."""

    def initialize(self, structures: Mapping[int, StructureParticipant]) -> None:
        """Take the structures whose kinematics drive the groups."""

    def advance(self, dt: float) -> None:
        """One step over dt (s), reading the moving structures' kinematics at t + dt/2, t + dt."""

    def loads(self) -> dict[int, Loads]:
        """Loads on every group after the last step (copies)."""

    def save_state(self, into: object | None = None) -> object:
        """A checkpoint (reusing ``into``'s buffers where given)."""

    def restore_state(self, checkpoint: object) -> None:
        """Return to a checkpoint."""

    def finalize(self) -> None:
        """Release what it holds."""


class FluidParticipant:
    """The SPH fluid (``FluidSolver``) as a participant: reads the moving structures'
    kinematics during its step (at t + dt/2 and t + dt, the times the velocity-Verlet
    step places the solids, eqs. 12-16) and writes the loads on every group."""

    def __init__(self, solver: FluidSolver) -> None:
        self.solver = solver
        self._movers: dict[int, StructureParticipant] = {}
        self.wall_s = 0.0  # wall time spent in the fluid's steps (s)

    @property
    def t(self) -> float:
        return self.solver.t

    def initialize(self, structures: Mapping[int, StructureParticipant]) -> None:
        """Check every group has a structure whose reference point and angle match the
        group's, and keep the moving ones."""
        solver = self.solver
        missing = [g for g in range(solver.n_groups) if g in set(solver.solid.group.tolist()) and g not in structures]
        if missing:
            raise ValueError(f"participants: solid group(s) {missing} have no participant (a structure held "
                             f"still is a FixedStructure)")
        unknown = [g for g in structures if not 0 <= g < solver.n_groups]
        if unknown:
            raise ValueError(f"participants: no solid group {unknown} in the scene")
        for g, part in structures.items():
            if isinstance(part, BodyParticipant):
                c, th = part.centre, part.theta
                cg, thg = solver.group_centres[g], solver.group_angles0[g]
                if not (np.allclose(c, cg, rtol=0, atol=1e-9) and abs(th - thg) <= 1e-12):
                    raise ValueError(
                        f"participants[{g}] ({part.name}): the group's reference point ({cg[0]:.6g}, {cg[1]:.6g}) m "
                        f"and angle {thg:.6g} rad must be the body's centre of mass ({c[0]:.6g}, {c[1]:.6g}) m and "
                        f"angle {th:.6g} rad (FluidSolver group_centres / group_angles)")
        self._movers = {g: p for g, p in structures.items() if p.moves}

    def _motion(self, t: float) -> dict[int, GroupKinematics]:
        return {g: p.kinematics(t) for g, p in self._movers.items()}

    def advance(self, dt: float) -> None:
        """One fluid step over dt (s)."""
        w0 = time.perf_counter()
        self.solver.step(dt, self._motion if self._movers else None)
        self.wall_s += time.perf_counter() - w0

    def loads(self) -> dict[int, Loads]:
        """(Fx, Fz, My) on every group after the last step (fresh tuples)."""
        return {g: self.solver.group_loads(g) for g in range(self.solver.n_groups)}

    def save_state(self, into: FluidState | None = None) -> FluidState:
        """A checkpoint of the fluid (fluid.state), into ``into``'s buffers where given."""
        return self.solver.save_state(into)

    def restore_state(self, checkpoint: object) -> None:
        """Return to a checkpoint: the step after it is repeated to the last bit."""
        self.solver.restore_state(checkpoint)  # type: ignore[arg-type]

    def finalize(self) -> None:
        """Nothing held beyond the solver's arrays."""


# The old name of the structure protocol.
Participant = StructureParticipant
