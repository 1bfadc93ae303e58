"""Cell-linked list: particles binned in square cells and sorted by cell.

Cells are at least the kernel support wide plus a skin, so the 3x3 cells
around a particle hold all its neighbours until some particle has moved more
than half the skin since the last build (a Verlet-list skin, Verlet 1967).
Cells are numbered row by row (id = ix + iz * ncx), so the three cells of one
row next to a particle are one contiguous range of the sorted particles.
"""
from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np


@dataclass(frozen=True)
class CellGrid:
    """A fixed rectangular grid of square cells covering the domain (m)."""

    x0: float
    z0: float
    size: float
    ncx: int
    ncz: int

    @classmethod
    def covering(cls, lo: tuple[float, float], hi: tuple[float, float], size: float) -> "CellGrid":
        """Grid of cells of ``size`` (m) covering the box [lo, hi]."""
        if not size > 0:
            raise ValueError(f"cell size: must be positive, got {size}")
        ncx = max(1, int(np.ceil((hi[0] - lo[0]) / size)))
        ncz = max(1, int(np.ceil((hi[1] - lo[1]) / size)))
        return cls(float(lo[0]), float(lo[1]), float(size), ncx, ncz)

    @property
    def n_cells(self) -> int:
        return self.ncx * self.ncz

    @property
    def hi(self) -> tuple[float, float]:
        return (self.x0 + self.ncx * self.size, self.z0 + self.ncz * self.size)


@nb.njit(cache=True)
def bin_and_sort(pos, x0, z0, size, ncx, ncz, cell_of, cell_start, order, fill):
    """Counting sort of particles by cell.

    Fills ``cell_of`` (cell id per particle), ``cell_start`` (n_cells + 1
    offsets into the sorted order) and ``order`` (sorted position -> particle).
    Returns -1, or the index of the first particle outside the grid.
    """
    n = pos.shape[0]
    ncell = ncx * ncz
    for c in range(ncell + 1):
        cell_start[c] = 0
    bad = -1
    for i in range(n):
        fx = (pos[i, 0] - x0) / size
        fz = (pos[i, 1] - z0) / size
        if not (fx >= 0.0 and fz >= 0.0 and fx < ncx and fz < ncz):
            if bad < 0:
                bad = i
            cell_of[i] = 0
        else:
            cell_of[i] = int(fx) + int(fz) * ncx
        cell_start[cell_of[i] + 1] += 1
    for c in range(ncell):
        cell_start[c + 1] += cell_start[c]
    for c in range(ncell):
        fill[c] = cell_start[c]
    for i in range(n):
        c = cell_of[i]
        order[fill[c]] = i
        fill[c] += 1
    return bad


@nb.njit(cache=True, inline="always")
def cell_of_point(x, z, x0, z0, size, ncx, ncz):
    """Id of the cell holding the point (x, z) (m), or -1 off the grid."""
    ix = int(np.floor((x - x0) / size))
    iz = int(np.floor((z - z0) / size))
    if ix < 0 or iz < 0 or ix >= ncx or iz >= ncz:
        return -1
    return ix + iz * ncx


@nb.njit(cache=True, parallel=True)
def gather_rows(src, order, dst):
    """dst[k] = src[order[k]] for a 1D or 2D array of any dtype."""
    for k in nb.prange(order.shape[0]):
        dst[k] = src[order[k]]


@nb.njit(cache=True)
def max_displacement_sq(pos, pos_ref):
    """Largest squared displacement (m^2) since ``pos_ref``."""
    m = 0.0
    for i in range(pos.shape[0]):
        dx = pos[i, 0] - pos_ref[i, 0]
        dz = pos[i, 1] - pos_ref[i, 1]
        d = dx * dx + dz * dz
        if d > m:
            m = d
    return m
