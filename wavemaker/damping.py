"""Viscous decay of linear waves by laminar boundary layers, in 2D (no side walls): a progressive
wave's spatial decay by the bed's layer, and a standing wave's temporal decay in a closed basin.

The Stokes layer under the wave's bed velocity U_b = a omega / sinh(kd) dissipates
D = (rho U_b^2 / 2) sqrt(nu omega / 2) per unit bed area (time mean); the balance
d(E c_g)/dx = -D with E = rho g a^2 / 2 gives a(x) = a(0) exp(-kappa x) with

    kappa = 2 k^2 sqrt(nu / (2 omega)) / (2kd + sinh 2kd),

the bed term of Hunt (1952), J. Hydraul. Div. ASCE (his side-wall term vanishes in 2D).
It is the decay a 2D numerical wave tank of real water should show: what a run decays
beyond it is numerical dissipation.
"""
from __future__ import annotations

import math

from .dispersion import GRAVITY, wavenumber
from .errors import positive


def bed_layer_decay_rate(period: float, depth: float, nu: float = 1.0e-6, g: float = GRAVITY) -> float:
    """Amplitude decay rate kappa [1/m] of a linear wave of period T [s] in depth d [m] by the
    laminar bed boundary layer of kinematic viscosity nu [m^2/s] (Hunt 1952, bed term)."""
    period = positive("period", period, "wave period")
    depth = positive("depth", depth, "water depth")
    nu = positive("nu", nu, "kinematic viscosity")
    k = float(wavenumber(period, depth, g))
    omega = 2.0 * math.pi / period
    return 2.0 * k * k * math.sqrt(nu / (2.0 * omega)) / (2.0 * k * depth + math.sinh(2.0 * k * depth))


def standing_wave(length: float, depth: float, g: float = GRAVITY) -> tuple[float, float]:
    """(k [1/m], omega [rad/s]) of the first sloshing mode of a basin ``length`` long at rest
    ``depth`` deep: eta = a cos(k x) cos(omega t), k = pi / L, omega^2 = g k tanh(k d)."""
    length = positive("length", length, "basin length")
    depth = positive("depth", depth, "water depth")
    k = math.pi / length
    return k, math.sqrt(g * k * math.tanh(k * depth))


def standing_wave_decay_rate(length: float, depth: float, nu: float = 1.0e-6, g: float = GRAVITY) -> float:
    """Amplitude decay rate gamma [1/s] of the first sloshing mode (standing_wave) in a 2D basin
    with no-slip bed and end walls and a free surface, by the same energy balance as the
    module's: the Stokes layers under the tangential velocity, a omega sin(kx) / sinh(kd) on the
    bed and a omega sinh(k (z + d)) / sinh(kd) on each end wall, dissipate
    (rho U^2 / 2) sqrt(nu omega / 2) per unit area (time mean), the interior 2 nu k^2 of the
    amplitude (Lamb 1932, art. 348); the mode's energy is rho g a^2 L / 4, and
    gamma = D / (2 E) + 2 nu k^2 (Keulegan 1959, J. Fluid Mech. 6, 33, without his side walls).
    Its bed term equals the progressive wave's kappa c_g."""
    nu = positive("nu", nu, "kinematic viscosity")
    k, omega = standing_wave(length, depth, g)
    kd = k * depth
    # the integrals of U^2 / (a omega / sinh kd)^2: over the bed L / 2, over each wall sinh(2kd) / (4k) - d / 2
    walls = 2.0 * (math.sinh(2.0 * kd) / (4.0 * k) - 0.5 * depth)
    layers = 0.5 * math.sqrt(nu * omega / 2.0) * (omega / math.sinh(kd)) ** 2 * (0.5 * length + walls)
    return layers / (0.5 * g * length) + 2.0 * nu * k * k
