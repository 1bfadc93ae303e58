"""When a probe or writer acts: every N steps or every T seconds of simulated time."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass
class Schedule:
    """Fires every ``steps`` steps, or whenever t has passed the next multiple of ``interval`` (s)."""

    interval: float | None = None
    steps: int | None = None

    def __post_init__(self) -> None:
        if (self.interval is None) == (self.steps is None):
            raise ValueError("schedule: give exactly one of interval (s) or steps")
        if self.interval is not None and not self.interval > 0:
            raise ValueError(f"schedule interval: must be positive, got {self.interval}")
        if self.steps is not None and not self.steps >= 1:
            raise ValueError(f"schedule steps: must be >= 1, got {self.steps}")
        self._next = 0.0

    @property
    def next_time(self) -> float | None:
        """The next output time (s) of a time schedule (None for a step schedule): a checkpoint keeps it."""
        return self._next if self.interval is not None else None

    @next_time.setter
    def next_time(self, value: float | None) -> None:
        if value is not None:
            self._next = float(value)

    def due(self, step: int, t: float) -> bool:
        """True when the writer should act at (step, t); advances the next time."""
        if self.steps is not None:
            return step % self.steps == 0
        if t >= self._next - 1e-12:
            while self._next <= t + 1e-12:
                self._next += self.interval  # type: ignore[operator]
            return True
        return False
