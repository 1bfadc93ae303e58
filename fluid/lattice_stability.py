"""Linear stability of a particle lattice at rest under a uniform pressure.

With the pressure term of eq. 4 (Hu & Adams 2006) and equal particles, particle i feels
m a_i = -sum_j 2 p V^2 grad_i W_ij: the gradient of the pair energy U(r) = 2 p V^2 W(r).
A displacement u_j = eps e cos(k . r_j) that keeps the density (a transverse mode, k . e = 0,
has div u = 0) leaves p uniform, so to first order m a_i = -D(k) u_i with the lattice's
dynamical matrix (Born & Huang 1954)

    D(k) = sum_j (1 - cos(k . r_j)) Phi(r_j),
    Phi_ab(r) = U''(r) n_a n_b + U'(r) / r (delta_ab - n_a n_b),  n = r / |r|.

A negative eigenvalue is a mode that grows at sqrt(-lambda / m) (1/s) in proportion to
sqrt(p / rho) / dx: the lattice gives way wherever the pressure is high, at the bed of a
still tank first.  `tests/test_lattice_stability.py` checks D(k) against the engine's own
momentum pass on a perturbed block."""
from __future__ import annotations

import math

import numpy as np

from .kernels import cubic_flag, kernel_f

LATTICES = ("square", "hexagonal")


def lattice_offsets(kind: str, reach: float) -> np.ndarray:
    """Neighbour offsets (n, 2) within ``reach`` of a lattice point, in units of dx: the
    square lattice or the hexagonal one of the same area dx^2 per particle."""
    if kind not in LATTICES:
        raise ValueError(f"lattice: must be one of {LATTICES}, got {kind!r}")
    n = int(math.ceil(reach)) + 2
    i, j = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
    if kind == "square":
        x, z = i.ravel().astype(float), j.ravel().astype(float)
    else:
        a = math.sqrt(2.0 / math.sqrt(3.0))
        x, z = (i + 0.5 * (j % 2)).ravel() * a, j.ravel() * a * math.sqrt(3.0) / 2.0
    r = np.hypot(x, z)
    keep = (r > 0) & (r < reach)
    return np.column_stack([x[keep], z[keep]])


def pair_hessians(offsets: np.ndarray, h_factor: float, kernel: str = "wendland_c2") -> np.ndarray:
    """Phi(r_j) (n, 2, 2) of W (1/m^2 per m^2, dx = 1 m) for each offset, from the engine's
    kernel_f (grad W = f r): U'(r) = r f(r), U''(r) by a centred difference of r f(r)."""
    cubic = cubic_flag(kernel)
    r = np.hypot(offsets[:, 0], offsets[:, 1])
    step = 1e-5
    rf = lambda s: s * np.array([kernel_f(v / h_factor, h_factor, cubic) for v in s])
    d1 = rf(r)
    d2 = (rf(r + step) - rf(r - step)) / (2 * step)
    n = offsets / r[:, None]
    eye = np.eye(2)[None]
    nn = n[:, :, None] * n[:, None, :]
    return d2[:, None, None] * nn + (d1 / r)[:, None, None] * (eye - nn)


def dynamical_matrix(k: np.ndarray, offsets: np.ndarray, hessians: np.ndarray) -> np.ndarray:
    """D(k) (2, 2) of W for the wave vector k (rad per dx)."""
    c = 1.0 - np.cos(offsets @ np.asarray(k, dtype=float))
    return np.einsum("n,nab->ab", c, hessians)


def least_stable_mode(h_factor: float, kind: str = "square", kernel: str = "wendland_c2",
                      samples: int = 41) -> tuple[float, tuple[float, float], np.ndarray]:
    """The lowest eigenvalue of D(k) of W over a reciprocal cell (sampled ``samples`` a side
    over [0, 2 pi)^2 rad per dx for the square lattice, [0, 4 pi)^2 at twice the samples for
    the hexagonal one, whose cell reaches 4 pi / (sqrt(3) a) = 6.75 rad per dx; dx = 1 m),
    its k / pi and its polarisation: negative means the lattice under a positive pressure is
    unstable."""
    offsets = lattice_offsets(kind, 2.0 * h_factor)
    hess = pair_hessians(offsets, h_factor, kernel)
    span, n = (2 * math.pi, samples) if kind == "square" else (4 * math.pi, 2 * samples)
    worst, at, vec = math.inf, (0.0, 0.0), np.zeros(2)
    for kx in np.linspace(0.0, span, n, endpoint=False):
        for kz in np.linspace(0.0, span, n, endpoint=False):
            if kx == 0.0 and kz == 0.0:
                continue
            vals, vecs = np.linalg.eigh(dynamical_matrix((kx, kz), offsets, hess))
            if vals[0] < worst:
                worst, at, vec = float(vals[0]), (kx / math.pi, kz / math.pi), vecs[:, 0]
    return worst, at, vec


def growth_rate(eigenvalue: float, pressure: float, rho: float, dx: float) -> float:
    """The growth rate (1/s) of a mode of D's eigenvalue (of W, dx = 1 m) under a pressure
    (Pa) in a fluid of density rho (kg/m^3) at spacing dx (m); 0 for a stable mode.
    m omega^2 = 2 p V^2 lambda / dx^4 with m = rho dx^2, V = dx^2 (W scales as 1/dx^2 and
    its Hessian as 1/dx^4)."""
    if eigenvalue >= 0:
        return 0.0
    return math.sqrt(-2.0 * pressure * eigenvalue / rho) / dx
