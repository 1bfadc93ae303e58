"""The mirror open boundary (fluid.open_boundary): eqs. 9-11's first-order interpolation at
the mirror points against exact fields, its Shepard fallback, the mirroring, and the buffer
particle lifecycle (Tafuni et al. 2018)."""
import math

import numpy as np
import pytest

from fluid.cells import CellGrid, bin_and_sort
from fluid.geometry import lattice
from fluid.kernels import kernel_w  # numba functions, callable from Python too
from fluid.eos import PhaseEOS
from fluid.open_boundary import (
    DET_MIN_MIRROR, MIRROR_FIRST_ORDER, MODE_EXTRAPOLATE, MODE_PRESCRIBED, MODE_ZERO_GRADIENT, NO_BOUNDARY,
    OpenBoundary, buffer_update_pass, collect_buffers, mirror_interpolate, mirror_points, update_particles,
)
from fluid.particles import KIND_BUFFER, KIND_FLUID

KERNELS = [None, 1]  # Wendland C2, cubic spline (fluid.kernels.cubic_flag)


def _sorted_fluid(pts: np.ndarray, h: float, lo=(-0.2, -0.2), hi=(0.5, 0.5)):
    """The fluid binned by CellGrid cells 2h wide: (grid, sorted positions, start, order)."""
    grid = CellGrid.covering(lo, hi, 2.0 * h)
    n = pts.shape[0]
    cell, order = np.empty(n, np.int64), np.empty(n, np.int64)
    start, fill = np.empty(grid.n_cells + 1, np.int64), np.empty(grid.n_cells, np.int64)
    assert bin_and_sort(pts, grid.x0, grid.z0, grid.size, grid.ncx, grid.ncz, cell, start, order, fill) < 0
    return grid, np.ascontiguousarray(pts[order]), start, order


def _interp(mpos, fluid_pts, dx, h, cubic, field):
    grid, fpos, start, _ = _sorted_fluid(fluid_pts, h)
    vol = np.full(fpos.shape[0], dx * dx)
    return mirror_interpolate(mpos, fpos, vol, field(fpos)[:, None], start, grid, h, cubic)


def _linear(p):
    return 2.0 + 3.0 * p[:, 0] - 5.0 * p[:, 1]


@pytest.mark.parametrize("cubic", KERNELS)
def test_linear_field_exact_at_a_truncated_edge(cubic):
    """Fluid only at x > 0 (lattice dx = 0.01, h = 1.5 dx): mirror points within dx/2 to 2h of
    the edge, their supports cut by it.  Eqs. 9-10 give R and grad R of a linear field to
    1e-10 relative; Shepard's value is off by about 1e-2 at the edge."""
    dx = 0.01
    h = 1.5 * dx
    pts = lattice(0.0, 0.0, 0.2, 0.2, dx)
    m = np.array([[0.005, 0.1], [0.0131, 0.1037], [0.021, 0.0952], [0.0009, 0.107]])
    values, grads, ok = _interp(m, pts, dx, h, cubic, _linear)
    exact = _linear(m)
    assert np.all(ok == MIRROR_FIRST_ORDER)
    assert np.abs(values[:, 0] - exact).max() < 1e-10 * np.abs(exact).max()
    assert np.abs(grads[:, 0, :] - [3.0, -5.0]).max() < 1e-10 * 5.0
    # Shepard at the point dx/2 from the edge: the one-sided support biases it (~ grad R . 0.4 h)
    _, fpos, _, _ = _sorted_fluid(pts, h)
    w = np.array([kernel_w(q, h, cubic) for q in np.hypot(*(m[0] - fpos).T) / h])
    shepard = (_linear(fpos) * w).sum() / w.sum()
    assert abs(shepard - exact[0]) > 5e-3


