"""Probes: what a run measures, each sampled on a schedule by the run loop.

Every probe has ``names`` (its columns), ``units`` (the unit of each column: Pa, m, m/s,
N/m, N m/m) and ``sample(solver) -> tuple``.
Kernel interpolation reuses the engine's cell lists (no search of its own).

Phases: a pressure or velocity probe interpolates whatever is at its point (both phases:
pressure and velocity are continuous across the interface), and reports pressure relative
to the water's background pressure P_b (the gauge pressure a transducer reads); a wave
gauge and the surge front see the water only (phase 0), so that the surface they find is
the water's, not the top of the air.
"""
from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np

from .cells import cell_of_point
from .equations import _row_range
from .kernels import kernel_w
from .particles import KIND_FLUID


@nb.njit(cache=True)
def point_sums(x, z, fpos, fvel, frho, fp, fmass, fphase, only, fstart, x0, z0, size, ncx, ncz, h, cubic, gx, gz,
               out):
    """Kernel sums at the point (x, z) over fluid j (of phase ``only`` where it is >= 0), into out[0:5]:
    sum V_j W, sum (p_j + rho_j g.(x - x_j)) V_j W (eq. 8's extrapolation), sum u_j V_j W,
    sum w_j V_j W; out[4] = 1 if the point lies on the grid."""
    for k in range(5):
        out[k] = 0.0
    c = cell_of_point(x, z, x0, z0, size, ncx, ncz)
    if c < 0:
        return
    out[4] = 1.0
    supp2 = 4.0 * h * h
    for dzc in range(-1, 2):
        lo, hi = _row_range(fstart, c, dzc, ncx, ncz)
        for j in range(lo, hi):
            if only >= 0 and fphase[j] != only:
                continue
            dx = x - fpos[j, 0]
            dz = z - fpos[j, 1]
            r2 = dx * dx + dz * dz
            if r2 >= supp2:
                continue
            w = kernel_w(np.sqrt(r2) / h, h, cubic) * fmass[j] / frho[j]
            out[0] += w
            out[1] += (fp[j] + frho[j] * (gx * dx + gz * dz)) * w
            out[2] += fvel[j, 0] * w
            out[3] += fvel[j, 1] * w


@nb.njit(cache=True)
def kernel_sum_line(x, zs, fpos, fvel, frho, fp, fmass, fphase, only, fstart, x0, z0, size, ncx, ncz, h, cubic, sums,
                    out):
    """out[k] = sum_j V_j W(x - x_j, zs[k] - z_j) over j of phase ``only`` (all where < 0):
    that phase's volume fraction along a vertical line."""
    for k in range(zs.shape[0]):
        point_sums(x, zs[k], fpos, fvel, frho, fp, fmass, fphase, only, fstart, x0, z0, size, ncx, ncz, h, cubic,
                   0.0, 0.0, sums)
        out[k] = sums[0]


@nb.njit(cache=True)
def front_position(fpos, fphase, z_max):
    """Largest x (m) of the water particles (phase 0) below z_max (m); NaN when there is none."""
    best = -np.inf
    for i in range(fpos.shape[0]):
        if fphase[i] == 0 and fpos[i, 1] < z_max and fpos[i, 0] > best:
            best = fpos[i, 0]
    return best if best > -np.inf else np.nan


@dataclass
class _PointProbe:
    """A probe at the point (x, z) (m) that reads the kernel sums of `point_sums` there."""

    name: str
    x: float
    z: float

    def __post_init__(self) -> None:
        self._out = np.zeros(5)

    def _sums(self, solver) -> np.ndarray:
        f, g = solver.fluid, solver.grid
        point_sums(self.x, self.z, f.pos, f.vel, f.rho, f.p, f.mass, f.phase, -1, solver.fcells.start, g.x0, g.z0,
                   g.size, g.ncx, g.ncz, solver.opt.h, solver.cubic, solver.gx, solver.gz, self._out)
        return self._out


@dataclass
class PressureProbe(_PointProbe):
    """Pressure (Pa) at a point on a wall, Shepard-weighted from the fluid (eq. 8)."""

    @property
    def names(self) -> tuple[str, ...]:
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        return ("Pa",)

    def sample(self, solver) -> tuple[float, ...]:
        s = self._sums(solver)
        return (float(s[1] / s[0] - solver.pb_t[0]) if s[0] > 0 else float("nan"),)


