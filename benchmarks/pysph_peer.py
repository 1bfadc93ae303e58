"""PySPH as a speed peer: the paper's dam break stepped by PySPH's own WCSPHScheme.

Run with the PySPH virtual environment (benchmarks/setup_pysph.sh) and print one JSON line:

    benchmarks/.pysph-venv/bin/python benchmarks/pysph_peer.py --dx 0.0025 --steps 200 \
        --scheme wcsph|wcsph_delta --threads 2 [--hdx 1.5] [--kernel wendland|cubic]

The case: water 0.6 m x 0.3 m at the left of a closed 1.6 m x 0.6 m tank; particles at the
cell centres of a dx lattice, three layers of wall particles around the whole box (corners
filled).  rho0 = 1000, c0 = 10 sqrt(g H), gamma = 7, alpha = 0.05, h = hdx dx, fixed
dt = 5e-5 dx / 0.0025, hydrostatic initial density in the fluid.

PySPH's parts, as its WCSPHScheme sets them up (pysph 1.0b2):
  * integrator: PECIntegrator (the scheme's default): predict, one evaluation of the
    equations (one NNPS update, one neighbour pass), correct, so ONE force evaluation per
    time step (the solver's initial_acceleration adds one evaluation before the first
    step only, and falls in the warm-up here);
  * walls: "dynamic boundary particles" (Crespo et al. 2007 style): the wall particles
    carry a density integrated by the continuity equation from the fluid, get their
    pressure from the same Tait EOS, and enter the fluid's momentum, continuity and
    artificial-viscosity sums as ordinary neighbours; no Adami extrapolation, no
    wall-velocity mirroring, no normals;
  * wcsph: TaitEOS, ContinuityEquation, MomentumEquation (Monaghan artificial viscosity
    alpha, beta = 0, fluid-fluid and fluid-wall), XSPHCorrection (eps = 0.5);
  * wcsph_delta: delta_sph=True, delta = 0.1 (the scheme default): Marrone et al. 2011
    delta-SPH with a renormalised density gradient (an extra GradientCorrectionPreStep
    pass for the correction matrix and a GradientCorrection/ContinuityEquationDeltaSPH-
    PreStep pass for the gradient, i.e. three neighbour passes per step instead of one),
    and the artificial viscosity moves to MomentumEquationDeltaSPH (fluid-fluid only).

Flowing window: ``--t-start 0.35`` steps untimed to t sqrt(g/H) = 2 first; with ``--serve``
the process then prints "ready" and times --steps steps for every line it reads on stdin,
printing a JSON line each time, so that benchmarks/flowing_window.py can alternate the two
engines on consecutive windows of one flowing run.

Timing: the Application/solver is built (this generates and compiles PySPH's Cython code,
cached under ~/.pysph between runs), WARMUP steps are taken, then --steps steps are timed.
Output files are disabled.  OMP_NUM_THREADS is set to --threads; OMP_WAIT_POLICY and other
OMP_* variables are left as the caller set them.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time

WARMUP = 5
G = 9.81
L, H = 0.6, 0.3                 # water column
TANK_L, TANK_H = 1.6, 0.6       # closed tank
N_LAYERS = 3                    # wall layers
RHO0 = 1000.0
GAMMA = 7.0
ALPHA = 0.05
C0 = 10.0 * (G * H) ** 0.5


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, default=0.0025)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--scheme", choices=("wcsph", "wcsph_delta"), default="wcsph")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--hdx", type=float, default=1.5)
    parser.add_argument("--kernel", choices=("wendland", "cubic"), default="wendland")
    parser.add_argument("--no-openmp", action="store_true",
                        help="run PySPH's serial generated code (ignores --threads)")
    parser.add_argument("--warmup", type=int, default=WARMUP)
    parser.add_argument("--t-start", type=float, default=0.0,
                        help="step untimed to this time (s) first: 2 sqrt(H/g) = 0.35 s is the flowing window")
    parser.add_argument("--serve", action="store_true",
                        help="after --t-start, print 'ready', then time --steps steps and print a JSON line "
                             "for every line read on stdin (so a driver can alternate engines)")
    return parser.parse_args(argv)


def lattice(dx):
    """Fluid and wall particle positions at cell centres of the dx lattice."""
    import numpy as np

    def cells(length):
        n = int(round(length / dx))
        if abs(n * dx - length) > 1e-9 * length:
            print(f"pysph_peer: {length} is not a multiple of dx = {dx}; using {n} cells", file=sys.stderr)
        return n

    nxf, nyf, nxt, nyt = cells(L), cells(H), cells(TANK_L), cells(TANK_H)
    i, j = np.meshgrid(np.arange(nxf), np.arange(nyf), indexing="ij")
    xf, yf = (i.ravel() + 0.5) * dx, (j.ravel() + 0.5) * dx
    i, j = np.meshgrid(np.arange(-N_LAYERS, nxt + N_LAYERS), np.arange(-N_LAYERS, nyt + N_LAYERS), indexing="ij")
    i, j = i.ravel(), j.ravel()
    outside = (i < 0) | (i >= nxt) | (j < 0) | (j >= nyt)
    xw, yw = (i[outside] + 0.5) * dx, (j[outside] + 0.5) * dx
    return xf, yf, xw, yw


def make_app(args):
    from pysph.base.kernels import CubicSpline, WendlandQuintic
    from pysph.base.utils import get_particle_array
    from pysph.solver.application import Application
    from pysph.sph.scheme import WCSPHScheme

    dx, hdx = args.dx, args.hdx
    h = hdx * dx
    dt = 5e-5 * dx / 0.0025

    class DamBreak(Application):
        def create_scheme(self):
            return WCSPHScheme(
                ["fluid"], ["boundary"], dim=2, rho0=RHO0, c0=C0, h0=h, hdx=hdx,
                gamma=GAMMA, gy=-G, alpha=ALPHA, beta=0.0,
                delta_sph=args.scheme == "wcsph_delta",
                # the scheme's defaults, spelled out: delta = 0.1, no tensile correction,
                # continuity (not summation) density, no Hughes-Graham, fixed h
                tensile_correction=False, summation_density=False,
                hg_correction=False, update_h=False)

        def configure_scheme(self):
            kernel = WendlandQuintic(dim=2) if args.kernel == "wendland" else CubicSpline(dim=2)
            # integrator_cls left out: the scheme's default (PECIntegrator)
            self.scheme.configure_solver(kernel=kernel, dt=dt, tf=1e9, adaptive_timestep=False,
                                         pfreq=1 << 30, n_damp=0)

        def create_particles(self):
            xf, yf, xw, yw = lattice(dx)
            b = RHO0 * C0 ** 2 / GAMMA
            rho_f = RHO0 * (1.0 + RHO0 * G * (H - yf) / b) ** (1.0 / GAMMA)
            fluid = get_particle_array(name="fluid", x=xf, y=yf, h=h, m=rho_f * dx * dx, rho=rho_f)
            wall = get_particle_array(name="boundary", x=xw, y=yw, h=h, m=RHO0 * dx * dx, rho=RHO0)
            self.scheme.setup_properties([fluid, wall])
            return [fluid, wall]

    return DamBreak, dt


def count_evaluations(integrator):
    """Count the integrator's compute_accelerations calls from now on; returns the counter."""
    calls = [0]
    inner = integrator.compute_accelerations

    def counted(*a, **kw):
        calls[0] += 1
        return inner(*a, **kw)

    integrator.compute_accelerations = counted
    return lambda: calls[0]


