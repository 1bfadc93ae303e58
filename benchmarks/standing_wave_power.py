"""Where the standing wave's energy goes: the power of each term of eqs. 3-4, integrated over the run.

    python benchmarks/standing_wave_power.py [--set KEY=VALUE ...] [--every N] [--t-stop T]

Runs the one-phase standing wave (studies/standing_wave.py; default the rig of
benchmarks/results/two_phase.md: dx = 0.025, a = 0.03 m, dt = 8.338e-5 s, 8.12 s) and every N
steps evaluates, at the step's end state, the momentum pass with and without each term and the
continuity pass with and without the density diffusion and the walls, giving each term's power
(W per metre of width):

    artificial viscosity  sum m u . a_alpha          laminar viscosity  sum m u . a_mu
    walls                 sum m u . a_wall(pressure) + sum m P / rho^2 (D rho/Dt)_wall
    fluid pressure        sum m u . a_p,ff           + sum m P / rho^2 (D rho/Dt)_ff   (conservative: ~0)
    density diffusion     sum m P / rho^2 (D rho/Dt)_diffusion

and the mechanical energy E = kinetic + potential + elastic (sum m e(rho), e' = P / rho^2 of eq. 7)
whose change they add up to.  Prints the integrals over the run and over 2-s windows; the rows go to
--out (.npy) for plots.  Not a timed benchmark: the extra passes cost 7 evaluations every N steps.
"""
from __future__ import annotations

import argparse
import json
import time
import warnings

import numpy as np

from fluid.equations import continuity_pass, momentum_pass
from studies.standing_wave import Params, build

RIG = {"dx": 0.025, "amplitude": 0.03, "dt_mode": "fixed", "dt": 8.338e-5, "t_end": 8.12}
TERMS = ("artificial viscosity", "laminar viscosity", "walls", "fluid pressure (conservative)", "density diffusion")


def elastic_energy(rho: np.ndarray, rho0: float, b: float, gamma: float) -> np.ndarray:
    """e(rho) (J/kg) with de/drho = P/rho^2 for eq. 7's P = B((rho/rho0)^gamma - 1), e(rho0) = 0."""
    return b * ((rho ** (gamma - 1) / rho0 ** gamma - 1 / rho0) / (gamma - 1) + 1 / rho - 1 / rho0)


