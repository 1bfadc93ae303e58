"""Two phases (water and air): each wall particle's state per phase (fluid.equations.wall_pass),
the probes' view of the phases (fluid.probes), the shared numerics' air parameters
(studies.numerics) and a bit-exact checkpoint of a moving two-phase scene."""
import math

import numpy as np
import pytest

from fluid import FluidOptions, PhaseEOS
from fluid.eos import density_from_pressure
from fluid.particles import KIND_FLUID
from fluid.probes import PhaseEnergy, PhaseMaxSpeed, PressureProbe, SurgeFront, WaveGauge
from studies import dam_break, hydrostatic
from studies.params import ParameterError, resolve
from studies.tank import water_in_box

G = 9.81
DX = 0.02
DEPTH = 0.2
BOX = (0.4, 0.4)
RHO_AIR = 1.29
C_WATER = 10.0 * math.sqrt(G * DEPTH)
RATIO = math.sqrt(1.4 * 1000.0 / (7.0 * RHO_AIR))  # c_air / c_water at equal B (Colagrossi & Landrini 2003)
C_AIR = C_WATER * RATIO


def _options(p_background: float = 0.0, phases: int = 2, wall_pressure: str = "per_phase") -> FluidOptions:
    eos = (PhaseEOS(1000.0, C_WATER, 7.0, p_background), PhaseEOS(RHO_AIR, C_AIR, 1.4, p_background))
    return FluidOptions(dx=DX, phases=eos[:phases], alpha=0.05, delta=0.1, wall_pressure=wall_pressure)


def _box(water=(0.0, 0.0, BOX[0], DEPTH), p_background: float = 0.0, phases: int = 2,
         wall_pressure: str = "per_phase"):
    return water_in_box(_options(p_background, phases, wall_pressure), water, BOX, 3, phases == 2, DEPTH)


def _reach(solver):
    """Per wall particle: has a water neighbour, has an air neighbour (within 2h)."""
    f, w = solver.fluid, solver.solid
    h = solver.opt.h
    d2 = ((w.pos[:, None, :] - f.pos[None, :, :]) ** 2).sum(-1)
    near = d2 < 4.0 * h * h
    return (near & (f.phase[None, :] == 0)).any(1), (near & (f.phase[None, :] == 1)).any(1)


def test_wall_states_per_phase():
    """A closed 0.4 m box, water 0.2 m deep, air above, at rest (hydrostatic start): walls
    that only air reaches carry air's state (rho within 1 % of 1.29, p air's hydrostatic
    rho_air g (lid - z) within 1 %, zero gauge pressure at the lid) and water's default (rho0,
    P_b); walls that only water reaches water's hydrostatic state (with the air's weight); walls beside the interface both, each phase's own
    (a mixed sum would halve water's pressure there and make air's hundreds of times its
    own).  No air state ever takes water's density, also after steps."""
    s = _box()
    nw, na = _reach(s)
    z = s.solid.pos[:, 1]
    n_solid = s.solid.n
    assert s.wall_rho.shape == (n_solid, 2) and s.wall_p.shape == (n_solid, 2)
    assert s.wall_ghost.shape == (n_solid, 2, 2)
    air_only, water_only, both = na & ~nw, nw & ~na, nw & na
    assert air_only.sum() >= 20 and water_only.sum() >= 20 and both.sum() >= 4
    air_weight = RHO_AIR * G * (BOX[1] - DEPTH)
    p_water = air_weight + 1000.0 * G * (DEPTH - z)
    p_air = RHO_AIR * G * (BOX[1] - z)

    assert np.abs(s.wall_rho[air_only, 1] / RHO_AIR - 1.0).max() < 0.01
    assert np.abs(s.wall_p[air_only, 1] / p_air[air_only] - 1.0).max() < 0.01
    assert np.all(s.wall_rho[air_only, 0] == 1000.0) and np.all(s.wall_p[air_only, 0] == 0.0)

    rho_hyd = density_from_pressure(p_water[water_only], s.opt.phases[0])
    assert np.abs(s.wall_rho[water_only, 0] / rho_hyd - 1.0).max() < 1e-4
    assert np.abs(s.wall_p[water_only, 0] / p_water[water_only] - 1.0).max() < 0.01
    assert s.wall_rho[water_only, 0].max() > 1005.0  # the bed: hydrostatic, not rho0
    assert np.all(s.wall_rho[water_only, 1] == RHO_AIR)

    assert np.abs(s.wall_p[both, 0] / p_water[both] - 1.0).max() < 0.01, s.wall_p[both]
    assert np.abs(s.wall_p[both, 1] / p_air[both] - 1.0).max() < 0.01, s.wall_p[both]
    assert np.abs(s.wall_rho[both, 1] / RHO_AIR - 1.0).max() < 0.01
    assert np.abs(s.wall_rho[both, 0] / 1000.0 - 1.0).max() < 0.01

    assert s.wall_rho[:, 1].max() < 1.5
    dt = 0.25 * s.opt.h / C_AIR
    for _ in range(200):
        s.step(dt)
        assert s.wall_rho[:, 1].max() < 1.5
    assert s.wall_rho[:, 0].max() > 1005.0