@nb.njit(cache=True)
def lattice_kernel_sum(x, z, lat, vol, h, cubic):
    """sum V W(x - x_j) over the lattice points ``lat`` (n, 2) of volume ``vol`` (m^2)."""
    supp2 = 4.0 * h * h
    s = 0.0
    for j in range(lat.shape[0]):
        dx = x - lat[j, 0]
        dz = z - lat[j, 1]
        r2 = dx * dx + dz * dz
        if r2 < supp2:
            s += kernel_w(np.sqrt(r2) / h, h, cubic) * vol
    return s


@dataclass
class WallSensor:
    """Pressure (Pa) of a sensor on a wall: the mean over its face, a vertical segment
    ``height`` (m) tall centred at (x, z), of the kernel estimate of eq. 8 at ``n_points``
    evenly spaced points (as a transducer averages over its membrane).

    At each point p = sum (p_j + rho_j g.(x - x_j)) V_j W / max(S, S_wet), with S = sum V_j W
    and S_wet the sum the point would have with fluid on the lattice ``wet_lattice`` (n, 2)
    of spacing ``dx`` filling the water's side of the wall: where the support is only
    partly wet the missing neighbours count as air at p = 0 (a film or a lone splash
    particle on the membrane reads nearly atmospheric, not its own pressure as plain
    Shepard normalisation would make it); a fully wet point is the Shepard estimate.
    Without a wet lattice, plain Shepard; a point with no fluid in support reads 0."""

    name: str
    x: float
    z: float
    height: float
    n_points: int = 5
    wet_lattice: np.ndarray | None = None
    dx: float = 0.0

    def __post_init__(self) -> None:
        if not (self.height >= 0 and self.n_points >= 1):
            raise ValueError(f"{self.name}: need height >= 0 and n_points >= 1")
        if self.wet_lattice is not None and not self.dx > 0:
            raise ValueError(f"{self.name}: a wet lattice needs its spacing dx > 0")
        half = 0.5 * self.height
        self._zs = np.linspace(self.z - half, self.z + half, self.n_points) if self.n_points > 1 else np.array([self.z])
        self._wet = None
        self._out = np.zeros(5)

    @property
    def names(self) -> tuple[str, ...]:
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        return ("Pa",)

    def sample(self, solver) -> tuple[float, ...]:
        f, g = solver.fluid, solver.grid
        if self._wet is None:
            self._wet = np.zeros(self._zs.size)
            if self.wet_lattice is not None:
                lat = np.ascontiguousarray(self.wet_lattice, dtype=np.float64)
                for k, z in enumerate(self._zs):
                    self._wet[k] = lattice_kernel_sum(self.x, z, lat, self.dx * self.dx, solver.opt.h, solver.cubic)
        total = 0.0
        for k, z in enumerate(self._zs):
            point_sums(self.x, z, f.pos, f.vel, f.rho, f.p, f.mass, f.phase, -1, solver.fcells.start, g.x0, g.z0,
                       g.size, g.ncx, g.ncz, solver.opt.h, solver.cubic, solver.gx, solver.gz, self._out)
            norm = max(self._out[0], self._wet[k])
            if norm > 0:  # gauge pressure: P_b off the sum of what is there (in two phases the air fills the support)
                total += (self._out[1] - solver.pb_t[0] * self._out[0]) / norm
        return (total / self._zs.size,)


@dataclass
class WaveGauge:
    """Free-surface elevation (m) on the vertical line x: the highest z where the
    kernel sum of water volume crosses 0.5 (as DualSPHysics' gauges; air is not counted), linearly
    interpolated between samples dz apart from z_lo to z_hi."""

    name: str
    x: float
    z_lo: float
    z_hi: float
    dz: float

    def __post_init__(self) -> None:
        if not self.z_hi > self.z_lo or not self.dz > 0:
            raise ValueError(f"{self.name}: need z_hi > z_lo and dz > 0")
        self._zs = np.arange(self.z_lo, self.z_hi + 0.5 * self.dz, self.dz)
        self._c = np.zeros_like(self._zs)
        self._sums = np.zeros(5)

    @property
    def names(self) -> tuple[str, ...]:
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        return ("m",)

    def sample(self, solver) -> tuple[float, ...]:
        f, g = solver.fluid, solver.grid
        kernel_sum_line(self.x, self._zs, f.pos, f.vel, f.rho, f.p, f.mass, f.phase, 0, solver.fcells.start, g.x0,
                        g.z0, g.size, g.ncx, g.ncz, solver.opt.h, solver.cubic, self._sums, self._c)
        wet = np.nonzero(self._c >= 0.5)[0]
        if wet.size == 0:
            return (np.nan,)
        k = wet[-1]
        if k + 1 >= self._zs.size:
            return (float(self._zs[k]),)
        c0, c1 = self._c[k], self._c[k + 1]
        return (float(self._zs[k] + (c0 - 0.5) / (c0 - c1) * self.dz),)


