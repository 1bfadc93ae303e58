"""When a probe or writer acts: every N steps or every T seconds of simulated time; and the
step that lands on the next output time (``aligned_step``)."""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

TIME_TOL = 1e-12
"""Relative tolerance (of max(1 s, |t|)) within which a time counts as reached."""
SNAP = 1e-9
"""s: a step that would stop this short of an output time is stretched onto it."""


def _tol(t: float) -> float:
    return TIME_TOL * max(1.0, abs(t))


def reached(t: float, target: float) -> bool:
    """True when the time t (s) has reached ``target`` (s), within TIME_TOL."""
    return t >= target - _tol(target)


@dataclass
class Schedule:
    """Fires every ``steps`` steps, or whenever t has reached the next multiple k * ``interval`` (s)."""

    interval: float | None = None
    steps: int | None = None

    def __post_init__(self) -> None:
        if (self.interval is None) == (self.steps is None):
            raise ValueError("schedule: give exactly one of interval (s) or steps")
        if self.interval is not None and not self.interval > 0:
            raise ValueError(f"schedule interval: must be positive, got {self.interval}")
        if self.steps is not None and not self.steps >= 1:
            raise ValueError(f"schedule steps: must be >= 1, got {self.steps}")
        self._k = 0

    def next_time(self) -> float | None:
        """The next output time (s) of a time schedule, k * interval (a product, so no drift
        accumulates); None for a step schedule."""
        return None if self.interval is None else self._k * self.interval

    @property
    def counter(self) -> int:
        """How many output times have been reached (a checkpoint keeps it)."""
        return self._k

    @counter.setter
    def counter(self, value: int) -> None:
        self._k = int(value)

    def due(self, step: int, t: float) -> bool:
        """True when the writer should act at (step, t); advances the next time past t."""
        if self.steps is not None:
            return step % self.steps == 0
        if not reached(t, self._k * self.interval):  # type: ignore[operator]
            return False
        while reached(t, self._k * self.interval):  # type: ignore[operator]
            self._k += 1
        return True


def aligned_step(t: float, dt: float, output_times: Iterable[float | None]) -> float:
    """The step (s) to take from t (s) instead of ``dt`` so that t lands on the nearest of
    ``output_times`` (s; None and times already reached are ignored) rather than passing it.

    A step that would pass the output time is shortened to end on it.  A shorter step is
    always stable: the limits of eqs. 17-19 bound dt from above only, so the shortened step
    keeps every CFL, force and viscous condition the full step met.  A step that would stop
    short of it by less than SNAP (1e-9 s) is stretched onto it, so that round-off never leaves
    a step of a nanosecond behind; that is 3.5e-5 of the shortest step a study takes by default
    (2.9e-5 s, dam_break_front), far inside the margin of the CFL number 0.25.
    With a fixed dt only the step that would pass an output time changes; the one after is
    back to dt.  Where a multiple of the fixed dt hits the output time (within TIME_TOL) the
    step is left as it is, so such a run is the same step for step as without alignment."""
    ahead = [x for x in output_times if x is not None and not reached(t, x)]
    if not ahead:
        return dt
    target = min(ahead)
    gap = target - t
    if abs(dt - gap) <= _tol(target):
        return dt
    if dt > gap - SNAP:
        return gap
    return dt
