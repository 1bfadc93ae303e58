"""Builders shared by the studies: a water block in a walled box, one phase."""
from __future__ import annotations

import math

import numpy as np

from fluid import KIND_FLUID, KIND_WALL, FluidOptions, FluidSolver, ParticleSet, PhaseEOS
from fluid.geometry import box_walls, hydrostatic_density, lattice

RHO_WATER = 1000.0


def water_in_box(
    options: FluidOptions,
    water: tuple[float, float, float, float],
    box: tuple[float, float],
    layers: int,
    closed_top: bool,
    still_level: float,
) -> FluidSolver:
    """Fluid on the dx lattice in ``water`` = (x0, z0, x1, z1) (m), hydrostatic below
    ``still_level``, inside walls around [0, box[0]] x [0, box[1]]."""
    dx = options.dx
    width, height = box
    x0, z0, x1, z1 = water
    if not (0 <= x0 < x1 <= width and 0 <= z0 < z1 <= height):
        raise ValueError(f"water: block {water} must lie inside the tank [0, {width}] x [0, {height}] m")
    eos = options.phases[0]
    fp = lattice(x0, z0, x1, z1, dx)
    if fp.shape[0] == 0:
        raise ValueError(f"dx: {dx} m leaves no particle in the water block {water}")
    fluid = ParticleSet.build(fp, rho=hydrostatic_density(fp[:, 1], still_level, eos, options.g),
                              vol=dx * dx, kind=KIND_FLUID)
    wp = box_walls(width, height, dx, layers, closed_top)
    walls = ParticleSet.build(wp, rho=eos.rho0, vol=dx * dx, kind=KIND_WALL, first_ident=fluid.n)
    t = layers * dx
    top = height + t if closed_top else height + 0.5 * height
    return FluidSolver(fluid, walls, options, (-t, -t), (width + t, top))


def water_eos(c0: float) -> PhaseEOS:
    return PhaseEOS(rho0=RHO_WATER, c0=c0, gamma=7.0)


def sound_speed(factor: float, g: float, depth: float) -> float:
    """c0 = factor sqrt(g depth) (m/s): Mach ~ sqrt(2 g depth)/c0 = sqrt(2)/factor."""
    return factor * math.sqrt(g * depth)


def moving_average(t: np.ndarray, y: np.ndarray, window: float) -> np.ndarray:
    """Centred running mean of y over ``window`` (units of t), NaN-aware, for uniform-ish t."""
    if window <= 0 or t.size < 2:
        return y.copy()
    dt = float(np.median(np.diff(t)))
    k = min(max(1, int(round(window / dt))), t.size)  # np.convolve "same" returns max(len) samples
    good = np.isfinite(y)
    yy = np.where(good, y, 0.0)
    kern = np.ones(k)
    num = np.convolve(yy, kern, mode="same")
    den = np.convolve(good.astype(float), kern, mode="same")
    with np.errstate(invalid="ignore", divide="ignore"):
        return num / den
