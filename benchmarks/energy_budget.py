"""Where a run's mechanical energy goes: the power of each term of eqs. 3-4, integrated over the run.

    python benchmarks/energy_budget.py STUDY [--dx DX] [--set KEY=VALUE ...] [--every N]
        [--window T0 T1] [--bin M] [--out FILE.npz]

The study runs as `oceansph run` runs it (coupling.loop.run_scene, into a temporary folder; the
piston or bodies driven as usual).  Every N steps (default 10), at the step's end state, the
momentum pass is evaluated with and without each term and the continuity pass with and without
the density diffusion and the walls, which gives each term's power on each fluid particle (W
per metre of the 2D section's width; in the window also the share of Monaghan's artificial viscosity
that falls on the flow's smooth, linear part: its power less the reconstructed viscosity's at the
same state, FluidOptions.alpha_reconstruction):

    artificial viscosity   m u . a_alpha            laminar viscosity   m u . a_mu (walls' shear too)
    walls                  m u . a_wall(pressure) + m P / rho^2 (D rho/Dt)_wall  (a moving wall's
                           work on the water included: the piston's input)
    fluid pressure         m u . a_p,ff + m P / rho^2 (D rho/Dt)_ff  (conservative: its sum is ~0)
    density diffusion      m P / rho^2 (D rho/Dt)_diffusion

(gravity's work is the potential energy's change).  Summed over the particles and integrated in
time (a rectangle rule on the evaluations), they add up to the change of the mechanical energy
E = kinetic + potential + elastic (sum m e(rho), de/drho = P / rho^2 of eq. 7), printed beside
them: what is left is the time integration's.  With --window and --bin the terms are also
integrated over T0-T1 in bins of M metres along x (or z, --axis; --x-range keeps the particles of a
stretch of the tank), printed per metre of tank (W/m per m); for
the wave tank each is also given as the first harmonic's decay it would cause on its own,
D / (2 F) per metre with F = rho g a^2 c_g / 2 the linear energy flux of a = H / 2 at the
paddle's period.  One phase only.  Not a timed benchmark: 7 evaluations every N steps.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fluid.equations import continuity_pass, momentum_pass, velocity_gradient_pass  # noqa: E402
from fluid.probes import energy_of_phase  # noqa: E402

TERMS = ("artificial viscosity", "laminar viscosity", "walls", "fluid pressure", "density diffusion")
SMOOTH = "Monaghan's viscosity on the smooth flow"  # not a term of the sum: see Budget.smooth_part


def elastic_energy(rho: np.ndarray, rho0: float, b: float, gamma: float) -> np.ndarray:
    """e(rho) (J/kg) with de/drho = P/rho^2 for eq. 7's P = B((rho/rho0)^gamma - 1), e(rho0) = 0."""
    return b * ((rho ** (gamma - 1) / rho0 ** gamma - 1 / rho0) / (gamma - 1) + 1 / rho - 1 / rho0)


