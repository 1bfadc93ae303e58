"""The single-precision option (FluidOptions.precision): which arrays it stores in float32,
and that a run in it follows the double-precision run (the plate-in-a-dam-break scene of
test_fluid_state, 400 steps with two neighbour-list rebuilds at least)."""
import numpy as np
import pytest

from fluid.particles import SINGLE_FIELDS
from tests.test_fluid_state import _dam_break, _motion


def _run(precision: str, steps: int = 400):
    solver = _dam_break(precision=precision)
    motion = _motion(0.0)
    for _ in range(steps):
        solver.step(3e-4, motion)
    order = np.argsort(solver.fluid.ident)
    return solver, solver.fluid.pos[order], solver.fluid.vel[order].astype(np.float64), solver.fluid.p[order]


def test_single_precision_stores_the_rates_in_float32():
    solver = _dam_break(precision="single")
    f = solver.fluid
    assert all(getattr(f, name).dtype == np.float32 for name in SINGLE_FIELDS)
    assert f.pos.dtype == f.rho.dtype == f.mass.dtype == np.float64  # integrated in double: see FluidOptions
    assert solver.rho_grad.dtype == np.float32  # the Antuono gradient of this scene
    assert solver.solid.vel.dtype == np.float64


def test_single_precision_follows_double():
    """After 400 steps (0.12 s, the column falling and the plate rising through it) every
    particle is within 1e-4 dx of where the double-precision run puts it, and the velocity
    and pressure fields agree to 1e-4 of their largest values (3e-6 dx, 2e-6 and 2e-6
    measured): float32 storage rounds at 6e-8, which this flow amplifies about 50 times in
    400 steps."""
    s_d, pos_d, vel_d, p_d = _run("double")
    s_s, pos_s, vel_s, p_s = _run("single")
    assert s_d.nbh.n_builds >= 3
    dx = s_d.opt.dx
    err_pos = np.abs(pos_s - pos_d).max() / dx
    err_vel = np.abs(vel_s - vel_d).max() / np.abs(vel_d).max()
    err_p = np.abs(p_s - p_d).max() / np.abs(p_d).max()
    print(f"single against double after 400 steps: position {err_pos:.2e} dx, velocity {err_vel:.2e}, "
          f"pressure {err_p:.2e} of the largest")
    assert err_pos < 1e-4 and err_vel < 1e-4 and err_p < 1e-4
    assert err_pos > 0  # single precision did change the run (the option is not a no-op)


def test_bad_precision_is_named():
    with pytest.raises(ValueError, match="precision"):
        _dam_break(precision="half")


@pytest.mark.parametrize("values, field", [
    ({"precision": "half"}, "precision"),
    ({"skin": 0.0}, "skin"),
    ({"skin": 1.5}, "skin"),
])
def test_numerics_refuses_bad_engine_options(values, field):
    from studies import dam_break
    from studies.params import ParameterError, resolve
    with pytest.raises(ParameterError, match=rf"^{field}:"):
        resolve(dam_break.Params, values)


def test_speed_options_reach_the_engine():
    """precision and skin set on a study (``--set``) are the engine's options; skin left out
    is the engine's default."""
    from studies import dam_break
    from studies.params import resolve
    p = resolve(dam_break.Params, {"precision": "single", "skin": 0.2})
    opt = p.fluid_options(p.depth_scale)
    assert opt.precision == "single" and opt.skin == 0.2
    from fluid.options import FluidOptions
    assert resolve(dam_break.Params, {}).fluid_options(p.depth_scale).skin == FluidOptions.__dataclass_fields__[
        "skin"].default