def _tilted_case(dx: float, cubic, field=None):
    """Fluid on one side of a tilted threshold through (0.15, 0.15), buffer particles of a
    lattice in the layer 2h outside it (|t| < 0.04 m): (boundary, buffer positions, mirror
    points, values, grads, ok) for ``field`` (default R = sin(2x + 1) e^z + x^2)."""
    h = 1.5 * dx
    a = math.radians(25.0)
    b = OpenBoundary((0.15, 0.15), (math.cos(a), math.sin(a)), "outlet", 2.0 * h)
    pts = lattice(0.0, 0.0, 0.3, 0.3, dx) + 0.1234 * dx  # the lattice not aligned with the line
    d = b.signed_distance(pts)
    t = (pts - b.point) @ np.asarray(b.tangent)
    fluid = pts[d >= 0.0]
    buf = pts[(d < 0.0) & (d > -b.width) & (np.abs(t) < 0.04)]
    m = mirror_points(buf, b)
    values, grads, ok = _interp(m, fluid, dx, h, cubic, field or _smooth)
    return b, buf, m, values, grads, ok


def _smooth(p):
    return np.sin(2.0 * p[:, 0] + 1.0) * np.exp(p[:, 1]) + p[:, 0] ** 2


def _quadratic(p):
    return 1.0 + p[:, 0] - p[:, 1] + 4.0 * p[:, 0] ** 2 - 3.0 * p[:, 0] * p[:, 1] + 2.0 * p[:, 1] ** 2


@pytest.mark.parametrize("field", [_quadratic, _smooth])
@pytest.mark.parametrize("cubic", KERNELS)
def test_extrapolated_values_are_second_order(cubic, field):
    """Max error of R_n0 (eqs. 9-11) over the buffer of a tilted boundary (the lattice not
    aligned with it, so the geometry is not self-similar) for a quadratic and a smooth field:
    halving dx divides it by about 4 (observed order > 1.7), twice in a row."""
    errs = []
    for dx in (0.01, 0.005, 0.0025):
        _, buf, m, values, grads, ok = _tilted_case(dx, cubic, field)
        assert np.all(ok == MIRROR_FIRST_ORDER)
        r0 = values[:, 0] + ((buf - m)[:, None, :] * grads).sum(-1)[:, 0]
        errs.append(np.abs(r0 - field(buf)).max())
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert errs[0] < 1e-2
    assert np.all(orders > 1.7), (errs, orders)


# --- buffer_update_pass: the engine's per-step update of the buffer particles -------------

def _tait(rho, rho0, b, gamma):
    return b * ((rho / rho0) ** gamma - 1.0)


def _run_pass(pos, vel, rho, vol, mass, kind, owner, phase, h, cubic, bpoint, bnormal, bmode, bvel, eos,
              p=None, pvol2=None):
    """Sort the arrays by cells 2h wide (as the engine keeps its fluid set), run
    buffer_update_pass on copies and return (sorted inputs, outputs) as dicts by name."""
    grid = CellGrid.covering((-0.2, -0.2), (0.5, 0.5), 2.0 * h)
    n = pos.shape[0]
    cell, order = np.empty(n, np.int64), np.empty(n, np.int64)
    start, fill = np.empty(grid.n_cells + 1, np.int64), np.empty(grid.n_cells, np.int64)
    assert bin_and_sort(pos, grid.x0, grid.z0, grid.size, grid.ncx, grid.ncz, cell, start, order, fill) < 0
    if p is None:
        p = np.full(n, -7.0)
    if pvol2 is None:
        pvol2 = np.full(n, -9.0)
    inp = {k: np.ascontiguousarray(a[order]) for k, a in dict(pos=pos, vel=vel, rho=rho, vol=vol, mass=mass,
                                                               kind=kind, owner=owner, phase=phase, p=p,
                                                               pvol2=pvol2).items()}
    out = {k: a.copy() for k, a in inp.items()}
    rho0_t, b_t, gamma_t, pb_t = (np.array([getattr(e, k) for e in eos], dtype=np.float64)
                                  for k in ("rho0", "B", "gamma", "p_background"))
    bidx = np.empty(n, np.int64)
    count = collect_buffers(out["kind"], bidx)
    assert np.array_equal(bidx[:count], np.nonzero(out["kind"] == KIND_BUFFER)[0])
    buffer_update_pass(bidx[:count], out["pos"], out["vel"], out["rho"], out["vol"], out["mass"], out["kind"], out["owner"],
                       out["phase"], start, grid.x0, grid.z0, grid.size, grid.ncx, grid.ncz, h, cubic,
                       np.asarray(bpoint, np.float64).reshape(-1, 2), np.asarray(bnormal, np.float64).reshape(-1, 2),
                       np.asarray(bmode, np.int8).reshape(-1, 2), np.asarray(bvel, np.float64).reshape(-1, 2),
                       rho0_t, b_t, gamma_t, pb_t, out["p"], out["pvol2"])
    return inp, out


