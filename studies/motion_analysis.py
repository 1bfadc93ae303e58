"""Figures of a body's motion record against an experiment's: time alignment, rms error,
first-harmonic amplitude, mean drift velocity, the arrival of the wave front.  Pure
functions of arrays (times in s; a motion in its own units, m or deg)."""
from __future__ import annotations

import math

import numpy as np

from wavemaker import harmonic_fit


def _clean(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(t) & np.isfinite(y)
    return t[ok], y[ok]


def rms_error(t_ref: np.ndarray, y_ref: np.ndarray, t_sim: np.ndarray, y_sim: np.ndarray, shift: float = 0.0,
              window: tuple[float, float] | None = None) -> float:
    """rms of y_sim - y_ref over the reference's samples (its times t_ref, s), the simulation
    read at t_ref - shift (s) by linear interpolation: ``shift`` is how much later the
    reference's clock reads the same instant (t_ref = t_sim + shift).  Only the reference
    samples inside ``window`` (s, on the reference's clock) and inside the simulation's span
    count; NaN where none does."""
    tr, yr = _clean(t_ref, y_ref)
    ts, ys = _clean(t_sim, y_sim)
    if ts.size < 2:
        return float("nan")
    at = tr - shift
    keep = (at >= ts[0]) & (at <= ts[-1])
    if window is not None:
        keep &= (tr >= window[0]) & (tr <= window[1])
    if not keep.any():
        return float("nan")
    return float(np.sqrt(np.mean((np.interp(at[keep], ts, ys) - yr[keep]) ** 2)))


def best_shift(t_ref: np.ndarray, y_ref: np.ndarray, t_sim: np.ndarray, y_sim: np.ndarray, max_shift: float,
               step: float = 0.005, window: tuple[float, float] | None = None) -> float:
    """The shift (s, t_ref = t_sim + shift) within [-max_shift, max_shift] that minimises the
    rms difference of the two records after removing each one's mean over the compared
    samples (so an offset of the reference's zero does not pull the shift), searched on a
    grid ``step`` (s) apart and refined by a parabola through the best three points."""
    tr, yr = _clean(t_ref, y_ref)
    ts, ys = _clean(t_sim, y_sim)
    shifts = np.arange(-max_shift, max_shift + 0.5 * step, step)
    costs = np.full(shifts.size, np.inf)
    for k, s in enumerate(shifts):
        at = tr - s
        keep = (at >= ts[0]) & (at <= ts[-1])
        if window is not None:
            keep &= (tr >= window[0]) & (tr <= window[1])
        if keep.sum() < 3:
            continue
        a, b = np.interp(at[keep], ts, ys), yr[keep]
        costs[k] = float(np.mean(((a - a.mean()) - (b - b.mean())) ** 2))
    if not np.isfinite(costs).any():
        return float("nan")
    k = int(np.argmin(costs))
    if 0 < k < shifts.size - 1 and np.all(np.isfinite(costs[k - 1:k + 2])):
        c0, c1, c2 = costs[k - 1:k + 2]
        denom = c0 - 2 * c1 + c2
        if denom > 0:
            return float(shifts[k] + 0.5 * step * (c0 - c2) / denom)
    return float(shifts[k])


def first_harmonic(t: np.ndarray, y: np.ndarray, period: float, window: tuple[float, float]) -> float:
    """Amplitude of the first harmonic at ``period`` (s) over ``window`` (s): least squares on
    mean + a linear trend + two harmonics (the trend takes a drift out of the surge)."""
    return float(trend_and_harmonics(t, y, period, window)[2])


def drift_velocity(t: np.ndarray, y: np.ndarray, period: float, window: tuple[float, float]) -> float:
    """Mean velocity (units/s) over ``window`` (s): the trend b of the least-squares fit
    y = a + b t + sum_n (c_n cos n w t + s_n sin n w t), n = 1, 2, w = 2 pi / period; over whole
    periods the oscillation does not bias b as an end-to-end difference would."""
    return float(trend_and_harmonics(t, y, period, window)[1])


def trend_and_harmonics(t: np.ndarray, y: np.ndarray, period: float,
                        window: tuple[float, float]) -> tuple[float, float, float, float]:
    """(mean a, trend b, first-harmonic amplitude, second-harmonic amplitude) of the fit of
    ``drift_velocity`` over ``window`` (s)."""
    t, y = _clean(t, y)
    m = (t >= window[0]) & (t <= window[1])
    if m.sum() < 6:
        raise ValueError(f"window: {int(m.sum())} samples in {window} s, need at least 6")
    tt, yy = t[m], y[m]
    w = 2.0 * math.pi / period
    tc = tt - 0.5 * (window[0] + window[1])
    design = np.column_stack([np.ones_like(tt), tc, np.cos(w * tt), np.sin(w * tt), np.cos(2 * w * tt),
                              np.sin(2 * w * tt)])
    c, *_ = np.linalg.lstsq(design, yy, rcond=None)
    return float(c[0]), float(c[1]), float(math.hypot(c[2], c[3])), float(math.hypot(c[4], c[5]))


def whole_periods(t0: float, t1: float, period: float) -> tuple[float, float]:
    """(t0, t0 + n period) with the most whole periods that fit in [t0, t1] (s)."""
    n = math.floor((t1 - t0) / period + 1e-9)
    return float(t0), float(t0 + max(n, 0) * period)


def front_arrival(t: np.ndarray, y: np.ndarray, threshold: float) -> float:
    """First time (s) at which |y - y[0]| exceeds ``threshold``, linearly interpolated;
    NaN if it never does."""
    t, y = _clean(t, y)
    d = np.abs(y - y[0])
    k = np.nonzero(d > threshold)[0]
    if k.size == 0:
        return float("nan")
    k = int(k[0])
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (threshold - d[k - 1]) / (d[k] - d[k - 1]) * (t[k] - t[k - 1]))


def oscillation(t: np.ndarray, y: np.ndarray, period: float, window: tuple[float, float]) -> dict:
    """Mean, first-harmonic amplitude, half the crest-to-trough range and the zero-crossing
    period (s) of a periodic record over ``window`` (s): the figures the paper quotes for the
    sensor pressure of Fig. 16."""
    t, y = _clean(t, y)
    m = (t >= window[0]) & (t <= window[1])
    if m.sum() < 6:
        raise ValueError(f"window: {int(m.sum())} samples in {window} s, need at least 6")
    fit = harmonic_fit(t, y, period, n_harmonics=3, window=window)
    yy, tt = y[m], t[m]
    mean = float(yy.mean())
    # up-crossings of the mean, interpolated; their spacing is the period
    s = yy - mean
    k = np.nonzero((s[:-1] < 0) & (s[1:] >= 0))[0]
    ups = tt[k] - s[k] * (tt[k + 1] - tt[k]) / (s[k + 1] - s[k])
    measured = float(np.mean(np.diff(ups))) if ups.size >= 2 else float("nan")
    return {"mean": mean, "a1": float(fit.amplitudes[0]), "half_range": 0.5 * float(yy.max() - yy.min()),
            "period": measured, "n_periods": int(max(ups.size - 1, 0))}