def test_shared_wall_pressure():
    """wall_pressure = "shared" (Adami et al. 2012): one wall pressure from the neighbours of
    both phases, eq. 8 over all of them (checked here against the sum written out in numpy),
    each phase's density from it by its own eq. 7, so air's wall density stays air's; the
    ghost velocities stay per phase.  In a still box it is the per-phase state wherever one
    phase alone is in reach."""
    from fluid.kernels import cubic_flag, kernel_w

    pb = 30.0
    shared, own = _box(p_background=pb, wall_pressure="shared"), _box(p_background=pb)
    nw, na = _reach(shared)
    both = nw & na
    f, w = shared.fluid, shared.solid
    h = shared.opt.h
    r = w.pos[:, None, :] - f.pos[None, :, :]
    q = np.sqrt((r ** 2).sum(-1)) / h
    kw = np.vectorize(lambda x: kernel_w(x, h, cubic_flag(shared.opt.kernel)))(q)
    kw[q >= 2.0] = 0.0
    reach = nw | na
    p_mean = np.full(w.n, np.nan)
    p_mean[reach] = (kw * (f.p[None, :] + f.rho[None, :] * (-G) * r[:, :, 1])).sum(1)[reach] / kw.sum(1)[reach]
    assert both.sum() >= 4
    for ph in (0, 1):
        assert np.allclose(shared.wall_p[reach, ph], p_mean[reach], rtol=1e-9, atol=1e-9)
        rho = density_from_pressure(shared.wall_p[reach, ph] - pb, shared.opt.phases[ph])
        assert np.allclose(shared.wall_rho[reach, ph], rho, rtol=1e-12)
    only = nw ^ na  # one phase in reach: the same state as per phase for that phase
    for ph, mask in ((0, nw & only), (1, na & only)):
        assert np.allclose(shared.wall_p[mask, ph], own.wall_p[mask, ph], rtol=1e-12)
    assert np.abs(shared.wall_rho[both, 1] / RHO_AIR - 1.0).max() < 0.02  # air's, not water's
    assert not np.allclose(shared.wall_p[both, 1], own.wall_p[both, 1])  # the interface's walls differ
    dt = 0.25 * shared.opt.h / C_AIR
    for _ in range(200):
        shared.step(dt)
    assert shared.wall_rho[:, 1].max() < 1.5 and np.isfinite(shared.fluid.vel).all()


def _water_acc(options, air_velocity):
    """Water particles' accelerations (eq. 4) in the still box of ``options`` with the air given
    a uniform velocity (m/s), the walls' state taken first."""
    s = water_in_box(options, (0.0, 0.0, BOX[0], DEPTH), BOX, 3, True, DEPTH)
    air = s.fluid.phase == 1
    s.fluid.vel[air] = air_velocity
    s._walls()
    s._momentum()
    return s.fluid.acc[~air].copy()


@pytest.mark.parametrize("mu", [None, (1e-3, 1.8e-5)])
def test_viscosity_across_phases(mu):
    """With alpha_across_phases False (and the laminar pair viscosity air's own, "harmonic") the
    water's acceleration hardly depends on how the air moves: air falling at 1 m/s onto the
    still water changes it only through the laminar term's air-sized viscosity; with the
    defaults (eq. 5 across phases, mu_i + mu_j) it drags the water's top rows."""
    from dataclasses import replace

    base = replace(_options(), mu=mu)
    for across, form in ((True, "sum"), (False, "harmonic")):
        opt = replace(base, alpha_across_phases=across, mu_across_phases=form)
        still = _water_acc(opt, (0.0, 0.0))
        moving = _water_acc(opt, (0.0, -1.0))
        change = np.abs(moving - still).max()
        if across:
            assert change > 1e-2, change  # m/s^2
        elif mu is None:
            assert change == 0.0
        else:
            assert 0.0 < change < 1e-4, change


def test_pair_viscosities():
    from fluid.equations import pair_viscosities

    mu = (1e-3, 1.8e-5)
    total = pair_viscosities(mu, "sum")
    harmonic = pair_viscosities(mu, "harmonic")
    assert np.allclose(np.diag(total), [2e-3, 3.6e-5]) and np.allclose(np.diag(harmonic), np.diag(total))
    assert total[0, 1] == total[1, 0] == pytest.approx(1.018e-3)
    assert harmonic[0, 1] == pytest.approx(4 * 1e-3 * 1.8e-5 / 1.018e-3)  # 7.07e-5: air's scale, not water's
    assert np.array_equal(pair_viscosities((0.0, 0.0), "harmonic"), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="^mu_across_phases:"):
        pair_viscosities(mu, "arithmetic")
    with pytest.raises(ValueError, match="^mu_across_phases:"):
        replace_options = FluidOptions(dx=DX, phases=_options().phases, mu_across_phases="mean")
        del replace_options
    with pytest.raises(ValueError, match="^wall_pressure:"):
        FluidOptions(dx=DX, phases=_options().phases, wall_pressure="mixed")