EOS_2 = (PhaseEOS(1000.0, 20.0, 7.0, 500.0), PhaseEOS(1.29, 250.0, 1.4, 500.0))
WATER_RHO = (1000.0, 20.0, -50.0)  # rho = a + b x + c z (kg/m^3)
WATER_U = (0.3, 0.0, -2.0)
WATER_W = (-0.1, 1.5, 0.5)
AIR_RHO = (1.29, 0.5, -0.2)
AIR_U = (-0.4, 3.0, 1.0)
AIR_W = (0.2, -1.0, 2.5)


def _lin(c, p):
    return c[0] + c[1] * p[:, 0] + c[2] * p[:, 1]


def _two_phase_buffer_case(dx):
    """A tilted threshold through (0.15, 0.15) (25 degrees), water on a lattice not aligned
    with it and air on the lattice offset by (dx/2, dx/2), both filling the fluid side; a
    buffer particle of each phase at every lattice point of the layer 2h outside it
    (|t| < 0.04 m).  Each phase has its own linear density and velocity field, the volumes
    vary by +-20 %; the buffers start at values far from the answer.  Returns the
    boundary and the unsorted arrays."""
    h = 1.5 * dx
    a = math.radians(25.0)
    b = OpenBoundary((0.15, 0.15), (math.cos(a), math.sin(a)), "outlet", 2.0 * h)
    pos, phase, kind = [], [], []
    for ph, shift in ((0, 0.1234 * dx), (1, 0.6234 * dx)):
        pts = lattice(0.0, 0.0, 0.3, 0.3, dx) + shift
        d = b.signed_distance(pts)
        t = (pts - b.point) @ np.asarray(b.tangent)
        fl = pts[d >= 0.0]
        bu = pts[(d < 0.0) & (d > -b.width) & (np.abs(t) < 0.04)]
        pos += [fl, bu]
        phase += [np.full(len(fl), ph), np.full(len(bu), ph)]
        kind += [np.full(len(fl), KIND_FLUID), np.full(len(bu), KIND_BUFFER)]
    pos = np.vstack(pos)
    phase = np.concatenate(phase).astype(np.int8)
    kind = np.concatenate(kind).astype(np.int8)
    n = len(pos)
    water, buf = phase == 0, kind == KIND_BUFFER
    rho = np.where(water, _lin(WATER_RHO, pos), _lin(AIR_RHO, pos))
    vel = np.column_stack([np.where(water, _lin(WATER_U, pos), _lin(AIR_U, pos)),
                           np.where(water, _lin(WATER_W, pos), _lin(AIR_W, pos))])
    rho[buf] = np.where(water[buf], 1234.0, 2.5)  # old values: far from the answer
    vel[buf] = (9.0, -9.0)
    vol = dx * dx * (1.0 + 0.2 * np.sin(37.0 * pos[:, 0] + 11.0 * pos[:, 1]))
    mass = np.where(water, 1000.0, 1.29) * dx * dx
    owner = np.where(buf, 0, NO_BOUNDARY).astype(np.int32)
    return b, dict(pos=pos, vel=vel, rho=rho, vol=vol, mass=mass, kind=kind, owner=owner, phase=phase), n