@dataclass
class VelocityGauge(_PointProbe):
    """Fluid velocity (m/s) at a point, Shepard-interpolated."""

    @property
    def names(self) -> tuple[str, ...]:
        return (f"{self.name}_u", f"{self.name}_w")

    @property
    def units(self) -> tuple[str, ...]:
        return ("m/s", "m/s")

    def sample(self, solver) -> tuple[float, ...]:
        s = self._sums(solver)
        if s[0] <= 0:
            return (float("nan"), float("nan"))
        return (float(s[2] / s[0]), float(s[3] / s[0]))


@dataclass
class SurgeFront:
    """Surge-front position (m): the largest x of water particles within ``z_max`` of the bed."""

    name: str
    z_max: float

    @property
    def names(self) -> tuple[str, ...]:
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        return ("m",)

    def sample(self, solver) -> tuple[float, ...]:
        return (float(front_position(solver.fluid.pos, solver.fluid.phase, self.z_max)),)


@dataclass
class GroupForce:
    """Force (N/m) and moment (N m/m) of the fluid on solid group ``group``."""

    name: str
    group: int

    @property
    def names(self) -> tuple[str, ...]:
        return (f"{self.name}_fx", f"{self.name}_fz", f"{self.name}_my")

    @property
    def units(self) -> tuple[str, ...]:
        return ("N/m", "N/m", "N m/m")

    def sample(self, solver) -> tuple[float, ...]:
        return tuple(float(v) for v in solver.group_force[self.group])


@nb.njit(cache=True)
def max_speed_of_phase(fvel, fphase, phase):
    """Largest |u| (m/s) of the particles of ``phase``; 0 when there is none."""
    m = 0.0
    for i in range(fvel.shape[0]):
        if fphase[i] == phase:
            m = max(m, fvel[i, 0] * fvel[i, 0] + fvel[i, 1] * fvel[i, 1])
    return np.sqrt(m)


@dataclass
class PhaseMaxSpeed:
    """Largest speed |u| (m/s) of one phase's particles (0 water, 1 air) at the last step."""

    name: str
    phase: int

    @property
    def names(self) -> tuple[str, ...]:
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        return ("m/s",)

    def sample(self, solver) -> tuple[float, ...]:
        return (float(max_speed_of_phase(solver.fluid.vel, solver.fluid.phase, self.phase)),)


@nb.njit(cache=True)
def energy_of_phase(fpos, fvel, fmass, fkind, fphase, phase, gx, gz):
    """Kinetic sum m |u|^2 / 2 and potential -sum m (g . r) (J per metre of width) of the free
    particles (not walls, not buffers) of ``phase``."""
    kinetic = 0.0
    potential = 0.0
    for i in range(fvel.shape[0]):
        if fphase[i] == phase and fkind[i] == KIND_FLUID:
            kinetic += 0.5 * fmass[i] * (fvel[i, 0] * fvel[i, 0] + fvel[i, 1] * fvel[i, 1])
            potential -= fmass[i] * (gx * fpos[i, 0] + gz * fpos[i, 1])
    return kinetic, potential


@dataclass
class PhaseEnergy:
    """Kinetic and potential energy (J/m: per metre of the 2D section's width) of one phase's
    free particles (0 water, 1 air), potential measured from z = 0 (x = 0 with a tilted g).
    The weakly-compressible elastic energy is left out: with c0 = 10 u_max it is of order
    Ma^2 = 1 % of the kinetic."""

    name: str
    phase: int

    @property
    def names(self) -> tuple[str, ...]:
        return (f"{self.name}_kinetic", f"{self.name}_potential")

    @property
    def units(self) -> tuple[str, ...]:
        return ("J/m", "J/m")

    def sample(self, solver) -> tuple[float, ...]:
        f = solver.fluid
        kinetic, potential = energy_of_phase(f.pos, f.vel, f.mass, f.kind, f.phase, self.phase, solver.gx, solver.gz)
        return (float(kinetic), float(potential))


@dataclass
class MaxSpeed:
    """Largest fluid speed |u| (m/s) at the last step."""

    name: str = "u_max"

    @property
    def names(self) -> tuple[str, ...]:
        return (self.name,)

    @property
    def units(self) -> tuple[str, ...]:
        return ("m/s",)

    def sample(self, solver) -> tuple[float, ...]:
        return (solver.u_max,)
