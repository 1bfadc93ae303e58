"""How walls act on the fluid's shear (FluidOptions.wall_shear), against Stokes' first
problem (Stokes 1851; Rayleigh 1911): a stream U over a wall at rest, periodic in x,
no gravity, free top; with the no-slip in the laminar term u(z, t) = U erf(z / (2 sqrt(nu t)))."""
import math

import numpy as np
import pytest
from scipy.special import erf

from fluid import KIND_FLUID, KIND_WALL, FluidOptions, FluidSolver, ParticleSet, PhaseEOS
from fluid.geometry import lattice

RHO, U = 1000.0, 0.01
DX = 0.002
PERIOD, DEPTH = 20 * DX, 30 * DX


def _stream_over_wall(wall_shear: str, alpha: float | None, nu: float | None) -> FluidSolver:
    opt = FluidOptions(dx=DX, phases=(PhaseEOS(RHO, 100 * U),), gravity=(0.0, 0.0), alpha=alpha,
                       mu=None if nu is None else (nu * RHO,), wall_shear=wall_shear, periodic_x=(0.0, PERIOD))
    start = lattice(0.0, 0.0, PERIOD, DEPTH, DX)
    vel = np.column_stack([np.full(start.shape[0], U), np.zeros(start.shape[0])])
    fluid = ParticleSet.build(start, rho=RHO, vol=DX * DX, kind=KIND_FLUID, vel=vel)
    solid = ParticleSet.build(lattice(0.0, -3 * DX, PERIOD, 0.0, DX), rho=RHO, vol=DX * DX, kind=KIND_WALL,
                              first_ident=fluid.n)
    return FluidSolver(fluid, solid, opt, (0.0, -4 * DX), (PERIOD, 2 * DEPTH))


def _run(solver: FluidSolver, t_end: float) -> None:
    dt = solver.opt.max_stable_dt(U)
    while solver.t < t_end - 1e-12:
        solver.step(min(dt, t_end - solver.t))


def test_laminar_no_slip_matches_stokes_first_problem():
    nu, t_end = 1e-4, 0.5
    solver = _stream_over_wall("laminar", alpha=None, nu=nu)
    _run(solver, t_end)
    z = solver.fluid.pos[:, 1]
    exact = U * erf(z / (2 * math.sqrt(nu * solver.t)))
    err = np.abs(solver.fluid.vel[:, 0] - exact).max() / U
    print(f"Stokes' first problem, {math.sqrt(nu * t_end) / DX:.1f} dx of diffusion length: "
          f"max |u - u_exact| / U = {err:.4f}")
    assert err < 0.03
    # the wall's drag: the layer lost 2 U sqrt(nu t / pi) per unit width (Rayleigh)
    loss = U - float(solver.fluid.vel[:, 0].mean())
    assert loss == pytest.approx(2 * U * math.sqrt(nu * solver.t / math.pi) / DEPTH, rel=0.05)


def test_laminar_wall_shear_leaves_artificial_viscosity_to_the_fluid():
    """A uniform stream has no shear inside: with wall_shear 'laminar' the artificial
    viscosity does not act against the wall, only the physical viscosity does, so
    the stream with alpha set slows exactly as the one without."""
    nu, t_end = 1e-6, 0.2
    with_alpha = _stream_over_wall("laminar", alpha=0.05, nu=nu)
    without = _stream_over_wall("laminar", alpha=None, nu=nu)
    for s in (with_alpha, without):
        _run(s, t_end)
    loss = [U - float(s.fluid.vel[:, 0].mean()) for s in (with_alpha, without)]
    print(f"momentum loss / U: laminar+alpha {loss[0] / U:.2e}, laminar {loss[1] / U:.2e}")
    assert loss[1] > 0
    assert loss[0] == pytest.approx(loss[1], rel=0.05)


def test_free_slip_exerts_no_shear():
    """Only the wall's pressure acts: the stream keeps its momentum (to the small
    ripple of passing over the wall's lattice) where the laminar wall slows it."""
    slip = _stream_over_wall("none", alpha=0.05, nu=1e-4)
    no_slip = _stream_over_wall("laminar", alpha=0.05, nu=1e-4)
    for s in (slip, no_slip):
        _run(s, 0.2)
    loss_slip = abs(U - float(slip.fluid.vel[:, 0].mean()))
    loss_no_slip = U - float(no_slip.fluid.vel[:, 0].mean())
    print(f"momentum loss / U: free slip {loss_slip / U:.2e}, no-slip {loss_no_slip / U:.2e}")
    assert loss_slip < 1e-4 * loss_no_slip
    assert np.abs(slip.fluid.vel[:, 0] - U).max() < 1e-4 * U


def test_laminar_wall_shear_needs_a_viscosity():
    with pytest.raises(ValueError, match="wall_shear"):
        FluidOptions(dx=DX, phases=(PhaseEOS(RHO, 1.0),), wall_shear="laminar")
    with pytest.raises(ValueError, match="wall_shear"):
        FluidOptions(dx=DX, phases=(PhaseEOS(RHO, 1.0),), wall_shear="slip")
    with pytest.raises(ValueError, match="wall_shear: 'artificial' was removed"):
        FluidOptions(dx=DX, phases=(PhaseEOS(RHO, 1.0),), wall_shear="artificial")
