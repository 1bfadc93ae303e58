"""One progress line: step, t, dt, max |u|, particle-steps per second, time left."""
from __future__ import annotations

import sys
import time


class Progress:
    """Prints at most every ``every_s`` wall seconds to ``stream``."""

    def __init__(self, t_end: float, n_particles: int, every_s: float = 2.0, stream=None, enabled: bool = True,
                 t_start: float = 0.0, step_start: int = 0) -> None:
        self.t_end = t_end
        self.t_start = t_start  # a resumed run's rate and time left are from its pace since it resumed
        self.step_start = step_start
        self.n = n_particles
        self.every = every_s
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self._t0 = time.perf_counter()
        self._last = self._t0

    def update(self, step: int, t: float, dt: float, u_max: float, force: bool = False) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if not force and now - self._last < self.every:
            return
        self._last = now
        wall = now - self._t0
        rate = self.n * (step - self.step_start) / wall if wall > 0 else 0.0
        done = t - self.t_start
        left = wall * (self.t_end - t) / done if done > 0 else float("nan")
        self.stream.write(
            f"step {step:8d}  t {t:8.4f}/{self.t_end:.4g} s  dt {dt:.3e}  max|u| {u_max:7.3f} m/s  "
            f"{rate / 1e6:6.2f} M particle-steps/s  left {_fmt(left)}\n"
        )
        self.stream.flush()


def _fmt(seconds: float) -> str:
    if seconds != seconds:
        return "?"
    m, s = divmod(int(seconds + 0.5), 60)
    return f"{m}m{s:02d}s" if m else f"{s}s"