class Budget:
    """Each term's power at the solver's present state (W/m)."""

    def __init__(self, solver) -> None:
        self.s = solver
        f = solver.fluid
        self.acc = np.empty_like(f.acc)
        self.drho = np.empty(f.n)
        self.no_walls = solver.nbh.fs.rows.copy()

    def _acc(self, alpha, mu, wall_lam, walls: bool) -> np.ndarray:
        s, f, w, nb_ = self.s, self.s.fluid, self.s.solid, self.s.nbh
        momentum_pass(f.pos, f.vel, f.rho, f.pvol2, f.mass, f.phase, nb_.ff.index, nb_.ff.rows,
                      w.pos, w.vel, s.wall_ghost, s.wall_rho, s.wall_pvol2, s.wall_mass, nb_.fs.index,
                      nb_.fs.rows if walls else self.no_walls, s.opt.h, s.cubic, s.gx, s.gz, s.c0_t, alpha,
                      s.alpha_within, s.vgrad if alpha is not None else None, mu, wall_lam, s.period, self.acc)
        return self.acc.copy()

    def _rate(self, delta, walls: bool) -> np.ndarray:
        s, f, w, nb_ = self.s, self.s.fluid, self.s.solid, self.s.nbh
        continuity_pass(f.pos, f.vel, f.rho, f.vol, f.phase, nb_.ff.index, nb_.ff.rows, w.pos, w.vel, w.vol,
                        nb_.fs.index, nb_.fs.rows if walls else self.no_walls, s.opt.h, s.cubic, s.c0_t, delta,
                        s.rho_grad, s.hydro_t, s.gx, s.gz, s.period, self.drho)
        return self.drho.copy()

    def powers(self) -> tuple[float, ...]:
        s, f = self.s, self.s.fluid
        self.no_walls[:] = s.nbh.fs.rows
        self.no_walls[:, 1] = 0
        full = self._acc(s.alpha, s.mu_t, s.wall_lam, True)
        no_alpha = self._acc(None, s.mu_t, s.wall_lam, True)
        no_mu = self._acc(s.alpha, None, None, True)
        bare = self._acc(None, None, None, True)
        bare_no_walls = self._acc(None, None, None, False)
        g = np.array([s.gx, s.gz])
        m = f.mass[:, None]
        work = lambda a: float(np.sum(m * f.vel * a))  # noqa: E731
        q = f.mass * f.p / f.rho ** 2
        no_diffusion = self._rate(None, True)
        no_diffusion_no_walls = self._rate(None, False)
        with_diffusion = self._rate(s.delta, True)
        return (work(full - no_alpha), work(full - no_mu),
                work(bare - bare_no_walls) + float(np.sum(q * (no_diffusion - no_diffusion_no_walls))),
                work(bare_no_walls - g) + float(np.sum(q * no_diffusion_no_walls)),
                float(np.sum(q * (with_diffusion - no_diffusion))))

    def energy(self) -> float:
        s, f = self.s, self.s.fluid
        kinetic = 0.5 * float(np.sum(f.mass * np.sum(f.vel ** 2, axis=1)))
        potential = -float(np.sum(f.mass * (s.gx * f.pos[:, 0] + s.gz * f.pos[:, 1])))
        rho0, b, gamma = s.rho0_t[0], s.b_t[0], s.gamma_t[0]
        return kinetic + potential + float(np.sum(f.mass * elastic_energy(f.rho, rho0, b, gamma)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a standing-wave parameter (JSON value), over the rig's")
    ap.add_argument("--every", type=int, default=10, help="steps between evaluations (default 10)")
    ap.add_argument("--t-stop", type=float, default=None, help="stop at this time (s; default t_end)")
    ap.add_argument("--out", default=None, help="save the rows (t, E, five powers) as .npy")
    a = ap.parse_args()
    kw = dict(RIG)
    for item in a.set:
        key, _, value = item.partition("=")
        kw[key] = json.loads(value) if value[:1] in "0123456789-[{tfn\"" else value
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = Params(**kw)
        scene = build(p)
    s, dt = scene.solver, scene.dt
    if p.phases != 1:
        raise SystemExit("phases: the budget is written for one phase")
    budget = Budget(s)
    n = int(round((a.t_stop or p.t_end) / dt))
    rows = []
    t0 = time.time()
    for k in range(n + 1):
        if k % a.every == 0:
            rows.append((s.t, budget.energy(), *budget.powers()))
        if k < n:
            s.step(dt, None)
    r = np.array(rows)
    if a.out:
        np.save(a.out, r)
    t, e = r[:, 0], r[:, 1]
    print(f"{p.dx=} alpha={p.alpha} alpha_reconstruction={p.alpha_reconstruction} delta={p.delta}: {n} steps, "
          f"{time.time() - t0:.0f} s")
    print(f"change of E over [0, {t[-1]:.2f}] s: {e[-1] - e[0]:+.4f} J/m; the terms' work:")
    for j, name in enumerate(TERMS):
        print(f"  {name:32s} {np.trapezoid(r[:, 2 + j], t):+.4f}")
    print(f"  {'sum':32s} {np.trapezoid(r[:, 2:].sum(axis=1), t):+.4f}  (the rest: the time integration)")
    edges = np.arange(0.0, t[-1] + 1e-9, 2.0)
    for lo, hi in zip(edges[:-1], np.append(edges[1:-1], t[-1])):
        w = (t >= lo) & (t <= hi)
        print(f"  [{lo:.0f}, {hi:.1f}] s: dE {e[w][-1] - e[w][0]:+.4f}; " + ", ".join(
            f"{name.split()[0]} {np.trapezoid(r[w, 2 + j], t[w]):+.4f}" for j, name in enumerate(TERMS)))


if __name__ == "__main__":
    main()
