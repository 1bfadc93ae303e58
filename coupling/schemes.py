"""Coupling schemes: the order in which the fluid and the structures advance and exchange
data over one time step, as objects chosen by name ("explicit" | "implicit"), the way
preCICE makes schemes configuration rather than loop code.

Notation: F^n are the fluid's loads on a group after the fluid step that ended at t^n
(computed with the body at its pose of t^n), dt_n = t^{n+1} - t^n.  Every body solver
holds the load it is given constant over its step (bodies.BodySolver).

explicit (serial-staggered, one fluid step and one body step per time step)
    1. each body advances over [t^n, t^{n+1}] under the load extrapolated to mid-step,
           F^{n+1/2} ~ F^n + dt_n / (2 dt_{n-1}) (F^n - F^{n-1})
       (1.5 F^n - 0.5 F^{n-1} at constant dt; F^0 on the first step);
    2. the fluid advances over the same step, reading each body's kinematics at
       t^n + dt/2 (cubic Hermite between the body's end states, see
       participants.hermite) and at t^{n+1} (the body's new state);
    3. the fluid's loads F^{n+1} are read for the next step.
    Why the step stays second order where the body solver is: Stormer-Verlet with a load
    f held constant over the step gives v^{n+1} = v^n + dt/(2m) (G(q^n) + G(q^{n+1})) +
    dt f / m (G the body's own forces), against the exact v^n + dt/(2m)(G^n + G^{n+1})
    + dt f(t^{n+1/2}) / m + O(dt^3); so the local error is O(dt^3), and the global error
    O(dt^2), exactly when f = f(t^{n+1/2}) + O(dt^2), which the linear extrapolation is
    (the position's local error is O(dt^3) for any f = f(t^n) + O(dt)).  Holding F^n
    instead (``extrapolate=False``) leaves a local error dt^2 f'/(2m) in the velocity:
    first order.  tests/test_coupling_schemes.py measures both slopes.  The explicit
    scheme is conditionally stable: a body lighter than the fluid it accelerates
    (added mass) makes it diverge (Causin, Gerbeau & Nobile 2005, CMAME 194, 4506);
    there the implicit scheme is needed.

implicit (fixed-point iterations per step, Aitken dynamic relaxation)
    The unknown is each body's interface state at t^{n+1}, d = (x, z, theta, vx, vz,
    omega, ax, az, alpha).  Both participants are checkpointed at t^n.  Predictor d_0:
    the explicit step's body state.  Iteration k: the fluid, restored to t^n, steps with
    the kinematics of d_k (Hermite from the state at t^n); each body, restored to t^n,
    steps under the trapezoidal load (F^n + F_k^{n+1}) / 2 (= F^{n+1/2} + O(dt^2): second
    order as above) and gives d~_{k+1}; residual r_{k+1} = d~_{k+1} - d_k; relaxed
    update d_{k+1} = d_k + w_{k+1} r_{k+1} with Aitken's factor
        w_{k+1} = -w_k r_k . (r_{k+1} - r_k) / |r_{k+1} - r_k|^2
    (Kuettler & Wall 2008, Comput. Mech. 43, 61, eq. 44); the first factor of a step is
    sign(w) min(w0, |w|) of the last one (as preCICE's Aitken acceleration does).
    Residual: the vector is taken in velocity units, positions / dt, angles times the
    body's length L / dt, rates (times L), accelerations times dt (times L), and
        residual = |r_{k+1}| / |d~_{k+1} - d^n|
    (the iteration's change against the step's change).  Converged at residual <= tol
    (default 1e-6) or |r_{k+1}| <= atol (default 1e-10 m/s); at most max_iterations
    fluid steps per time step (default 30; a step that does not converge is logged
    with converged = 0 and the run goes on, as preCICE does).  The body keeps the state
    its own solver computed (d~), which differs from the fluid's d_k by the residual.
    Every body must save and restore its state (an FMU needs canGetAndSetFMUstate).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Protocol

import numpy as np

from .participants import INTERFACE_SIZE, BodyParticipant, FluidSide, Loads, StructureParticipant


@dataclass
class StepReport:
    """What one coupled step did: fluid steps taken (iterations), the final residual
    (0 for the explicit scheme), whether it converged, and the load each load-taking
    structure held over the step (N/m, N/m, N m/m)."""

    iterations: int
    residual: float
    converged: bool
    applied: dict[int, Loads] = field(default_factory=dict)


class CouplingScheme(Protocol):
    """A coupling scheme: ``initialize`` once, then ``advance(dt)`` per time step."""

    name: str

    def check(self, structures: Mapping[int, StructureParticipant]) -> None:
        """ValueError naming what in ``structures`` this scheme cannot drive."""

    def initialize(self, fluid: FluidSide, structures: Mapping[int, StructureParticipant]) -> None:
        """Start every participant; read the fluid's initial loads."""

    def advance(self, dt: float) -> StepReport:
        """One coupled time step of dt (s)."""

    def finalize(self) -> None:
        """Finalize every participant."""


