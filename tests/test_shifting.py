"""Particle shifting (Lind et al. 2012): no shift on a regular lattice, a disordered one
becomes more regular, a free surface's particles shift only along it, bad coefficients are
refused."""
import numpy as np
import pytest
from scipy.spatial import cKDTree

from fluid import KIND_FLUID, FluidOptions, FluidSolver, ParticleSet, PhaseEOS
from fluid.geometry import lattice
from studies.params import ParameterError, resolve
from studies import dam_break, cylinder

DX = 0.01
BOX = 0.2


def _periodic_flow(jitter: float, shifting: float | None, seed: int = 1, surface: float | None = None) -> FluidSolver:
    """A uniform stream of 1 m/s through a box periodic in x, with free surfaces at its top and bottom
    (no gravity, no walls)."""
    pts = lattice(0.0, 0.0, BOX, BOX, DX)
    rng = np.random.default_rng(seed)
    pts = pts + rng.uniform(-jitter, jitter, pts.shape) * DX
    opt = FluidOptions(dx=DX, phases=(PhaseEOS(1000.0, 20.0),), gravity=(0.0, 0.0), delta=0.1,
                       periodic_x=(0.0, BOX), shifting=shifting, shifting_surface=surface)
    fluid = ParticleSet.build(pts, rho=1000.0, vol=DX * DX, kind=KIND_FLUID, vel=np.tile([1.0, 0.0], (len(pts), 1)))
    return FluidSolver(fluid, ParticleSet.empty(), opt, (-0.1, -0.5), (BOX + 0.1, BOX + 0.5))


def _spread(solver: FluidSolver) -> float:
    """Relative spread of the nearest-neighbour distances of the particles away from the top and bottom."""
    p = solver.fluid.pos
    inner = (p[:, 1] > 0.05) & (p[:, 1] < BOX - 0.05)
    d, _ = cKDTree(np.column_stack([p[:, 0] % BOX, p[:, 1]]), boxsize=None).query(p[inner], k=2)
    return float(np.std(d[:, 1]) / np.mean(d[:, 1]))


def test_no_shift_on_a_regular_lattice():
    s = _periodic_flow(0.0, 2.0)
    s.step(1e-4)
    inner = (s.fluid.pos[:, 1] > 3 * DX) & (s.fluid.pos[:, 1] < BOX - 3 * DX)
    assert np.abs(s.shift[inner]).max() < 1e-12


def test_shifting_regularises_a_disordered_lattice():
    spreads = {}
    for a in (None, 2.0):
        s = _periodic_flow(0.2, a)
        for _ in range(200):
            s.step(1e-4)
        spreads[a] = _spread(s)
    assert spreads[2.0] < 0.8 * spreads[None], spreads


def test_free_surface_particles_shift_only_along_the_surface():
    """Without the free-surface treatment the top and bottom rows (half a support empty) shift
    outwards, by the concentration's fall at the surface; with it (div r < 1.5) their shift
    along the surface normal is gone while the interior's shift is unchanged."""
    shifts = {}
    for surface in (None, 1.5):
        s = _periodic_flow(0.2, 2.0, surface=surface)
        s.step(1e-4)
        shifts[surface] = (s.fluid.pos[:, 1].copy(), s.shift.copy())
    z, plain = shifts[None]
    _, treated = shifts[1.5]
    top, bottom = z > BOX - 1.5 * DX, z < 0.5 * DX
    inner = (z > 4 * DX) & (z < BOX - 4 * DX)
    out_plain = np.mean(plain[top, 1]) - np.mean(plain[bottom, 1])  # outwards at both surfaces: > 0
    out_treated = np.mean(treated[top, 1]) - np.mean(treated[bottom, 1])
    print(f"outward shift of the surface rows: {out_plain:.3e} m plain, {out_treated:.3e} m treated")
    assert out_plain > 0
    assert abs(out_treated) < 0.05 * out_plain
    assert np.abs(treated[top, 0]).max() > 0  # still shifted along the surface
    np.testing.assert_allclose(treated[inner], plain[inner], rtol=1e-9, atol=1e-18)  # summed in another order


def test_shifting_with_a_free_surface_keeps_it_in_place():
    """200 steps of the disordered stream: with the free-surface treatment its top stays within
    half a spacing of where it was; without it the surface rows drift outwards further."""
    rise = {}
    for surface in (None, 1.5):
        s = _periodic_flow(0.2, 2.0, surface=surface)
        top0 = np.sort(s.fluid.pos[:, 1])[-20:].mean()
        for _ in range(200):
            s.step(1e-4)
        rise[surface] = np.sort(s.fluid.pos[:, 1])[-20:].mean() - top0
    print(f"rise of the surface (m): {rise}")
    assert abs(rise[1.5]) < 0.5 * DX
    assert rise[None] > 2 * abs(rise[1.5])


def test_bad_shifting_is_refused():
    with pytest.raises(ValueError, match="^shifting"):
        FluidOptions(dx=DX, phases=(PhaseEOS(1000.0, 20.0),), shifting=-1.0)
    with pytest.raises(ValueError, match="^shifting_surface"):
        FluidOptions(dx=DX, phases=(PhaseEOS(1000.0, 20.0),), shifting=2.0, shifting_surface=2.5)
    assert resolve(cylinder.Params, {}).shifting == 2.0


def test_studies_with_a_free_surface_shift_with_the_surface_treatment():
    assert resolve(dam_break.Params, {"shifting": 2.0}).shifting_surface == 1.5
    assert resolve(dam_break.Params, {"shifting": 2.0, "phases": 2}).shifting_surface is None
    assert resolve(dam_break.Params, {}).shifting_surface is None
    assert resolve(cylinder.Params, {}).shifting_surface is None
