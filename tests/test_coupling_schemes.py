"""Coupling schemes on a fluid whose load is known: a spring (and an added mass) on a body.

The explicit scheme drives the body with the load extrapolated to mid-step (second order
with Stormer-Verlet: error slope ~2 against dt), ~1 without extrapolation; the implicit
scheme converges, matches the explicit one, and holds a body lighter than its added mass
where the explicit scheme diverges."""
import math

import numpy as np
import pytest

from bodies import BodySpec, make_solver
from coupling import BodyParticipant, ExplicitScheme, FixedStructure, ImplicitScheme, make_scheme
from bodies_testing import needs_compiler
from coupling_testing import SpringFluid, oscillator

MASS, K, AMP = 1.0, 4.0, 0.1


def _run(scheme, dt: float, t_end: float, added_mass: float = 0.0, solver: str = "rigid"):
    spec = BodySpec(mass=MASS, inertia=1.0, centre_of_mass=(AMP, 0.0), dofs="surge", gravity=0.0)
    body = BodyParticipant(make_solver(solver, spec))
    fluid = SpringFluid(K, 0.0, added_mass)
    scheme.initialize(fluid, {0: body})
    n = int(round(t_end / dt))
    reports = [scheme.advance(dt) for _ in range(n)]
    scheme.finalize()
    return body.state, reports, fluid


def _slope(dts, errors) -> float:
    return float(np.polyfit(np.log(dts), np.log(errors), 1)[0])


@pytest.mark.parametrize("extrapolate, expected", [(True, 2.0), (False, 1.0)])
def test_explicit_order(extrapolate, expected):
    t_end = 2.0
    dts = [0.04, 0.02, 0.01, 0.005]
    x_ex, v_ex = oscillator(MASS, K, 0.0, AMP, t_end)
    errors = []
    for dt in dts:
        s, _, _ = _run(ExplicitScheme(extrapolate=extrapolate), dt, t_end)
        errors.append(math.hypot(s.x - x_ex, (s.vx - v_ex) / math.sqrt(K / MASS)))
    slope = _slope(dts, errors)
    print(f"explicit, extrapolate={extrapolate}: errors {['%.2e' % e for e in errors]}, slope {slope:.3f}")
    assert slope == pytest.approx(expected, abs=0.15)


def test_implicit_converges_and_matches_explicit():
    t_end, dt = 2.0, 0.01
    x_ex, _ = oscillator(MASS, K, 0.0, AMP, t_end)
    s_exp, _, _ = _run(ExplicitScheme(), dt, t_end)
    scheme = ImplicitScheme(tol=1e-8)
    s_imp, reports, fluid = _run(scheme, dt, t_end)
    its = np.array([r.iterations for r in reports])
    assert all(r.converged for r in reports)
    err_exp, err_imp = abs(s_exp.x - x_ex), abs(s_imp.x - x_ex)
    print(f"implicit spring: iterations per step mean {its.mean():.2f}, max {its.max()}; error explicit "
          f"{err_exp:.2e} m, implicit {err_imp:.2e} m, difference {abs(s_exp.x - s_imp.x):.2e} m")
    assert its.max() <= 6
    assert abs(s_exp.x - s_imp.x) < 0.02 * AMP * (dt / 0.01) ** 2
    assert err_imp < 1e-3 * AMP


def test_implicit_order():
    t_end = 2.0
    dts = [0.04, 0.02, 0.01]
    x_ex, _ = oscillator(MASS, K, 0.0, AMP, t_end)
    errors = [abs(_run(ImplicitScheme(tol=1e-10), dt, t_end)[0].x - x_ex) for dt in dts]
    slope = _slope(dts, errors)
    print(f"implicit: errors {['%.2e' % e for e in errors]}, slope {slope:.3f}")
    assert slope == pytest.approx(2.0, abs=0.2)


def test_light_body_explicit_fails_implicit_holds():
    """Added mass 2 m_body: the explicit scheme's load feeds back with gain > 1."""
    t_end, dt, ma = 1.0, 0.01, 2.0 * MASS
    x_ex, _ = oscillator(MASS, K, ma, AMP, t_end)
    s_exp, _, _ = _run(ExplicitScheme(), dt, t_end, added_mass=ma)
    s_imp, reports, _ = _run(ImplicitScheme(tol=1e-8, max_iterations=50), dt, t_end, added_mass=ma)
    its = np.array([r.iterations for r in reports])
    print(f"added mass 2 m: explicit |x| = {abs(s_exp.x):.3g} m (diverged), implicit error {abs(s_imp.x - x_ex):.2e} m, "
          f"iterations mean {its.mean():.2f}, max {its.max()}")
    assert not abs(s_exp.x) < 10 * AMP
    assert all(r.converged for r in reports)
    assert abs(s_imp.x - x_ex) < 1e-3


def test_scheme_by_name_and_bad_input():
    assert isinstance(make_scheme("explicit"), ExplicitScheme)
    assert make_scheme("implicit", tol=1e-5).tol == 1e-5
    with pytest.raises(ValueError, match="coupling: unknown scheme 'gauss'"):
        make_scheme("gauss")
    with pytest.raises(ValueError, match="coupling_options"):
        make_scheme("implicit", tolerance=1e-3)
    with pytest.raises(ValueError, match="max_iterations"):
        ImplicitScheme(max_iterations=0)