class Budget:
    """Each term's power on each fluid particle of ``solver`` at its present state (W/m)."""

    def __init__(self, solver) -> None:
        if solver.n_phases != 1:
            raise SystemExit("phases: the budget is written for one phase")
        self.s = solver

    def smooth_part(self) -> np.ndarray:
        """Per particle, Monaghan's artificial viscosity's power less the reconstructed one's at the
        same state (W/m): what the viscosity takes from the flow's resolved, linear part (the rest
        is particle-scale motion; FluidOptions.alpha_reconstruction, tests/test_alpha_reconstruction.py)."""
        s, f, nb_ = self.s, self.s.fluid, self.s.nbh
        if s.alpha is None:
            return np.zeros(f.n)
        vgrad = np.zeros((f.n, 4))
        velocity_gradient_pass(f.pos, f.vel, f.vol, f.phase, nb_.ff.index, nb_.ff.rows, s.opt.h, s.cubic, s.period,
                               vgrad)
        rows = nb_.fs.rows
        monaghan = self._acc(s.alpha, s.mu_t, s.wall_lam, rows, vgrad=None)
        reconstructed = self._acc(s.alpha, s.mu_t, s.wall_lam, rows, vgrad=vgrad)
        return f.mass * np.sum(f.vel * (monaghan - reconstructed), axis=1)

    def _acc(self, alpha, mu, wall_lam, fs_rows, vgrad="run") -> np.ndarray:
        """Eq. 4 with the terms asked for; ``vgrad`` "run": the run's own (reconstructed where it asks)."""
        s, f, w, nb_ = self.s, self.s.fluid, self.s.solid, self.s.nbh
        if isinstance(vgrad, str):
            vgrad = s.vgrad
        out = np.empty_like(f.acc)
        momentum_pass(f.pos, f.vel, f.rho, f.pvol2, f.mass, f.phase, nb_.ff.index, nb_.ff.rows,
                      w.pos, w.vel, s.wall_ghost, s.wall_rho, s.wall_pvol2, s.wall_mass, nb_.fs.index, fs_rows,
                      s.opt.h, s.cubic, s.gx, s.gz, s.c0_t, alpha, s.alpha_within,
                      vgrad if alpha is not None else None, mu, wall_lam, s.period, out)
        return out

    def _rate(self, delta, fs_rows) -> np.ndarray:
        s, f, w, nb_ = self.s, self.s.fluid, self.s.solid, self.s.nbh
        out = np.empty(f.n)
        continuity_pass(f.pos, f.vel, f.rho, f.vol, f.phase, nb_.ff.index, nb_.ff.rows, w.pos, w.vel, w.vol,
                        nb_.fs.index, fs_rows, s.opt.h, s.cubic, s.c0_t, delta, s.rho_grad, s.hydro_t, s.gx, s.gz,
                        s.period, out)
        return out

    def particle_powers(self) -> np.ndarray:
        """(5, n) powers (W/m), rows in the order of TERMS."""
        s, f = self.s, self.s.fluid
        rows = s.nbh.fs.rows
        no_walls = rows.copy()
        no_walls[:, 1] = 0
        full = self._acc(s.alpha, s.mu_t, s.wall_lam, rows)
        bare = self._acc(None, None, None, rows)
        bare_no_walls = self._acc(None, None, None, no_walls)
        work = lambda a: f.mass * np.sum(f.vel * a, axis=1)  # noqa: E731
        q = f.mass * f.p / f.rho ** 2
        no_diffusion = self._rate(None, rows)
        no_diffusion_no_walls = self._rate(None, no_walls)
        out = np.empty((5, f.n))
        out[0] = work(full - self._acc(None, s.mu_t, s.wall_lam, rows))
        out[1] = work(full - self._acc(s.alpha, None, None, rows))
        out[2] = work(bare - bare_no_walls) + q * (no_diffusion - no_diffusion_no_walls)
        out[3] = work(bare_no_walls - np.array([s.gx, s.gz])) + q * no_diffusion_no_walls
        out[4] = q * (self._rate(s.delta, rows) - no_diffusion)
        return out

    def energy(self) -> float:
        """Kinetic + potential + elastic energy of the fluid (J/m)."""
        s, f = self.s, self.s.fluid
        kinetic, potential = energy_of_phase(f.pos, f.vel, f.mass, f.kind, f.phase, 0, s.gx, s.gz)
        return kinetic + potential + float(np.sum(f.mass * elastic_energy(f.rho, s.rho0_t[0], s.b_t[0], s.gamma_t[0])))


