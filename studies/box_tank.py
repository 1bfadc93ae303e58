"""A rectangular box in still water in a small tank: the coupling layer's check case
(Archimedes: a box held at its draft carries rho g V_submerged) and the floating box's
building block (section 3.5: box 0.3 x 0.2 m of 500 kg/m^3 in water 0.4 m deep)."""
from __future__ import annotations

from dataclasses import dataclass

from fluid import KIND_FLUID, KIND_MOVING, KIND_WALL, FluidOptions, FluidSolver, ParticleSet
from fluid.geometry import box_walls, hydrostatic_density, lattice

from .tank import RHO_WATER

BOX_GROUP = 0


@dataclass(frozen=True)
class BoxInTank:
    """The solver and the box's numbers: centre (m, its centre of mass, the group's reference
    point), draft (m), submerged area (m^2 per m of span), the box's length and height (m)."""

    solver: FluidSolver
    centre: tuple[float, float]
    draft: float
    submerged_area: float
    length: float
    height: float


def box_in_tank(options: FluidOptions, depth: float = 0.4, width: float = 1.2, length: float = 0.3,
                height: float = 0.2, density: float = 500.0, lift: float = 0.0, layers: int = 3) -> BoxInTank:
    """Water of ``depth`` (m) at rest in a tank ``width`` (m) wide, with a box ``length`` x
    ``height`` (m) of ``density`` (kg/m^3) in the middle, its bottom at the Archimedes draft
    d_A = height density / rho_water below the surface, raised by ``lift`` (m).  The box is
    solid group BOX_GROUP, filled with particles on the fluid's lattice (its faces on
    lattice lines); its reference point is its centre (of mass, for a uniform box)."""
    dx = options.dx
    for name, value in (("length", length), ("height", height), ("depth", depth), ("width", width)):
        if abs(value / dx - round(value / dx)) > 1e-6:
            raise ValueError(f"{name}: {value} m must be a whole number of dx = {dx} m (the box sits on the lattice)")
    if not 0 < density < RHO_WATER:
        raise ValueError(f"density: a floating box needs 0 < density < {RHO_WATER} kg/m^3, got {density}")
    draft = height * density / RHO_WATER
    if abs(lift / dx - round(lift / dx)) > 1e-6 or abs(draft / dx - round(draft / dx)) > 1e-6:
        raise ValueError(f"lift: the box's bottom ({depth - draft + lift} m) must lie on a lattice line (dx = {dx} m)")
    if not length < width - 4 * dx:
        raise ValueError(f"width: the tank ({width} m) must be wider than the box ({length} m)")
    x0 = round((width - length) / 2 / dx) * dx
    z0 = depth - draft + lift
    eos = options.phases[0]
    fp = lattice(0.0, 0.0, width, depth, dx)
    inside = (fp[:, 0] > x0) & (fp[:, 0] < x0 + length) & (fp[:, 1] > z0) & (fp[:, 1] < z0 + height)
    fp = fp[~inside]
    fluid = ParticleSet.build(fp, rho=hydrostatic_density(fp[:, 1], depth, eos, options.g), vol=dx * dx,
                              kind=KIND_FLUID)
    tank_h = depth + height + 0.2
    walls = ParticleSet.build(box_walls(width, tank_h, dx, layers, closed_top=False), rho=eos.rho0, vol=dx * dx,
                              kind=KIND_WALL, first_ident=fluid.n)
    box = ParticleSet.build(lattice(x0, z0, x0 + length, z0 + height, dx), rho=eos.rho0, vol=dx * dx,
                            kind=KIND_MOVING, group=BOX_GROUP, first_ident=fluid.n + walls.n)
    solid = ParticleSet.concat([walls, box])
    centre = (x0 + 0.5 * length, z0 + 0.5 * height)
    t = layers * dx
    solver = FluidSolver(fluid, solid, options, (-t, -t), (width + t, tank_h + 0.5), group_centres={BOX_GROUP: centre})
    submerged = length * max(min(depth - z0, height), 0.0)
    return BoxInTank(solver, centre, draft, submerged, length, height)


def archimedes_force(area: float, g: float, rho: float = RHO_WATER) -> float:
    """Buoyancy rho g V (N/m) of a submerged area (m^2 per m of span)."""
    return rho * g * area


def box_inertia(length: float, height: float, density: float) -> tuple[float, float]:
    """(mass kg/m, inertia kg m^2/m about the centre) of a uniform box."""
    m = density * length * height
    return m, m * (length ** 2 + height ** 2) / 12.0

