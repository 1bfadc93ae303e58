"""What each study's step costs, pass by pass, run as `oceansph run` runs it.

    python benchmarks/pass_costs.py STUDY [STUDY ...] --dx DX --t-start T0 --t-end T1 [--set key=value ...]

Each study is run from rest to T1 s through the coupling loop (coupling.loop.run_scene:
its scheme, participants, probes and output, into a temporary folder), with the fluid
solver's passes and the loop's probe sampling timed from T0 s on, so the window is the
flowing part of the run.  Printed per study: particles, steps in the window, particle-steps
per second of the whole loop, and each part's cost per particle-step (ns) and share:
the passes (density gradient, continuity, walls, momentum, fused, forces on groups,
neighbour-list rebuilds, open-boundary buffers), "integrator" (kicks, drifts, EOS, guard,
shifting), "probes" (the loop's sampling), and "coupling and output" (the rest: the scheme,
body solvers, the paddle's kinematics, coupling.csv and run.h5).  Run it on a quiet machine.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

PASSES = ("_continuity", "_walls", "_momentum", "_fused", "_forces", "_rebuild", "_buffers")


def profile(study: str, dx: float, t_start: float, t_end: float, sets: dict) -> dict:
    import coupling.loop as loop
    from studies.runner import prepare

    ready = prepare(study, {"dx": dx, "t_end": t_end} | sets, force=True)
    scene = ready.study.build(ready.params)
    solver = scene.solver
    times: dict[str, float] = {}

    def timed(name, fn):
        def run(*a, **k):
            t0 = time.perf_counter()
            out = fn(*a, **k)
            if solver.t >= t_start:
                times[name] = times.get(name, 0.0) + time.perf_counter() - t0
            return out
        return run

    for name in PASSES:
        setattr(solver, name, timed(name.strip("_"), getattr(solver, name)))
    # Antuono's own gradient pass runs inside _continuity / _fused: time it apart (with
    # antuono_gradient "with_momentum" there is none: the momentum pass sums the gradient)
    if solver.rho_grad is not None:
        import fluid.solver as fs
        grad = fs.density_gradient_pass
        fs.density_gradient_pass = timed("density gradient", grad)
    sample = loop._sample
    loop._sample = timed("probes", sample)
    step = solver.step
    window = {"steps": 0, "wall": 0.0}

    def timed_step(*a, **k):
        t0 = time.perf_counter()
        out = step(*a, **k)
        if solver.t > t_start:
            window["steps"] += 1
            window["wall"] += time.perf_counter() - t0
        return out

    solver.step = timed_step
    t_loop = {}
    advance = scene.scheme.advance

    def timed_advance(*a, **k):
        t0 = time.perf_counter()
        out = advance(*a, **k)
        if solver.t > t_start:
            t_loop["advance"] = t_loop.get("advance", 0.0) + time.perf_counter() - t0
        return out

    scene.scheme.advance = timed_advance
    t_first = {}
    bar_update = loop.Progress.update

    def mark(self, n_steps, t, *a, **k):  # the loop's clock from the window's start on
        if t >= t_start and "t0" not in t_first:
            t_first["t0"] = time.perf_counter()
        return bar_update(self, n_steps, t, *a, **k)

    loop.Progress.update = mark
    try:
        with tempfile.TemporaryDirectory() as tmp:
            loop.run_scene(scene, Path(tmp), progress=False)
            total = time.perf_counter() - t_first["t0"]
    finally:
        loop._sample = sample
        loop.Progress.update = bar_update
        if solver.rho_grad is not None:
            fs.density_gradient_pass = grad
    n = solver.n_particles
    steps = window["steps"]
    if "density gradient" in times:  # it was counted inside continuity / fused as well
        for k in ("continuity", "fused"):
            if k in times:
                times[k] -= times["density gradient"]
    times["integrator"] = window["wall"] - sum(v for k, v in times.items() if k != "probes")
    times["coupling and output"] = total - window["wall"] - times.get("probes", 0.0)
    return {"study": study, "dx": dx, "n_particles": n, "n_fluid": solver.fluid.n, "steps": steps, "wall_s": total,
            "rate": n * steps / total, "ns": {k: 1e9 * v / (n * steps) for k, v in times.items()}}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("studies", nargs="+")
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--t-start", type=float, required=True, help="start of the timed window (s)")
    ap.add_argument("--t-end", type=float, required=True, help="end of the run (s)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--json", type=Path, help="append each study's row as a JSON line")
    args = ap.parse_args()
    sets = {}
    for item in args.set:
        k, _, v = item.partition("=")
        try:
            sets[k] = json.loads(v)
        except ValueError:
            sets[k] = v
    for study in args.studies:
        r = profile(study, args.dx, args.t_start, args.t_end, sets)
        print(f"\n{study} dx {args.dx}: {r['n_particles']:,} particles ({r['n_fluid']:,} fluid), {r['steps']} steps "
              f"in [{args.t_start}, {args.t_end}] s: {r['rate'] / 1e6:.2f} M particle-steps/s, "
              f"{1e9 / r['rate']:.0f} ns per particle-step")
        for k, v in sorted(r["ns"].items(), key=lambda kv: -kv[1]):
            print(f"  {k:20s} {v:7.1f} ns  {100 * v * r['rate'] / 1e9:5.1f} %")
        if args.json:
            with open(args.json, "a") as f:
                f.write(json.dumps(r) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