@pytest.mark.parametrize("cubic", KERNELS)
def test_buffer_update_pass_modes_on_linear_fields(cubic):
    """buffer_update_pass (eqs. 9-11) on hand-built, cell-sorted arrays of two phases, each
    with linear fields: "extrapolate" gives each buffer particle its phase's exact density and
    velocity at its own position (the other phase's particles, interleaved, do not enter);
    "zero_gradient" gives the exact values at the mirror point (R_m); "prescribed" velocity
    gives bvel, prescribed density the phase's rho0.  p = eq. 7 + P_b, V = m / rho, p V^2;
    no NaN; fluid particles untouched to the last bit."""
    dx = 0.01
    h = 1.5 * dx
    b, arrays, n = _two_phase_buffer_case(dx)
    E, Z, P = MODE_EXTRAPOLATE, MODE_ZERO_GRADIENT, MODE_PRESCRIBED
    bvel = (0.7, -0.3)
    results = {}
    for modes in ((E, E), (Z, Z), (P, P), (P, E), (E, P)):
        inp, out = _run_pass(**arrays, h=h, cubic=cubic, bpoint=b.point, bnormal=b.normal, bmode=modes, bvel=bvel,
                             eos=EOS_2)
        results[modes] = out
        buf = inp["kind"] == KIND_BUFFER
        fl = ~buf
        assert buf.sum() > 40 and (inp["phase"][buf] == 1).sum() > 20  # both phases have buffers
        for k in inp:
            assert inp[k][fl].tobytes() == out[k][fl].tobytes(), k  # fluid untouched
        for k in ("rho", "vel", "p", "vol", "pvol2"):
            assert np.all(np.isfinite(out[k][buf])), k
        x = inp["pos"][buf]
        m = mirror_points(x, b)
        water = inp["phase"][buf] == 0
        at = {E: x, Z: m}
        vm, dm = modes
        if dm == P:
            rho_exp = np.where(water, 1000.0, 1.29)
            assert np.array_equal(out["rho"][buf], rho_exp)
        else:
            rho_exp = np.where(water, _lin(WATER_RHO, at[dm]), _lin(AIR_RHO, at[dm]))
            err = np.abs(out["rho"][buf] - rho_exp)
            assert err[water].max() < 1e-9 and err[~water].max() < 1e-12, (modes, err.max())
        if vm == P:
            assert np.all(out["vel"][buf] == bvel)
        else:
            u_exp = np.where(water, _lin(WATER_U, at[vm]), _lin(AIR_U, at[vm]))
            w_exp = np.where(water, _lin(WATER_W, at[vm]), _lin(AIR_W, at[vm]))
            assert np.abs(out["vel"][buf, 0] - u_exp).max() < 1e-11, modes
            assert np.abs(out["vel"][buf, 1] - w_exp).max() < 1e-11, modes
        ph = inp["phase"][buf]
        rho0 = np.array([1000.0, 1.29])[ph]
        bb = np.array([e.B for e in EOS_2])[ph]
        gam = np.array([7.0, 1.4])[ph]
        r = out["rho"][buf]
        p_exp = _tait(r, rho0, bb, gam) + 500.0
        v_exp = inp["mass"][buf] / r
        assert np.allclose(out["p"][buf], p_exp, rtol=1e-12, atol=1e-9)
        assert np.allclose(out["vol"][buf], v_exp, rtol=1e-14, atol=0)
        assert np.allclose(out["pvol2"][buf], p_exp * v_exp ** 2, rtol=1e-12, atol=0)
    # the Taylor term of eq. 11 matters for these gradients: extrapolated != R_m
    buf = results[(E, E)]["kind"] == KIND_BUFFER
    assert np.abs(results[(E, E)]["rho"][buf] - results[(Z, Z)]["rho"][buf]).max() > 0.1
    assert np.abs(results[(E, E)]["vel"][buf] - results[(Z, Z)]["vel"][buf]).max() > 0.01


