"""Refit standing-wave runs over a common window, so that runs of different length compare like
with like (benchmarks/results/two_phase.md, "A standing wave").

    python benchmarks/standing_wave_refit.py --t-end 5.5 RUN_FOLDER [RUN_FOLDER ...]

For each run folder of `oceansph run standing_wave`, the mode's signal and the energy columns
over t <= t_end (s) go through the study's own fit (studies.standing_wave.fit_mode) and energy
budget; one line a run: dx, phases, gamma from the fit and from the energy (1/s), omega's error.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from coupling.output import read_series  # noqa: E402
from studies.standing_wave import energy_budget, fit_mode, mode_signal  # noqa: E402
from wavemaker import standing_wave  # noqa: E402


def refit(folder: Path, t_end: float) -> dict:
    """The fit and energy budget of one run's records over t <= t_end (s)."""
    par = json.loads((folder / "summary.json").read_text())["parameters"]
    s = read_series(folder)
    keep = s["time"] <= t_end + 1e-9
    cut = {name: values[keep] for name, values in s.items()}
    t = cut["time"]
    k, omega = standing_wave(par["width"], par["depth"], par["g"])
    popt, _ = fit_mode(t, mode_signal(cut, par["width"], k), par["amplitude"], omega)
    budget = energy_budget(t, cut, 2 * math.pi / omega, par["phases"] == 2)
    return {"dx": par["dx"], "phases": par["phases"], "t_last": float(t[-1]), "gamma_per_s": float(popt[1]),
            "gamma_from_energy_per_s": budget.get("gamma_from_energy_per_s", math.nan),
            "omega_rel_err": float(popt[2] / omega - 1.0)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, required=True, help="the common window's end (s)")
    ap.add_argument("folders", nargs="+", type=Path, help="run folders of oceansph run standing_wave")
    args = ap.parse_args()
    print("| run | dx (m) | phases | window end (s) | gamma fit (1/s) | gamma from energy (1/s) | omega error |")
    print("|---|---|---|---|---|---|---|")
    for folder in args.folders:
        r = refit(folder, args.t_end)
        print(f"| {folder.name} | {r['dx']:g} | {r['phases']} | {r['t_last']:.2f} | {r['gamma_per_s']:.4f} | "
              f"{r['gamma_from_energy_per_s']:.4f} | {100 * r['omega_rel_err']:+.1f} % |")


if __name__ == "__main__":
    main()
