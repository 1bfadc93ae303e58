"""The wave tank's elevations at the gauges, one phase against two, with the stream-function
wave (the paper's Fig. 12), and the water on the beach of both runs (its Fig. 14 c, d), from
two finished (or stopped) run folders of the same tank:

    python benchmarks/tank_phases_plot.py ONE_PHASE_FOLDER TWO_PHASE_FOLDER --t0 12 --t1 16.4 --out PREFIX

Writes PREFIX_elevation.png (a panel per gauge over t0-t1, s) and PREFIX_beach.png (each
run's snapshot nearest to the two-phase run's snapshot_time, or to --beach-t).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.phase_comparison import beach_plot  # noqa: E402
from coupling.output import read_series  # noqa: E402
from studies.params import resolve  # noqa: E402
from studies.wave_tank import Params  # noqa: E402
from wavemaker import arrival_time, wave_for_piston  # noqa: E402


def saved_params(folder: Path) -> Params:
    """The wave tank's parameters a run folder's summary.json saved."""
    saved = json.loads((folder / "summary.json").read_text())["parameters"]
    return resolve(Params, saved)


def elevation_plot(one: Path, two: Path, t0: float, t1: float, path: Path) -> None:
    """Elevation (m) at each gauge over t0-t1 (s): both runs and the stream-function wave."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = saved_params(two)
    piston = p.piston()
    stream = wave_for_piston(piston, "stream", order=p.theory_order)
    series = {label: read_series(folder) for label, folder in (("one phase", one), ("two phases", two))}
    fig, axes = plt.subplots(len(p.gauge_positions), 1, figsize=(8, 2.6 * len(p.gauge_positions)), dpi=120,
                             sharex=True)
    for ax, x in zip(np.atleast_1d(axes), p.gauge_positions):
        for (label, s), colour in zip(series.items(), ("C0", "C1")):
            t = s["time"]
            keep = (t >= t0) & (t <= t1)
            eta = s[f"eta_x{x:g}"] - s[f"eta_x{x:g}"][0]  # the gauge's still-water reading is the datum
            ax.plot(t[keep], eta[keep], color=colour, lw=1.2, label=f"SPH, {label}")
        tt = np.linspace(max(t0, arrival_time(piston, x)), t1, 2000)
        ax.plot(tt, stream.elevation(x, tt), "k--", lw=1.0, label=f"stream function (order {p.theory_order})")
        ax.set_ylabel(f"eta at x = {x:g} m (m)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, ncol=3, loc="upper right")
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(f"Wave tank, dx = {p.dx} m: elevations, one phase against two (the paper's Fig. 12)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("one", type=Path, help="the one-phase run folder")
    ap.add_argument("two", type=Path, help="the two-phase run folder")
    ap.add_argument("--t0", type=float, default=12.0, help="start of the plotted time (s)")
    ap.add_argument("--t1", type=float, default=16.0, help="end of the plotted time (s)")
    ap.add_argument("--beach-t", type=float, default=None, help="the beach snapshot's time (s; default the "
                    "two-phase run's snapshot_time)")
    ap.add_argument("--out", type=Path, required=True, help="prefix of the PNG files")
    args = ap.parse_args(argv)
    if not args.t1 > args.t0:
        ap.error(f"--t1 ({args.t1}) must exceed --t0 ({args.t0})")
    elevation_plot(args.one, args.two, args.t0, args.t1, Path(f"{args.out}_elevation.png"))
    p = saved_params(args.two)
    beach_t = p.snapshot_time if args.beach_t is None else args.beach_t
    beach_plot(args.one, args.two, beach_t, Path(f"{args.out}_beach.png"), p.dx, p.flat_length - 0.5,
               float(p.bed[-1, 0]), p.depth + p.freeboard)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