def mean_neighbours(app):
    """Mean number of neighbours (fluid + wall, within the kernel support, self excluded)."""
    from cyarray.api import UIntArray

    nnps = app.nnps
    nnps.update()
    names = [pa.name for pa in app.particles]
    fid = names.index("fluid")
    n_fluid = app.particles[fid].get_number_of_particles()
    nbrs = UIntArray()
    total = 0
    for src in range(len(names)):
        nnps.set_context(src, fid)
        for i in range(n_fluid):
            nnps.get_nearest_particles(src, fid, i, nbrs)
            total += nbrs.length
    return (total - n_fluid) / n_fluid   # drop the particle itself


def main(argv=None):
    args = parse_args(argv)
    os.environ["OMP_NUM_THREADS"] = str(args.threads)

    # PySPH, compyle and the compiler print to stdout; keep stdout for the one JSON line.
    real_stdout = os.dup(1)
    sys.stdout.flush()
    os.dup2(2, 1)
    try:
        import pysph
        from compyle.config import get_config

        app_cls, dt = make_app(args)
        with tempfile.TemporaryDirectory(prefix="pysph_peer_") as out:
            app = app_cls(fname="dam_break_peer", output_dir=out)
            opts = ["--disable-output", "--quiet", "-d", out, "--loglevel", "warning"]
            opts.append("--no-openmp" if args.no_openmp else "--openmp")
            t_setup = time.perf_counter()
            app.setup(opts)
            t_setup = time.perf_counter() - t_setup
            solver = app.solver
            integrator = solver.integrator
            openmp = bool(get_config().use_openmp)
            n_threads = 1
            if openmp:
                from pysph.base.omp_threads import get_number_of_threads
                n_threads = get_number_of_threads()

            # as Solver.solve does, minus output and the progress bar
            integrator.initial_acceleration(solver.t, dt)

            def advance(n):
                for _ in range(n):
                    integrator.step(solver.t, dt)
                    solver.t += dt
                    solver.count += 1
                    solver.update_particle_time()

            advance(args.warmup)
            if args.t_start > solver.t:
                advance(int(round((args.t_start - solver.t) / dt)))
            t_window = solver.t
            if args.serve:
                nbrs = mean_neighbours(app)
                os.write(real_stdout, b"ready\n")
                for _line in sys.stdin:
                    evaluations = count_evaluations(integrator)
                    t0 = solver.t
                    start = time.perf_counter()
                    advance(args.steps)
                    wall_s = time.perf_counter() - start
                    n_total = sum(pa.get_number_of_particles() for pa in app.particles)
                    fluid = next(pa for pa in app.particles if pa.name == "fluid")
                    row = {"peer": "pysph", "scheme": args.scheme, "n_particles": n_total,
                           "n_fluid": fluid.get_number_of_particles(), "steps": args.steps, "wall_s": wall_s,
                           "t0": t0, "neighbours_per_fluid_particle": nbrs,
                           "force_evaluations_per_step": evaluations() / args.steps, "openmp": bool(get_config().use_openmp)}
                    os.write(real_stdout, (json.dumps(row) + "\n").encode())
                return
            evaluations = count_evaluations(integrator)
            start = time.perf_counter()
            advance(args.steps)
            wall_s = time.perf_counter() - start
            evaluations = evaluations() / args.steps

            fluid = next(pa for pa in app.particles if pa.name == "fluid")
            n_fluid = fluid.get_number_of_particles()
            n_total = sum(pa.get_number_of_particles() for pa in app.particles)
            import numpy as np
            finite = bool(np.all(np.isfinite(fluid.x)) and np.all(np.isfinite(fluid.rho)))
            nbrs = mean_neighbours(app)
            result = {
                "t_start": t_window,
                "peer": "pysph",
                "scheme": args.scheme,
                "n_particles": n_total,
                "n_fluid": n_fluid,
                "steps": args.steps,
                "wall_s": round(wall_s, 4),
                "particle_steps_per_s": round(n_total * args.steps / wall_s, 1),
                "neighbours_per_fluid_particle": round(nbrs, 3),
                "hdx": args.hdx,
                "kernel": args.kernel,
                "threads": n_threads,
                "pysph_version": pysph.__version__,
                "openmp": openmp,
                "integrator": type(integrator).__name__,
                "force_evaluations_per_step": evaluations,
                "dx": args.dx,
                "dt": dt,
                "warmup_steps": args.warmup,
                "setup_s": round(t_setup, 2),
                "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY"),
                "finite": finite,
            }
    finally:
        sys.stdout.flush()
        os.dup2(real_stdout, 1)
        os.close(real_stdout)
    print(json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
