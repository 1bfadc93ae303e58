"""Smoothing kernels in 2D: Wendland C2 (default) and the cubic spline.

Both have support radius 2h.  Each kernel is a pair of numba functions of
q = r/h and h: ``w(q, h)`` (1/m^2) and ``f(q, h)`` such that
grad_i W_ij = f * (r_i - r_j)  (1/m^4), which is what every pass uses.

References: Wendland (1995), Adv. Comput. Math. 4, 389-396; the 2D
normalisation 7/(4 pi h^2) of Dehnen & Aly (2012), MNRAS 425, 1068.
Cubic spline: Monaghan & Lattanzio (1985), A&A 149, 135, 2D constant
10/(7 pi h^2).

Both are exactly zero beyond the support, so a pass may sum over every entry of a Verlet
list (whose skin holds pairs out to 2.2 h) without testing r < 2h: the pair adds an exact
0.  Wendland C2 does it without a branch (max(1 - q/2, 0)); an unpredictable branch per
pair was the largest single cost of the passes (a mispredicted ``r < 2h`` test and the
artificial viscosity's ``u_ij . r_ij < 0`` made the momentum pass 1.8 times slower,
benchmarks/results/branchless.md).
"""
from __future__ import annotations

import math

import numba as nb

SUPPORT_FACTOR = 2.0  # support radius = SUPPORT_FACTOR * h for both kernels
KERNELS = ("wendland_c2", "cubic_spline")

_WENDLAND_2D = 7.0 / (4.0 * math.pi)
_CUBIC_2D = 10.0 / (7.0 * math.pi)


@nb.njit(cache=True, inline="always")
def wendland_w(q: float, h: float) -> float:
    """Wendland C2: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1) for q < 2, exactly 0 beyond
    (through max(1 - q/2, 0), without a branch: see the module's note)."""
    t = max(1.0 - 0.5 * q, 0.0)
    return _WENDLAND_2D / (h * h) * t * t * t * t * (2.0 * q + 1.0)


@nb.njit(cache=True, inline="always")
def wendland_f(q: float, h: float) -> float:
    """(dW/dr)/r for Wendland C2: -5 * 7/(4 pi h^4) (1 - q/2)^3, exactly 0 for q >= 2 (no branch)."""
    t = max(1.0 - 0.5 * q, 0.0)
    return -5.0 * _WENDLAND_2D / (h * h * h * h) * t * t * t


@nb.njit(cache=True, inline="always")
def cubic_w(q: float, h: float) -> float:
    """Cubic spline: sigma (1 - 1.5 q^2 + 0.75 q^3) on [0,1), sigma/4 (2-q)^3 on [1,2)."""
    s = _CUBIC_2D / (h * h)
    if q < 1.0:
        return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
    if q < 2.0:
        t = 2.0 - q
        return 0.25 * s * t * t * t
    return 0.0


@nb.njit(cache=True, inline="always")
def cubic_f(q: float, h: float) -> float:
    """(dW/dr)/r for the cubic spline."""
    s = _CUBIC_2D / (h * h * h * h)
    if q < 1.0:
        return s * (-3.0 + 2.25 * q)
    if q < 2.0:
        t = 2.0 - q
        return -0.75 * s * t * t / q
    return 0.0


@nb.njit(cache=True, inline="always")
def kernel_w(q: float, h: float, cubic) -> float:
    """W(q, h); ``cubic`` is None for Wendland C2 (pruned at compile time)."""
    if cubic is None:
        return wendland_w(q, h)
    return cubic_w(q, h)


@nb.njit(cache=True, inline="always")
def kernel_f(q: float, h: float, cubic) -> float:
    """(dW/dr)/r; ``cubic`` is None for Wendland C2 (pruned at compile time)."""
    if cubic is None:
        return wendland_f(q, h)
    return cubic_f(q, h)


def cubic_flag(kernel: str):
    """The compile-time kernel selector passed to the numba passes."""
    if kernel not in KERNELS:
        raise ValueError(f"kernel: must be one of {KERNELS}, got {kernel!r}")
    return None if kernel == "wendland_c2" else 1