class _Staggered:
    """What both schemes share: the participants, the load history F^n, F^{n-1}."""

    name = "base"

    def __init__(self, extrapolate: bool = True) -> None:
        self.extrapolate = bool(extrapolate)
        self.fluid: FluidSide | None = None
        self.structures: dict[int, StructureParticipant] = {}
        self.bodies: dict[int, StructureParticipant] = {}
        self._loads: dict[int, Loads] = {}
        self._previous: dict[int, Loads] | None = None
        self._dt_previous = 0.0

    def check(self, structures: Mapping[int, StructureParticipant]) -> None:
        for g, p in structures.items():
            if not isinstance(p, StructureParticipant):
                raise ValueError(f"participants[{g}]: {type(p).__name__} is not a coupling participant "
                                 f"(initialize, read_loads, advance, kinematics, save_state, restore_state, finalize)")

    def initialize(self, fluid: FluidSide, structures: Mapping[int, StructureParticipant]) -> None:
        self.check(structures)
        self.fluid = fluid
        self.structures = dict(structures)
        self.bodies = {g: p for g, p in self.structures.items() if p.takes_loads}
        for p in self.structures.values():
            p.initialize(fluid.t)
        fluid.initialize(self.structures)
        self._loads = fluid.loads()
        self._previous = None

    def predicted(self, g: int, dt: float) -> Loads:
        """The load to hold over [t^n, t^n + dt]: F^{n+1/2} extrapolated (see the module)."""
        f = self._loads[g]
        if not self.extrapolate or self._previous is None or not self._dt_previous > 0:
            return f
        c = 0.5 * dt / self._dt_previous
        p = self._previous[g]
        return (f[0] + c * (f[0] - p[0]), f[1] + c * (f[1] - p[1]), f[2] + c * (f[2] - p[2]))

    def _shift(self, new: dict[int, Loads], dt: float) -> None:
        self._previous, self._loads, self._dt_previous = self._loads, new, dt

    def loads(self) -> dict[int, Loads]:
        """The fluid's loads after the last step."""
        return dict(self._loads)

    def history(self) -> dict:
        """What the scheme carries from one step to the next (the load history), for a checkpoint."""
        return {"loads": dict(self._loads), "previous": None if self._previous is None else dict(self._previous),
                "dt_previous": self._dt_previous}

    def restore_history(self, history: dict) -> None:
        """Return to a ``history()`` (after ``initialize``)."""
        self._loads, self._previous, self._dt_previous = history["loads"], history["previous"], history["dt_previous"]

    def finalize(self) -> None:
        for p in self.structures.values():
            p.finalize()
        if self.fluid is not None:
            self.fluid.finalize()


class ExplicitScheme(_Staggered):
    """Serial-staggered explicit coupling (see the module): bodies first under the load
    extrapolated to mid-step (``extrapolate=False``: under F^n, first order), then the fluid."""

    name = "explicit"

    def advance(self, dt: float) -> StepReport:
        applied = {g: self.predicted(g, dt) for g in self.bodies}
        for g, f in applied.items():
            self.bodies[g].read_loads(f)
        for p in self.structures.values():
            p.advance(dt)
        self.fluid.advance(dt)  # type: ignore[union-attr]
        self._shift(self.fluid.loads(), dt)  # type: ignore[union-attr]
        return StepReport(1, 0.0, True, applied)