@pytest.mark.parametrize("cubic", KERNELS)
def test_buffer_update_pass_near_singular_falls_back_to_shepard(cubic):
    """Buffer particles (threshold x = 0.07, normal +x) whose mirror point has two fluid
    neighbours (det = 0), one, or none in reach: Shepard's sum R V W / sum V W with zero
    gradient (also under "extrapolate"), no NaN; with none, every value of the particle
    (rho, velocity, p, V, p V^2) stays as it was."""
    dx = 0.01
    h = 1.5 * dx
    fl = np.array([[0.10, 0.10], [0.11, 0.105], [0.3, 0.3]])
    bu = np.array([[0.036, 0.098], [-0.06, 0.1], [-0.155, 0.3]])  # mirrors (0.104, 0.098), (0.2, 0.1), (0.295, 0.3)
    pos = np.vstack([fl, bu])
    n = len(pos)
    kind = np.array([KIND_FLUID] * 3 + [KIND_BUFFER] * 3, np.int8)
    owner = np.array([NO_BOUNDARY] * 3 + [0] * 3, np.int32)
    phase = np.zeros(n, np.int8)
    rho = np.concatenate([_lin(WATER_RHO, fl), [1111.0, 1112.0, 1113.0]])
    vel = np.column_stack([_lin(WATER_U, pos), _lin(WATER_W, pos)])
    vel[3:] = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]
    vol = np.array([1.0e-4, 1.7e-4, 0.8e-4, 1e-4, 1e-4, 1e-4])
    mass = 1000.0 * np.full(n, 1e-4)
    p0 = np.arange(n, dtype=np.float64) + 0.5
    q0 = np.arange(n, dtype=np.float64) + 0.25
    eos = (PhaseEOS(1000.0, 20.0),)
    inp, out = _run_pass(pos, vel, rho, vol, mass, kind, owner, phase, h, cubic, (0.07, 0.0), (1.0, 0.0),
                         (MODE_EXTRAPOLATE, MODE_EXTRAPOLATE), (0.0, 0.0), eos, p=p0, pvol2=q0)
    for k in ("rho", "vel", "p", "vol", "pvol2"):
        assert np.all(np.isfinite(out[k])), k
    row = {tuple(inp["pos"][i]): i for i in range(n)}
    a, none, one = (row[tuple(p)] for p in bu)

    def shepard(m, idx):
        w = np.array([kernel_w(np.hypot(*(m - fl[j])) / h, h, cubic) * vol[j] for j in idx])
        vals = np.column_stack([rho[idx], vel[idx]])
        return (vals * w[:, None]).sum(0) / w.sum()

    two = shepard(np.array([0.104, 0.098]), [0, 1])
    assert abs(two[0] - _lin(WATER_RHO, np.array([[0.104, 0.098]]))[0]) > 1e-3  # Shepard is not the exact value
    assert out["rho"][a] == pytest.approx(two[0], rel=1e-13)
    assert out["vel"][a] == pytest.approx(two[1:], rel=1e-12)
    single = shepard(np.array([0.295, 0.3]), [2])
    assert out["rho"][one] == pytest.approx(single[0], rel=1e-14)
    assert out["vel"][one] == pytest.approx(single[1:], rel=1e-12)
    assert out["p"][a] == pytest.approx(_tait(out["rho"][a], 1000.0, eos[0].B, 7.0), rel=1e-12)
    assert out["vol"][a] == pytest.approx(1e-1 / out["rho"][a], rel=1e-14)
    for k in ("rho", "vel", "p", "vol", "pvol2"):  # nothing in reach: unchanged
        assert inp[k][none].tobytes() == out[k][none].tobytes(), k
    assert 0 < DET_MIN_MIRROR < 0.03  # below the det of a support cut at the mirror point itself


def test_mirror_points_tilted_round_trip():
    rng = np.random.default_rng(3)
    a = math.radians(-37.0)
    b = OpenBoundary((0.3, -0.1), (math.cos(a), math.sin(a)), "outlet", 0.03)
    p = rng.uniform(-1.0, 1.0, size=(200, 2))
    m = mirror_points(p, b)
    assert np.allclose(mirror_points(m, b), p, atol=1e-14, rtol=0)
    assert np.allclose(b.signed_distance(m), -b.signed_distance(p), atol=1e-14)
    tang = np.asarray(b.tangent)
    assert np.allclose((m - p) @ tang, 0.0, atol=1e-14)  # along the normal only
    assert np.allclose(b.signed_distance(0.5 * (m + p)), 0.0, atol=1e-14)  # midpoint on the line


# --- lifecycle ---------------------------------------------------------------------------

