"""Throughput of the fluid engine on the paper's dam break, and the same case in PySPH.

    python benchmarks/throughput.py [--steps-scale 1.0] [--no-pysph] [--json out.json]

For about 10k, 40k and 160k particles (one phase: the water column of the
paper's dam break at a finer dx, in the paper's closed tank with three wall
layers) it prints particle-steps per second for the whole step (velocity-Verlet
with delta-SPH, artificial viscosity and Adami walls), the cost per
particle-step, and the peak memory per particle; then the cost of each option
as the ratio of step times with and without it; then PySPH's WCSPH on the same
geometry, particle count, h/dx and kernel (run with benchmarks/.pysph-venv,
made by benchmarks/setup_pysph.sh) and the ratio.  Each case runs in a fresh
process so peak memory is its own.  Run it on a quiet machine.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
PYSPH_PY = HERE / ".pysph-venv" / "bin" / "python"

# dx (m) giving about 10k, 40k and 160k particles in all (fluid + walls)
SIZES = {"10k": 0.0045, "40k": 0.0023, "160k": 0.00115}
STEPS = {"10k": 1500, "40k": 400, "160k": 100}
OPTIONS = {
    "baseline (MC delta, alpha)": {},
    "no density diffusion": {"delta": None},
    "Antuono delta (vs MC)": {"delta_form": "antuono"},
    "laminar viscosity (mu = 1e-3)": {"mu": 1e-3},
    "no artificial viscosity": {"alpha": None},
    "cubic spline (vs Wendland C2)": {"kernel": "cubic_spline"},
}

CASE = r'''
import json, resource, sys, time
sys.path.insert(0, {root!r})
from studies.dam_break import Params, build
kw = json.loads({kw!r})
p = Params(dx={dx}, **({{"tank_length": 1.6, "tank_height": 0.6}} | kw))  # the peer's tank: the paper's, lidded
scene = build(p)
solver = scene.solver
dt = scene.dt
rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
for _ in range(10):
    solver.step(dt)
t0 = time.perf_counter()
for _ in range({steps}):
    solver.step(dt)
wall = time.perf_counter() - t0
rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
n = solver.n_particles
print(json.dumps({{"n_particles": n, "n_fluid": solver.fluid.n, "steps": {steps}, "wall_s": wall,
                  "particle_steps_per_s": n * {steps} / wall, "ns_per_particle_step": wall / (n * {steps}) * 1e9,
                  "peak_rss_mb": rss1 / 1024.0, "rebuilds": solver.nbh.n_builds}}))
'''

BASELINE_RSS = r'''
import resource, sys
sys.path.insert(0, {root!r})
from studies.dam_break import Params, build
scene = build(Params(dx=0.02))
scene.solver.step(scene.dt)
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)
'''


def run_case(dx: float, steps: int, kw: dict) -> dict:
    code = CASE.format(root=str(ROOT), kw=json.dumps(kw), dx=dx, steps=steps)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run_pysph(dx: float, steps: int, scheme: str) -> dict | None:
    if not PYSPH_PY.exists():
        return None
    cmd = [str(PYSPH_PY), str(HERE / "pysph_peer.py"), "--dx", str(dx), "--steps", str(steps), "--scheme", scheme,
           "--threads", "2", "--hdx", "1.5", "--kernel", "wendland"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        print(f"  PySPH {scheme} failed: {out.stderr.strip().splitlines()[-1:]}")
        return None
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps-scale", type=float, default=1.0, help="multiply the step counts")
    ap.add_argument("--no-pysph", action="store_true", help="skip the PySPH rows")
    ap.add_argument("--json", type=Path, help="also write all rows to this JSON file")
    args = ap.parse_args()
    # one OpenMP wait policy for both engines (oceansph's default; PySPH inherits it)
    os.environ.setdefault("OMP_WAIT_POLICY", "passive")
    import numba

    print(f"numba {numba.__version__}, threads {numba.config.NUMBA_NUM_THREADS}, "
          f"OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY', '(unset)')}")
    base = float(subprocess.run([sys.executable, "-c", BASELINE_RSS.format(root=str(ROOT))], capture_output=True,
                                text=True, check=True).stdout.split()[-1])
    rows: dict = {"ours": {}, "options": {}, "pysph": {}}
    print("\nDam break, one phase, whole step (eqs. 12-16) with MC delta-SPH (0.1), alpha = 0.05, Adami walls")
    print(f"{'case':6s} {'N':>8s} {'steps':>6s} {'M p-steps/s':>12s} {'ns/p-step':>10s} {'bytes/particle':>15s}")
    for name, dx in SIZES.items():
        steps = max(20, int(STEPS[name] * args.steps_scale))
        r = run_case(dx, steps, {})
        r["bytes_per_particle"] = (r["peak_rss_mb"] - base) * 2**20 / r["n_particles"]
        rows["ours"][name] = r | {"dx": dx}
        print(f"{name:6s} {r['n_particles']:8d} {steps:6d} {r['particle_steps_per_s'] / 1e6:12.2f} "
              f"{r['ns_per_particle_step']:10.0f} {r['bytes_per_particle']:15.0f}")
    costs = [rows["ours"][k]["ns_per_particle_step"] for k in SIZES]
    print(f"cost per particle-step, largest / smallest across sizes: {max(costs) / min(costs):.2f}")

    print("\nCost of each option at 40k particles (step time relative to the baseline)")
    dx = SIZES["40k"]
    steps = max(20, int(STEPS["40k"] * args.steps_scale))
    ref = None
    for label, kw in OPTIONS.items():
        r = run_case(dx, steps, kw)
        ref = ref or r["ns_per_particle_step"]
        rows["options"][label] = r
        print(f"  {label:34s} {r['ns_per_particle_step'] / ref:6.2f}x   ({r['particle_steps_per_s'] / 1e6:.2f} M/s)")

    if not args.no_pysph:
        print("\nPySPH on the same geometry, dx, h = 1.5 dx, Wendland C2, 2 OpenMP threads")
        for name, dx in SIZES.items():
            steps = max(10, int(STEPS[name] * args.steps_scale / 3))
            for scheme in ("wcsph", "wcsph_delta"):
                r = run_pysph(dx, steps, scheme)
                if r is None:
                    print("  PySPH not available: run benchmarks/setup_pysph.sh first")
                    break
                rows["pysph"][f"{name}/{scheme}"] = r
                ours = rows["ours"][name]["particle_steps_per_s"]
                print(f"  {name:5s} {scheme:12s} N = {r['n_particles']:7d}  {r['particle_steps_per_s'] / 1e6:6.2f} M/s   "
                      f"oceansph / PySPH = {ours / r['particle_steps_per_s']:.2f}")
            else:
                continue
            break
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