class ImplicitScheme(_Staggered):
    """Fixed-point iterations with Aitken dynamic relaxation (see the module).

    tol: relative residual (dimensionless); atol: absolute residual (m/s);
    max_iterations: fluid steps per time step at most; omega0: the first relaxation
    factor, and the bound on each step's first one (0 < omega0 <= 1)."""

    name = "implicit"

    def __init__(self, tol: float = 1e-6, atol: float = 1e-10, max_iterations: int = 30, omega0: float = 0.5,
                 extrapolate: bool = True) -> None:
        super().__init__(extrapolate)
        if not (tol > 0 and math.isfinite(tol)):
            raise ValueError(f"tol: must be positive, got {tol}")
        if not (atol >= 0 and math.isfinite(atol)):
            raise ValueError(f"atol: must be >= 0 (m/s), got {atol}")
        if not (isinstance(max_iterations, int) and max_iterations >= 1):
            raise ValueError(f"max_iterations: must be an integer >= 1, got {max_iterations!r}")
        if not (0 < omega0 <= 1):
            raise ValueError(f"omega0: must be in (0, 1], got {omega0}")
        self.tol, self.atol, self.max_iterations, self.omega0 = float(tol), float(atol), max_iterations, float(omega0)
        self._omega = self.omega0
        self._fluid_cp: object | None = None

    def check(self, structures: Mapping[int, StructureParticipant]) -> None:
        super().check(structures)
        for g, p in structures.items():
            if p.takes_loads and not getattr(p, "can_save_state", True):
                raise ValueError(
                    f"coupling: the implicit scheme repeats steps and needs every body to save and restore its "
                    f"state; participants[{g}] ({p.name}) cannot (an FMU needs canGetAndSetFMUstate=\"true\"); "
                    f"use coupling = 'explicit' or a solver that can")
            if p.takes_loads and not isinstance(p, BodyParticipant):
                raise ValueError(f"participants[{g}] ({p.name}): the implicit scheme relaxes a body's interface "
                                 f"state and needs a BodyParticipant")

    def history(self) -> dict:
        return super().history() | {"omega": self._omega}

    def restore_history(self, history: dict) -> None:
        super().restore_history(history)
        self._omega = history["omega"]

    def _scale(self, dt: float) -> np.ndarray:
        """Per component of the interface vectors: to velocity units (see the module)."""
        parts = []
        for p in self.bodies.values():
            L = p.length  # type: ignore[attr-defined]
            parts.append([1 / dt, 1 / dt, L / dt, 1.0, 1.0, L, dt, dt, L * dt])
        return np.array(parts, dtype=np.float64).reshape(-1)

    def _interface(self) -> np.ndarray:
        return np.concatenate([p.interface_state() for p in self.bodies.values()])  # type: ignore[attr-defined]

    def _impose(self, d: np.ndarray) -> None:
        for k, p in enumerate(self.bodies.values()):
            p.set_interface_state(d[k * INTERFACE_SIZE:(k + 1) * INTERFACE_SIZE])  # type: ignore[attr-defined]

    def advance(self, dt: float) -> StepReport:
        fluid = self.fluid
        if not self.bodies:
            for p in self.structures.values():
                p.advance(dt)
            fluid.advance(dt)  # type: ignore[union-attr]
            self._shift(fluid.loads(), dt)  # type: ignore[union-attr]
            return StepReport(1, 0.0, True, {})
        self._fluid_cp = fluid.save_state(self._fluid_cp)  # type: ignore[union-attr]
        body_cp = {g: p.save_state() for g, p in self.bodies.items()}
        d_n = self._interface()
        scale = self._scale(dt)
        for g, p in self.bodies.items():  # predictor: the explicit step
            p.read_loads(self.predicted(g, dt))
        for p in self.structures.values():
            p.advance(dt)
        d = self._interface()
        omega = math.copysign(min(self.omega0, abs(self._omega)), self._omega)
        r_prev: np.ndarray | None = None
        f_n = self._loads
        applied: dict[int, Loads] = {}
        residual, converged, k = math.inf, False, 0
        new: dict[int, Loads] = {}
        while True:
            k += 1
            if k > 1:
                fluid.restore_state(self._fluid_cp)  # type: ignore[union-attr]
            fluid.advance(dt)  # type: ignore[union-attr]
            new = fluid.loads()  # type: ignore[union-attr]
            for g, p in self.bodies.items():
                p.restore_state(body_cp[g])
                a, b = f_n[g], new[g]
                applied[g] = (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]))
                p.read_loads(applied[g])
                p.advance(dt)
            d_tilde = self._interface()
            r = (d_tilde - d) * scale
            r_norm = float(np.linalg.norm(r))
            change = float(np.linalg.norm((d_tilde - d_n) * scale))
            residual = r_norm / change if change > 0 else (0.0 if r_norm == 0 else math.inf)
            if residual <= self.tol or r_norm <= self.atol:
                converged = True
                break
            if k >= self.max_iterations:
                break
            if r_prev is not None:
                dr = r - r_prev
                dr2 = float(dr @ dr)
                if dr2 > 0:
                    omega = -omega * float(r_prev @ dr) / dr2
            d = d + omega * r / scale
            self._impose(d)
            r_prev = r
        self._omega = omega
        self._shift(new, dt)
        return StepReport(k, residual, converged, applied)


SCHEMES: dict[str, type] = {"explicit": ExplicitScheme, "implicit": ImplicitScheme}


def make_scheme(scheme: str | CouplingScheme, **options: object) -> CouplingScheme:
    """A coupling scheme by name ("explicit" | "implicit") with its options, or a scheme
    object as it is (then options must be empty)."""
    if isinstance(scheme, str):
        cls = SCHEMES.get(scheme)
        if cls is None:
            raise ValueError(f"coupling: unknown scheme {scheme!r}; use one of {', '.join(SCHEMES)}")
        try:
            return cls(**options)
        except TypeError as err:
            raise ValueError(f"coupling_options: {err}") from None
    if options:
        raise ValueError(f"coupling_options: given with a scheme object ({type(scheme).__name__})")
    for member in ("check", "initialize", "advance", "finalize"):
        if not callable(getattr(scheme, member, None)):
            raise ValueError(f"coupling: {type(scheme).__name__} is no coupling scheme (lacks {member})")
    return scheme