def _channel(dx: float, cap: int, length: float = 0.2, height: float = 0.05):
    """Inlet at x = 0 (normal +x), outlet at x = length (normal -x), both 3 dx thick, fluid
    between: capacity arrays (pos, kind, owner, ident, vel) and the active count."""
    width = 3 * dx
    inlet = OpenBoundary((0.0, 0.0), (1.0, 0.0), "inlet", width, velocity=(0.5, 0.0))
    outlet = OpenBoundary((length, 0.0), (-1.0, 0.0), "outlet", width)
    fluid = lattice(0.0, 0.0, length, height, dx)
    buf = lattice(-width, 0.0, 0.0, height, dx)
    n = len(fluid) + len(buf)
    pos = np.zeros((cap, 2))
    pos[:n] = np.vstack([buf, fluid])
    kind = np.full(cap, -1, np.int8)
    kind[:n] = KIND_FLUID
    kind[:len(buf)] = KIND_BUFFER
    owner = np.full(cap, NO_BOUNDARY, np.int32)
    owner[:len(buf)] = 0
    ident = np.full(cap, -1, np.int64)
    ident[:n] = np.arange(n)
    vel = np.zeros((cap, 2))
    vel[:n] = (0.5, 0.0)
    return (inlet, outlet), pos, kind, owner, ident, vel, n


def test_inlet_keeps_its_buffer_full_and_outlet_deletes():
    """Everything advected at the inlet velocity for 300 steps of 0.3 dx: the inlet buffer
    count never changes, exactly one particle is created per particle entering, ids stay
    unique, the outlet buffer fills and deletes what passes its outer edge, and the total
    number of particles ends where it started."""
    dx = 0.01
    bnds, pos, kind, owner, ident, vel, n = _channel(dx, cap=2000)
    n_in = int(np.count_nonzero(owner[:n] == 0))
    n_start, next_id, dt = n, n, 0.3 * dx / 0.5
    total = {"created": 0, "deleted": 0}
    for _ in range(300):
        pos[:n] += vel[:n] * dt
        entering = int(np.count_nonzero((kind[:n] == KIND_BUFFER) & (owner[:n] == 0) & (pos[:n, 0] >= 0.0)))
        step = update_particles(pos, kind, owner, ident, n, next_id, bnds, extra=(vel,))
        assert step.created == entering
        assert step.next_id == next_id + step.created
        n, next_id = step.n_active, step.next_id
        total["created"] += step.created
        total["deleted"] += step.deleted
        assert np.count_nonzero((kind[:n] == KIND_BUFFER) & (owner[:n] == 0)) == n_in
        assert np.unique(ident[:n]).size == n
        d_in = pos[:n, 0]
        d_out = 0.2 - pos[:n, 0]
        assert np.all(d_in[owner[:n] == 0] < 0) and np.all(d_in[owner[:n] == 0] >= -3 * dx - 1e-12)
        assert np.all(d_out[owner[:n] == 1] < 0) and np.all(d_out[owner[:n] == 1] >= -3 * dx)
        assert np.all((kind[:n] == KIND_FLUID) == (owner[:n] == NO_BOUNDARY))
    assert total["created"] == 90 * 5 and total["deleted"] > 0  # 90 dx through 5 rows
    # steady throughput: particles per row created = deleted up to the outlet buffer's fill
    assert abs(n - n_start) <= 5 * 3
    assert np.count_nonzero(owner[:n] == 1) > 0


def test_outlet_deletes_beyond_its_outer_edge_stably():
    dx = 0.01
    bnds, pos, kind, owner, ident, vel, n = _channel(dx, cap=400)
    out = bnds[1]
    # two particles into the outlet buffer, one past its outer edge
    k = [n - 1, n - 2, n - 3]
    kind[k] = KIND_BUFFER
    owner[k] = 1
    pos[k[0], 0] = 0.2 + out.width + 1e-6  # beyond: deleted
    pos[k[1], 0] = 0.2 + 0.5 * out.width  # inside the buffer: kept
    pos[k[2], 0] = 0.2 + out.width - 1e-9  # just inside: kept
    before = ident[:n].copy()
    step = update_particles(pos, kind, owner, ident, n, n, bnds)
    assert (step.deleted, step.created, step.converted, step.n_active) == (1, 0, 0, n - 1)
    assert np.array_equal(ident[:n - 1], before[before != before[k[0]]])  # order kept