class _NoRollback:
    """A body solver that cannot checkpoint (as an FMU without canGetAndSetFMUstate)."""

    can_rollback = False

    def __init__(self, spec):
        self._inner = make_solver("rigid", spec)
        self.spec = spec

    def __getattr__(self, name):
        return getattr(self._inner, name)

    @property
    def state(self):
        return self._inner.state


def test_implicit_refuses_body_without_state_get_set():
    spec = BodySpec(mass=MASS, inertia=1.0, dofs="surge", gravity=0.0)
    body = BodyParticipant(_NoRollback(spec), name="fmu_box")
    ImplicitScheme().check({0: FixedStructure((0.0, 0.0))})
    ExplicitScheme().check({0: body})
    with pytest.raises(ValueError, match=r"participants\[0\] \(fmu_box\) cannot.*canGetAndSetFMUstate"):
        ImplicitScheme().check({0: body})


def test_hermite_mid_step_is_fourth_order():
    """The mid-step pose the fluid reads: the cubic Hermite of the step's end states."""
    from bodies import BodyState
    from coupling.participants import hermite

    errs = []
    for dt in (0.1, 0.05, 0.025):
        s0 = BodyState(math.cos(0.0), 0.0, 0.0, -math.sin(0.0), ax=-math.cos(0.0))
        s1 = BodyState(math.cos(dt), 0.0, 0.0, -math.sin(dt), ax=-math.cos(dt))
        k = hermite(s0, s1, 0.0, dt, 0.5 * dt)
        errs.append(abs(k.centre[0] - math.cos(0.5 * dt)))
        end = hermite(s0, s1, 0.0, dt, (0.0 + dt))
        assert end.centre[0] == s1.x and end.velocity[0] == s1.vx
    slope = _slope([0.1, 0.05, 0.025], errs)
    print(f"Hermite mid-step pose error slope {slope:.2f}")
    assert slope == pytest.approx(4.0, abs=0.2)


@needs_compiler
def test_implicit_with_an_fmu_body(tmp_path):
    """An exported FMU (canGetAndSetFMUstate) takes part in the implicit scheme and agrees
    with the rigid solver; the same FMU marked unable to get/set its state is refused."""
    import xml.etree.ElementTree as ET
    import zipfile

    from bodies.fmu_export import export_fmu

    spec = BodySpec(mass=MASS, inertia=1.0, centre_of_mass=(AMP, 0.0), dofs="surge", gravity=0.0)
    path = export_fmu(spec, tmp_path / "spring_body.fmu")
    t_end, dt = 1.0, 0.01
    body = BodyParticipant(make_solver("fmu", spec, path=path), name="fmu_body")
    scheme = ImplicitScheme(tol=1e-8)
    scheme.initialize(SpringFluid(K), {0: body})
    reports = [scheme.advance(dt) for _ in range(int(round(t_end / dt)))]
    x_fmu = body.state.x
    scheme.finalize()
    x_rigid = _run(ImplicitScheme(tol=1e-8), dt, t_end)[0].x
    its = np.array([r.iterations for r in reports])
    print(f"implicit with an FMU body: x = {x_fmu:.9f} m, rigid {x_rigid:.9f} m, iterations mean {its.mean():.2f}")
    assert all(r.converged for r in reports)
    assert abs(x_fmu - x_rigid) < 1e-6
    locked = tmp_path / "no_state.fmu"
    with zipfile.ZipFile(path) as src, zipfile.ZipFile(locked, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                root = ET.fromstring(data)
                root.find("CoSimulation").set("canGetAndSetFMUstate", "false")
                data = ET.tostring(root, encoding="UTF-8", xml_declaration=True)
            dst.writestr(item, data)
    body = BodyParticipant(make_solver("fmu", spec, path=locked), name="fmu_body")
    with pytest.raises(ValueError, match="canGetAndSetFMUstate"):
        ImplicitScheme().check({0: body})
    ExplicitScheme().check({0: body})
    body.finalize()


@pytest.mark.parametrize("solver, expected", [("rigid", 2.0), ("pymunk", 1.0), ("user_solver_example:RK4Solver", 2.0)])
def test_explicit_order_per_body_solver(solver, expected):
    """Under the explicit scheme each solver keeps its own order up to the scheme's 2:
    pymunk (symplectic Euler) 1, the user's RK4 2 (the load held over a step caps it)."""
    t_end = 2.0
    dts = [0.04, 0.02, 0.01]
    x_ex, _ = oscillator(MASS, K, 0.0, AMP, t_end)
    errors = [abs(_run(ExplicitScheme(), dt, t_end, solver=solver)[0].x - x_ex) for dt in dts]
    slope = _slope(dts, errors)
    print(f"explicit, {solver}: errors {['%.2e' % e for e in errors]}, slope {slope:.3f}")
    assert slope == pytest.approx(expected, abs=0.25)
