"""A stand-in for the fluid in coupling tests: loads computed from the body's kinematics.

``SpringFluid`` writes, after each step, the load of a linear spring and an added mass on
group 0 at the body's state of the step's end: Fx = -k (x - x_eq) - m_a a_x.  It reads
the kinematics at t + dt/2 and t + dt, as the SPH fluid does."""
from __future__ import annotations

import math

from coupling.participants import Loads


class SpringFluid:
    """Fake fluid (coupling.participants.FluidSide): Fx = -k (x - x_eq) - added_mass a_x on group 0."""

    def __init__(self, k: float, x_eq: float = 0.0, added_mass: float = 0.0) -> None:
        self.k, self.x_eq, self.added_mass = k, x_eq, added_mass
        self.t = 0.0
        self.steps = 0
        self._loads: dict[int, Loads] = {}
        self._body = None

    def _load(self, t: float) -> dict[int, Loads]:
        kin = self._body.kinematics(t)
        return {0: (-self.k * (kin.centre[0] - self.x_eq) - self.added_mass * kin.acceleration[0], 0.0, 0.0)}

    def initialize(self, structures) -> None:
        self._body = structures[0]
        self._loads = self._load(self.t)

    def advance(self, dt: float) -> None:
        self._body.kinematics(self.t + 0.5 * dt)
        self.t += dt
        self.steps += 1
        self._loads = self._load(self.t)

    def loads(self) -> dict[int, Loads]:
        return dict(self._loads)

    def save_state(self, into=None):
        return (self.t, self.steps, dict(self._loads))

    def restore_state(self, checkpoint) -> None:
        self.t, self.steps, loads = checkpoint
        self._loads = dict(loads)

    def finalize(self) -> None:
        pass


def oscillator(mass: float, k: float, added_mass: float, amplitude: float, t: float) -> tuple[float, float]:
    """Exact (x, vx) of m_total x'' = -k x from x = amplitude at rest, m_total = mass + added_mass."""
    w = math.sqrt(k / (mass + added_mass))
    return amplitude * math.cos(w * t), -amplitude * w * math.sin(w * t)