def test_one_phase_keeps_one_wall_state():
    s = _box(phases=1)
    n_solid = s.solid.n
    assert s.wall_rho.shape == (n_solid, 1) and s.wall_p.shape == (n_solid, 1)
    assert s.wall_ghost.shape == (n_solid, 1, 2) and s.wall_mass.shape == (n_solid, 1)
    nw, _ = _reach(s)
    z = s.solid.pos[nw, 1]
    assert np.abs(s.wall_p[nw, 0] / (1000.0 * G * (DEPTH - z)) - 1.0).max() < 0.01
    assert np.array_equal(s.solid.rho, s.wall_rho[:, 0])


def test_wave_gauge_and_front_see_the_water_only():
    """The gauge reads the water's surface (0.2 m), not the lid (0.4 m) under the air; the
    front is the water's largest x (0.19 m), with air out to 0.39 m beside it."""
    s = _box()
    g = WaveGauge("wg", 0.2, 0.0, BOX[1], 0.25 * DX)
    (level,) = g.sample(s)
    assert abs(level - DEPTH) < 0.5 * DX, level
    half = _box(water=(0.0, 0.0, 0.2, DEPTH))
    f = half.fluid
    assert f.pos[f.phase == 1, 0].max() > 0.35 and f.pos[(f.phase == 1) & (f.pos[:, 1] < 0.1), 0].max() > 0.35
    (front,) = SurgeFront("front", 0.1).sample(half)
    assert front == f.pos[f.phase == 0, 0].max() and abs(front - (0.2 - 0.5 * DX)) < 1e-12


def test_phase_max_speed_reads_one_phase():
    s = _box()
    f = s.fluid
    f.vel[:] = 0.0
    water = np.nonzero(f.phase == 0)[0]
    air = np.nonzero(f.phase == 1)[0]
    f.vel[water[3]] = (0.3, -0.4)
    f.vel[air[5]] = (1.2, 0.5)
    assert PhaseMaxSpeed("w", 0).sample(s) == pytest.approx((0.5,), rel=1e-15)
    assert PhaseMaxSpeed("a", 1).sample(s) == pytest.approx((1.3,), rel=1e-15)


def test_phase_energy_sums_one_phase_free_particles():
    """Two particles moving, everything else still: the water's kinetic energy is m |u|^2 / 2 of
    the moving water particle alone (walls moving are left out), its potential sum m g z over the
    water's free particles; the air's likewise."""
    s = _box()
    f = s.fluid
    f.vel[:] = 0.0
    free = f.kind == KIND_FLUID
    water = np.nonzero(free & (f.phase == 0))[0]
    air = np.nonzero(free & (f.phase == 1))[0]
    f.vel[water[3]] = (0.3, -0.4)
    f.vel[air[5]] = (1.2, 0.5)
    f.vel[~free] = (5.0, 5.0)  # walls: not counted
    kin_w, pot_w = PhaseEnergy("w", 0).sample(s)
    kin_a, pot_a = PhaseEnergy("a", 1).sample(s)
    assert kin_w == pytest.approx(0.5 * f.mass[water[3]] * 0.25, rel=1e-14)
    assert kin_a == pytest.approx(0.5 * f.mass[air[5]] * 1.69, rel=1e-14)
    assert pot_w == pytest.approx(G * np.sum(f.mass[water] * f.pos[water, 1]), rel=1e-12)
    assert pot_a == pytest.approx(G * np.sum(f.mass[air] * f.pos[air, 1]), rel=1e-12)
    # the water column's potential is rho g d^2 / 2 per metre of depth, per metre of width BOX[0]
    assert pot_w == pytest.approx(1000.0 * G * DEPTH ** 2 / 2 * BOX[0], rel=0.02)


def test_pressure_probe_reports_gauge_pressure():
    """P_b = 500 Pa in both phases: a probe on the bed reads rho g d (1962 Pa) within 3 %,
    not 500 Pa more; one in the air the air's own small gauge pressure (about -1.3 Pa)."""
    s = _box(p_background=500.0)
    assert np.all(s.pb_t == 500.0)
    assert s.fluid.p.min() > 490.0  # the particles' pressure carries P_b
    (p_bed,) = PressureProbe("bed", 0.2, 0.0).sample(s)
    assert abs(p_bed / (1000.0 * G * DEPTH) - 1.0) < 0.03, p_bed
    (p_air,) = PressureProbe("air", 0.2, 0.3).sample(s)
    assert abs(p_air - RHO_AIR * G * (BOX[1] - 0.3)) < 0.5, p_air


