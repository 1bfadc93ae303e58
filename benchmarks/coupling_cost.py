"""Cost of the coupling layer per step against the fluid step, on a box floating in a
tank of about 20k particles (the section-3.5 box, 0.3 x 0.2 m of 500 kg/m^3, in water
0.4 m deep, released 0.02 m above its draft).

Runs the same scene three times through coupling.run_scene: the box held fixed (the fluid
step alone, no moving group), the box free under the explicit scheme, and under the
implicit one.  Within each coupled run the fluid's own step time is measured
(FluidParticipant.wall_s), so the layer's share (body solver, Hermite kinematics, load
extrapolation, the exchange log) comes from one run, not from the difference of two
noisy runs.  Prints a table and writes benchmarks/results/coupling_cost.json.

    NUMBA_NUM_THREADS=1 python benchmarks/coupling_cost.py [--dx 0.005] [--steps 200]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

from bodies import BodySpec
from coupling import BodyParticipant, FixedStructure, Scene, Schedule, run_scene
from fluid.probes import GroupForce
from studies.box_tank import BOX_GROUP, box_in_tank
from studies.numerics import Numerics


def _scene(dx: float, width: float, steps: int, participant: str, coupling: str) -> Scene:
    opt = Numerics(dx=dx, delta_form="antuono").fluid_options(0.4)
    box = box_in_tank(opt, width=width, lift=0.02)
    if participant == "fixed":
        part = FixedStructure(box.centre, name="box")
    else:
        spec = BodySpec.box(box.length, box.height, 500.0, centre_of_mass=box.centre, dofs="all")
        part = BodyParticipant.from_spec(participant, spec, name="box")
    dt = opt.max_stable_dt(0.0, 0.25)
    return Scene("coupling_cost", box.solver, steps * dt * (1 - 1e-9), dt, {}, [GroupForce("box", BOX_GROUP)],
                 Schedule(steps=10), participants={BOX_GROUP: part}, coupling=coupling)


def measure(dx: float, width: float, steps: int, participant: str, coupling: str) -> dict:
    scene = _scene(dx, width, steps, participant, coupling)
    with tempfile.TemporaryDirectory() as folder:
        t0 = time.perf_counter()
        result = run_scene(scene, Path(folder), progress=False)
        wall = time.perf_counter() - t0
    c = result.coupling
    n = result.n_steps
    fluid_ms = 1e3 * c["fluid_wall_s"] / n
    layer_ms = 1e3 * (c["coupling_wall_s"] - c["fluid_wall_s"] + c["log_wall_s"]) / n
    fluid_steps = c["iterations_mean"]
    return {"participant": participant, "coupling": coupling, "particles": scene.solver.n_particles, "steps": n,
            "wall_s": wall, "fluid_ms_per_fluid_step": fluid_ms / fluid_steps, "fluid_ms_per_step": fluid_ms,
            "layer_ms_per_step": layer_ms, "layer_share": layer_ms / fluid_ms, "log_ms_per_step": 1e3 * c["log_wall_s"] / n,
            "fluid_steps_per_step": fluid_steps, "fluid_steps_max": c["iterations_max"],
            "steps_not_converged": c["steps_not_converged"], "error": result.error}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dx", type=float, default=0.005)
    ap.add_argument("--width", type=float, default=1.3)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=2, help="runs of each case (the spread shows the noise)")
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "coupling_cost.json")
    a = ap.parse_args()
    measure(0.02, 1.2, 5, "rigid", "implicit")  # compile / warm the caches
    rows = []
    for _ in range(a.repeat):
        for participant, coupling in (("fixed", "explicit"), ("rigid", "explicit"), ("rigid", "implicit")):
            rows.append(measure(a.dx, a.width, a.steps, participant, coupling))
            r = rows[-1]
            print(f"{r['participant']:6s} {r['coupling']:8s} {r['particles']:6d} particles, {r['steps']} steps: "
                  f"fluid {r['fluid_ms_per_step']:7.2f} ms/step ({r['fluid_steps_per_step']:.2f} fluid steps of "
                  f"{r['fluid_ms_per_fluid_step']:.2f} ms), coupling layer {r['layer_ms_per_step']:.3f} ms/step "
                  f"= {100 * r['layer_share']:.2f} % (log {r['log_ms_per_step']:.3f} ms)", flush=True)
    out = {"machine": platform.processor() or platform.machine(), "cpus": os.cpu_count(),
           "numba_threads": os.environ.get("NUMBA_NUM_THREADS", "default"), "load_average": os.getloadavg(),
           "dx": a.dx, "rows": rows}
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