def test_fluid_crossing_the_outlet_becomes_buffer():
    dx = 0.01
    bnds, pos, kind, owner, ident, vel, n = _channel(dx, cap=400)
    i = n - 1  # a fluid particle of the last column
    assert kind[i] == KIND_FLUID
    pos[i, 0] = 0.2 + 0.1 * dx
    step = update_particles(pos, kind, owner, ident, n, n, bnds)
    assert (step.converted, step.created, step.deleted, step.n_active) == (1, 0, 0, n)
    assert kind[i] == KIND_BUFFER and owner[i] == 1


def test_capacity_overflow_names_the_capacity_and_changes_nothing():
    dx = 0.01
    bnds, pos, kind, owner, ident, vel, n = _channel(dx, cap=1000)
    pos, kind, owner, ident, vel = pos[:n], kind[:n], owner[:n], ident[:n], vel[:n]  # capacity = n: full
    pos[0, 0] = 0.001  # an inlet buffer particle enters: one to create
    snap = [a.copy() for a in (pos, kind, owner, ident, vel)]
    with pytest.raises(ValueError, match=rf"capacity.*{n}"):
        update_particles(pos, kind, owner, ident, n, n, bnds, extra=(vel,))
    assert all(np.array_equal(a, b) for a, b in zip((pos, kind, owner, ident, vel), snap))


@pytest.mark.parametrize("kwargs, field", [
    (dict(normal=(1.0, 1.0)), "normal"),
    (dict(normal=(0.0, 0.0)), "normal"),
    (dict(point=(0.0, math.nan)), "point"),
    (dict(kind="wall"), "kind"),
    (dict(width=0.0), "width"),
    (dict(width=-0.01), "width"),
    (dict(velocity=None), "velocity"),
    (dict(velocity=(1.0, 2.0, 3.0)), "velocity"),
    (dict(velocity_mode="extrapolate"), "velocity_mode"),
    (dict(density_mode="fixed"), "density_mode"),  # "prescribed" is a density mode (rho0) now
    (dict(half_length=0.0), "half_length"),
])
def test_bad_boundary_inputs_name_the_field(kwargs, field):
    base = dict(point=(0.0, 0.0), normal=(1.0, 0.0), kind="inlet", width=0.03, velocity=(0.5, 0.0))
    base.update(kwargs)
    with pytest.raises(ValueError, match=rf"^{field}:"):
        OpenBoundary(**base)


def test_outlet_rejects_a_velocity_it_would_ignore_and_callable_checked():
    with pytest.raises(ValueError, match="^velocity:"):
        OpenBoundary((0.0, 0.0), (1.0, 0.0), "outlet", 0.03, velocity=(1.0, 0.0))
    b = OpenBoundary((0.0, 0.0), (1.0, 0.0), "inlet", 0.03, velocity=lambda t: (t, math.nan))
    with pytest.raises(ValueError, match="^velocity"):
        b.velocity_at(1.0)


def test_far_field_keeps_its_buffer_full_and_drops_what_drifts_past_its_ends():
    """A far-field top (z = 0.1, normal -z, segment |x - 0.1| <= 0.1): a buffer particle drawn
    into the domain becomes fluid and a new one takes its place 3 dx above; one that drifted
    beyond the segment's end (by more than the width) is deleted; one inside is kept."""
    dx = 0.01
    width = 3 * dx
    top = OpenBoundary((0.1, 0.1), (0.0, -1.0), "far_field", width, half_length=0.1)
    cap = 10
    pos = np.zeros((cap, 2))
    pos[:3] = [[0.05, 0.099], [0.35, 0.11], [0.15, 0.115]]  # entered, drifted past x = 0.2 + width, inside
    kind = np.full(cap, KIND_BUFFER, np.int8)
    owner = np.zeros(cap, np.int32)
    ident = np.arange(cap, dtype=np.int64)
    step = update_particles(pos, kind, owner, ident, 3, 3, [top])
    assert (step.created, step.deleted, step.n_active, step.next_id) == (1, 1, 3, 4)
    assert kind[0] == KIND_FLUID and kind[1] == KIND_BUFFER and kind[2] == KIND_BUFFER
    assert pos[1] == pytest.approx([0.15, 0.115]) and pos[2] == pytest.approx([0.05, 0.099 + width])
    assert ident[2] == 3 and owner[2] == 0