def test_numerics_air_parameters():
    """c_air = c_water sqrt(1.4 rho_w / (7 rho_air)) by default; the fixed dt of two phases is
    the paper's (one-phase) dt divided by that ratio; both phases share P_b."""
    one = resolve(dam_break.Params, {})
    two = resolve(dam_break.Params, {"phases": 2})
    c0 = 10.0 * math.sqrt(G * one.H)
    assert two.air_sound_speed(c0) == pytest.approx(c0 * RATIO, rel=1e-14)
    assert two.sound_speed_ratio == pytest.approx(RATIO, rel=1e-14)
    assert one.sound_speed_ratio == 1.0
    assert two.step == pytest.approx(one.step / RATIO, rel=1e-14)
    opt = two.fluid_options(two.depth_scale)
    water, air = opt.phases
    assert (air.rho0, air.gamma) == (RHO_AIR, 1.4) and air.c0 == pytest.approx(c0 * RATIO, rel=1e-14)
    assert water.p_background == air.p_background == pytest.approx(0.1 * 1000.0 * two.g * two.depth_scale)
    pb = resolve(dam_break.Params, {"phases": 2, "p_background": 300.0}).fluid_options(0.3).phases
    assert pb[0].p_background == pb[1].p_background == 300.0
    assert opt.c_max == air.c0
    assert one.fluid_options(one.depth_scale).phases[0].p_background == 0.0
    given = resolve(dam_break.Params, {"phases": 2, "c_air": 50.0})
    assert given.air_sound_speed(c0) == 50.0
    hyd = resolve(hydrostatic.Params, {"phases": 2, "dt_mode": "fixed", "dt": 1e-5})
    assert hyd.step == 1e-5  # an explicit dt is taken as given


@pytest.mark.parametrize("cls", [dam_break.Params, hydrostatic.Params])
@pytest.mark.parametrize("values, field", [
    ({"phases": 3}, "phases"),
    ({"phases": 0}, "phases"),
    ({"phases": 2, "rho_air": 1000.5}, "rho_air"),  # denser than water: it would not lie above it
    ({"phases": 2, "rho_air": 1500.0}, "rho_air"),
    ({"phases": 2, "rho_air": 0.0}, "rho_air"),
    ({"p_background": 100.0}, "p_background"),
    ({"phases": 2, "p_background": -1.0}, "p_background"),
    ({"phases": 2, "c_air": 0.0}, "c_air"),
    ({"phases": 2, "gamma_air": 0.0}, "gamma_air"),
])
def test_numerics_refuses_bad_air_parameters(cls, values, field):
    with pytest.raises(ParameterError, match=rf"^{field}:"):
        resolve(cls, values)


def _snapshot(solver):
    st = solver.save_state()
    return ({k: (a.dtype, a.shape, a.tobytes()) for k, a in st.arrays.items()},
            dict(st.scalars, next_ident=solver.next_ident))


def _assert_identical(a, b):
    arrays_a, scalars_a = a
    arrays_b, scalars_b = b
    assert arrays_a.keys() == arrays_b.keys()
    differ = [k for k in arrays_a if arrays_a[k] != arrays_b[k]]
    assert not differ, differ
    assert {k: v for k, v in scalars_a.items() if k != "generation"} == \
           {k: v for k, v in scalars_b.items() if k != "generation"}


def test_two_phase_checkpoint_is_bit_exact():
    """A two-phase dam break (water column 0.1 x 0.2 m in the air-filled 0.4 m box), 1000
    steps in: save, 5 steps, restore, 5 steps: every array and scalar identical to the last
    bit; then the same across a neighbour-list rebuild."""
    s = _box(water=(0.0, 0.0, 0.1, DEPTH))
    dt = 0.25 * s.opt.h / C_AIR
    for _ in range(1000):
        s.step(dt)
    assert s.u_max > 0.3  # the column is collapsing
    state = s.save_state()
    for _ in range(5):
        s.step(dt)
    first = _snapshot(s)
    s.restore_state(state)
    for _ in range(5):
        s.step(dt)
    _assert_identical(first, _snapshot(s))
    assert s.wall_rho[:, 1].max() < 1.5

    s.restore_state(state)
    builds = s.nbh.n_builds
    k = 0
    while s.nbh.n_builds == builds:
        s.step(dt)
        k += 1
        assert k < 2000
    for _ in range(3):
        s.step(dt)
    first = _snapshot(s)
    s.restore_state(state)
    assert s.nbh.n_builds == builds
    for _ in range(k + 3):
        s.step(dt)
    _assert_identical(first, _snapshot(s))