def run(study: str, values: dict, every: int, window: tuple[float, float] | None, bin_width: float | None,
        axis: int = 0, x_range: tuple[float, float] | None = None) -> dict:
    import coupling.loop as loop
    from studies.runner import prepare

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ready = prepare(study, values, force=True)
        scene = ready.study.build(ready.params)
    solver = scene.solver
    budget = Budget(solver)
    lo, hi = (window if window else (0.0, np.inf))
    first = bin_width * np.floor((float(solver.fluid.pos[:, axis].min()) - 1.0) / bin_width) if bin_width else 0.0
    last = float(solver.fluid.pos[:, axis].max()) + 1.0  # a paddle's stroke or a body's drift: a metre either way
    edges = np.arange(first, last + bin_width, bin_width) if bin_width else None
    acc = {"n": 0, "t_last": solver.t, "totals": np.zeros(5), "binned": None if edges is None else
           np.zeros((6, len(edges) - 1)), "series": [(solver.t, budget.energy(), *np.zeros(5))], "smooth": 0.0}
    step = solver.step

    def step_and_measure(*a, **k):
        out = step(*a, **k)
        acc["n"] += 1
        if acc["n"] % every == 0:
            p = budget.particle_powers()
            span = solver.t - acc["t_last"]
            acc["t_last"] = solver.t
            acc["totals"] += p.sum(axis=1) * span
            acc["series"].append((solver.t, budget.energy(), *p.sum(axis=1)))
            if lo <= solver.t <= hi:
                smooth = budget.smooth_part()
                acc["smooth"] += float(smooth.sum()) * span
                p = np.vstack([p, smooth])
            if edges is not None and lo <= solver.t <= hi:
                idx = np.clip(np.digitize(solver.fluid.pos[:, axis], edges) - 1, 0, len(edges) - 2)
                keep = np.ones(solver.fluid.n, dtype=bool) if x_range is None else (
                    (solver.fluid.pos[:, 0] >= x_range[0]) & (solver.fluid.pos[:, 0] < x_range[1]))
                for j in range(6):
                    acc["binned"][j] += np.bincount(idx[keep], weights=p[j][keep], minlength=len(edges) - 1) * span
        return out

    solver.step = step_and_measure
    with tempfile.TemporaryDirectory() as tmp:
        loop.run_scene(scene, Path(tmp), progress=True)
    series = np.array(acc["series"])
    return {"params": ready.params, "totals": acc["totals"], "smooth": acc["smooth"], "series": series, "edges": edges,
            "binned": acc["binned"], "window": (lo, min(hi, solver.t))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--dx", type=float, default=None)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a study parameter (JSON value)")
    ap.add_argument("--every", type=int, default=10, help="steps between evaluations (default 10)")
    ap.add_argument("--window", type=float, nargs=2, default=None, metavar=("T0", "T1"),
                    help="time window (s) of the binned integrals")
    ap.add_argument("--bin", type=float, default=None, help="bin width along x (m) of the binned integrals")
    ap.add_argument("--axis", choices=("x", "z"), default="x", help="the bins' axis (default x)")
    ap.add_argument("--x-range", type=float, nargs=2, default=None, metavar=("X0", "X1"),
                    help="bin only the particles with X0 <= x < X1 (m)")
    ap.add_argument("--out", default=None, help="save the series and bins (.npz)")
    a = ap.parse_args()
    values = {} if a.dx is None else {"dx": a.dx}
    for item in a.set:
        key, _, value = item.partition("=")
        try:
            values[key] = json.loads(value)
        except json.JSONDecodeError:
            values[key] = value
    r = run(a.study, values, a.every, a.window, a.bin, 0 if a.axis == "x" else 1, a.x_range)
    p, series = r["params"], r["series"]
    e = series[:, 1]
    print(f"{a.study} {values}: the terms' work over [0, {series[-1, 0]:.2f}] s (J/m)")
    for name, v in zip(TERMS, r["totals"]):
        print(f"  {name:22s} {v:+.4f}")
    print(f"  {'sum':22s} {r['totals'].sum():+.4f}   change of E {e[-1] - e[0]:+.4f} (the rest: the time integration)")
    t0, t1 = r["window"]
    print(f"  of the artificial viscosity over {t0:.2f}-{t1:.2f} s, {SMOOTH} (Monaghan's less the reconstructed "
          f"one's at the same states): {r['smooth']:+.4f}")
    if r["binned"] is not None:
        length = a.bin if a.axis == "x" else (a.x_range[1] - a.x_range[0] if a.x_range else 1.0)
        per_m = r["binned"] / (t1 - t0) / length  # W/m per metre of tank
        flux = None
        if hasattr(p, "T") and hasattr(p, "H"):
            from wavemaker.dispersion import group_velocity
            depth = getattr(p, "still_water_level", p.depth)  # the water the lattice holds
            flux = 0.5 * 1000.0 * p.g * (0.5 * p.H) ** 2 * float(group_velocity(p.T, depth, p.g))
            print(f"mean power per metre over {t0:.2f}-{t1:.2f} s (W/m per m); in brackets the first harmonic's "
                  f"decay it alone would cause (%/m, against F = {flux:.2f} W/m)")
        else:
            print(f"mean power per metre over {t0:.2f}-{t1:.2f} s (W/m per m)")
        print(f"  {a.axis} (m)      " + "  ".join(f"{n.split()[0][:12]:>18s}" for n in TERMS + ("smooth part",)))
        for k in range(per_m.shape[1]):
            if not np.any(per_m[:, k]):
                continue
            cells = [f"{v:+9.4f}" + (f" ({-50 * v / flux:+5.2f})" if flux else "") for v in per_m[:, k]]
            print(f"  {r['edges'][k]:5.2f}-{r['edges'][k + 1]:5.2f}  " + "  ".join(f"{c:>18s}" for c in cells))
    if a.out:
        np.savez(a.out, series=series, edges=r["edges"] if r["edges"] is not None else [],
                 binned=r["binned"] if r["binned"] is not None else [])


if __name__ == "__main__":
    main()
