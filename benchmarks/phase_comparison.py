"""One phase against two: run a study with phases=1 and phases=2 (every other parameter the
same), tabulate each numeric figure of the two summaries, their difference and the cost of
each run, and for the dam break overlay the water of both runs at t sqrt(g/H) = 6.4 (the
paper's Fig. 3).

    python benchmarks/phase_comparison.py dam_break --dx 0.01 [--set key=value ...] [--out DIR]

Writes DIR/phases=1, DIR/phases=2 (ordinary run folders; an existing completed one is
reused, so the two can be run apart; benchmarks/option_comparison.py), DIR/comparison.md and, for the dam break,
DIR/cavity_tstar_6.4.png (and the pressure at P4); for the wave tank DIR/beach_t16.png, the
water on the beach at the snapshot time in both runs with the splash ringed (the paper's Fig.
14 c, d).  The dam break runs both in the two-phase default tank (lid at 2 H) unless
tank_height is set, and every study runs both at the paper's h = 1.5 dx (two phases' default;
one phase defaults to 2 dx in the dam break and the wave tank) unless h_factor is set.  A parameter of the air alone (c_air, mu_air) goes to both runs; one phase
ignores it.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path


ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.option_comparison import compare  # noqa: E402
from studies.params import parse_overrides  # noqa: E402

def cavity_plot(one: Path, two: Path, t: float, path: Path, dx: float) -> None:
    """The water of both runs at time t (s): one phase in blue, two phases in orange (Fig. 3)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from coupling.output import read_snapshot
    from fluid import KIND_FLUID

    fig, ax = plt.subplots(figsize=(9, 4), dpi=120)
    for folder, colour, label in ((one, "C0", "one phase"), (two, "C1", "two phases (air not shown)")):
        snap = read_snapshot(folder, t)
        water = (snap["kind"] == KIND_FLUID) & (snap["phase"] == 0)
        ax.scatter(snap["pos"][water, 0], snap["pos"][water, 1], s=(300 * dx) ** 2, c=colour, alpha=0.5,
                   linewidths=0, label=f"{label}, t = {snap['time']:.3f} s")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("Dam break: the water at t sqrt(g/H) = 6.4 (the paper's Fig. 3)", fontsize=10)
    ax.legend(fontsize=8, markerscale=4)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def pressure_plot(one: Path, two: Path, path: Path, H: float, g: float) -> None:
    """P at 0.2667 H on the right wall (Buchner's P1, the study's p4) of both runs, smoothed as
    the study smooths it, with Buchner's experiment (the paper's Fig. 5)."""
    from coupling.output import read_series
    from studies.dam_break import BUCHNER_SENSORS, SOURCE_BUCHNER, load_reference
    from studies.plots import curves
    from studies.pressure_analysis import smoothed

    lines = []
    for folder, label in ((one, "one phase"), (two, "two phases")):
        s = read_series(folder)
        ts = s["time"] / math.sqrt(H / g)
        lines.append({"x": ts, "y": smoothed(ts, s["p4"] / (1000.0 * g * H), 0.05), "label": f"SPH, {label}"})
    ref = load_reference(BUCHNER_SENSORS["p4"][0])
    lines.append({"x": ref[:, 0], "y": ref[:, 1], "label": SOURCE_BUCHNER, "style": "o"})
    curves(path, "Dam break: pressure at 0.2667 H on the right wall (the paper's Fig. 5)", "t sqrt(g/H)",
           "P / (rho g H)", lines, xlim=(0, 8), ylim=(-0.2, 2.0))


def beach_plot(one: Path, two: Path, t: float, path: Path, dx: float, x0: float, x1: float, top: float) -> None:
    """The water on the beach (x0-x1, up to ``top``, m) at time t (s) of both runs, above one
    another, coloured by the horizontal velocity, the splash (studies.fields.detached_water)
    ringed in red: the paper's Fig. 14 c (one phase) and d (two phases, air not shown)."""
    from coupling.output import read_snapshot
    from fluid import KIND_FLUID
    from studies.fields import detached_water
    from studies.plots import particle_panels
    from studies.wave_tank import SPLASH_LINK, without_air

    panels = []
    for folder, label in ((one, "one phase"), (two, "two phases (air not shown)")):
        snap = without_air(read_snapshot(folder, t))
        torn = detached_water(snap["pos"][snap["kind"] == KIND_FLUID], dx, SPLASH_LINK)
        panels.append((snap, label, torn, f"splash: {int(torn.sum())} particles"))
    particle_panels(path, panels, "u", "u (m/s)", dx, xlim=(x0, x1), ylim=(0.0, top), vmin=-0.6, vmax=0.6,
                    suptitle="Wave tank: the water on the beach (the paper's Fig. 14 c, d)")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--dx", type=float, default=None, help="particle spacing (m)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a parameter of both runs")
    ap.add_argument("--out", type=Path, default=None, help="folder (default runs/phase_comparison/STUDY)")
    args = ap.parse_args(argv)
    values: dict = dict(parse_overrides(args.set))
    if args.dx is not None:
        values["dx"] = args.dx
    if "phases" in values:
        ap.error("--set phases: this script runs both")
    if args.study == "dam_break" and "tank_height" not in values:  # the same tank for both: the two-phase default, 2 H
        values["tank_height"] = 2.0 * float(values.get("H", 0.3))
    if "h_factor" not in values:  # the same kernel for both: two phases' default, the paper's 1.5 dx
        values["h_factor"] = 1.5
    out = args.out or ROOT / "runs" / "phase_comparison" / args.study
    print(compare(args.study, values, "phases", ("1", "2"), out, "python benchmarks/phase_comparison.py "
                  + " ".join(sys.argv[1:] if argv is None else argv)))
    if args.study == "dam_break":
        t = 6.4 * math.sqrt(float(values.get("H", 0.3)) / float(values.get("g", 9.81)))
        cavity_plot(out / "phases=1", out / "phases=2", t, out / "cavity_tstar_6.4.png",
                    float(values.get("dx", 0.0025)))
        pressure_plot(out / "phases=1", out / "phases=2", out / "pressure_p_0.2667H.png",
                      float(values.get("H", 0.3)), float(values.get("g", 9.81)))
    if args.study == "wave_tank":
        from studies.params import resolve
        from studies.wave_tank import Params

        p = resolve(Params, values | {"phases": 2})
        beach_plot(out / "phases=1", out / "phases=2", p.snapshot_time, out / "beach_t16.png", p.dx,
                   p.flat_length - 0.5, float(p.bed[-1, 0]), p.depth + p.freeboard)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
