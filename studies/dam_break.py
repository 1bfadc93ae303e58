"""The paper's dam break (Fig. 2, section 3.1), one phase: a water column H high
and L long released in a closed tank; pressure on the right wall against the
Buchner (2002) experiment in P/(rho g H) vs t sqrt(g/H).

The reference is for H = 0.6 m; Froude scaling maps it onto the paper's
H = 0.3 m (studies/reference_data/dam_break/README.md).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from coupling import RunResult, Scene, Schedule
from coupling.output import read_series, read_snapshot
from fluid.probes import MaxSpeed, PressureProbe, SurgeFront

from .params import require
from .plots import curves, particles
from .numerics import Numerics
from .registry import Study
from .tank import moving_average, water_in_box

REF = Path(__file__).parent / "reference_data" / "dam_break"
PAPER_DX = 0.0025
PAPER_DT = 5e-5
SNAPSHOT_TSTAR = 6.4


@dataclass
class Params(Numerics):
    """Dam break.  Lengths in m; the paper's dt is 5e-5 s at dx = 0.0025 (see Numerics
    for dt_mode); t_end None: 8 sqrt(H/g);
    ``smoothing``: width in t sqrt(g/H) of the running mean the figures are taken from."""

    dx: float = PAPER_DX
    H: float = 0.3
    L: float = 0.6
    tank_length: float = 1.6
    tank_height: float = 0.6
    wall_layers: int = 3
    t_end: float | None = None
    snapshot_interval: float = 0.05
    smoothing: float = 0.05

    def __post_init__(self) -> None:
        super().__post_init__()
        require(self.H > 0 and self.L > 0, "H", "the water column needs positive H and L")
        require(self.L <= self.tank_length, "L", f"water ({self.L} m long) outside the tank ({self.tank_length} m)")
        require(self.H <= self.tank_height, "H", f"water ({self.H} m high) outside the tank ({self.tank_height} m)")
        require(self.dx <= self.H / 10, "dx", f"{self.dx} m is too coarse for H = {self.H} m (need dx <= H/10)")
        require(self.wall_layers >= 3, "wall_layers", "need at least 3 layers to fill the kernel support (h = 1.5 dx)")
        require(self.t_end is None or self.t_end > 0, "t_end", f"must be positive, got {self.t_end}")
        require(self.snapshot_interval > 0, "snapshot_interval", "must be positive")

    @property
    def time_scale(self) -> float:
        """sqrt(H/g) (s)."""
        return math.sqrt(self.H / self.g)

    @property
    def run_time(self) -> float:
        return self.t_end if self.t_end is not None else 8.0 * self.time_scale

    @property
    def step(self) -> float | None:
        return self.time_step(PAPER_DT, PAPER_DX)


def build(p: Params) -> Scene:
    opt = p.fluid_options(p.H)
    c0 = opt.c_max
    solver = water_in_box(opt, (0.0, 0.0, p.L, p.H), (p.tank_length, p.tank_height), p.wall_layers,
                          closed_top=True, still_level=p.H)
    probes = [
        PressureProbe("p1", p.tank_length, 0.2667 * p.H),
        PressureProbe("p2", p.tank_length, 0.9733 * p.H),
        SurgeFront("front", 2.0 * p.dx),
        MaxSpeed(),
    ]
    params = asdict(p) | {"c0": c0, "dt_used": p.step, "t_end_used": p.run_time,
                          "mach": math.sqrt(2 * p.g * p.H) / c0}
    return Scene("dam_break", solver, p.run_time, p.step, params, probes, Schedule(steps=1),
                 Schedule(interval=p.snapshot_interval), snapshot_times=(SNAPSHOT_TSTAR * p.time_scale,), cfl=p.cfl)


def load_reference(name: str) -> np.ndarray:
    """(t*, value) columns of a reference CSV: comment lines (#), one header line, data."""
    lines = [ln for ln in (REF / name).read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    return np.loadtxt(lines[1:], delimiter=",", ndmin=2)


def pressure_figures(tstar: np.ndarray, pstar: np.ndarray, exp: np.ndarray) -> dict:
    """First peak, plateau, second peak and rms difference from the experiment (P1)."""
    def peak(lo, hi):
        m = (tstar >= lo) & (tstar <= hi) & np.isfinite(pstar)
        if not m.any():
            return float("nan"), float("nan")
        k = np.argmax(np.where(m, pstar, -np.inf))
        return float(pstar[k]), float(tstar[k])

    first, first_t = peak(2.0, 3.3)
    second, second_t = peak(5.5, 7.0)
    plateau = (tstar >= 3.3) & (tstar <= 5.0)
    window = (exp[:, 0] >= 2.0) & (exp[:, 0] <= 7.0) & (exp[:, 0] <= tstar[-1])
    sim = np.interp(exp[window, 0], tstar, pstar)
    return {
        "p1_first_peak": first,
        "p1_first_peak_t": first_t,
        "p1_plateau_mean": float(np.nanmean(pstar[plateau])) if plateau.any() else float("nan"),
        "p1_second_peak": second,
        "p1_second_peak_t": second_t,
        "p1_rms_vs_experiment": float(np.sqrt(np.nanmean((sim - exp[window, 1]) ** 2))) if window.any() else float("nan"),
    }


def report(p: Params, scene: Scene, result: RunResult, folder: Path) -> dict:
    s = read_series(folder)
    ts = s["time"] / p.time_scale
    scale = 1000.0 * p.g * p.H
    p1 = moving_average(ts, s["p1"] / scale, p.smoothing)
    p2 = moving_average(ts, s["p2"] / scale, p.smoothing)
    exp1 = load_reference("buchner2002_exp_pressure_P1.csv")
    exp2 = load_reference("buchner2002_exp_pressure_P2.csv")
    src = "Buchner (2002) experiment, via Marrone et al. (2011)"
    curves(folder / "pressure_p1.png", f"Dam break, P1 on the right wall (z = 0.2667 H), dx = {p.dx} m",
           "t sqrt(g/H)", "P / (rho g H)",
           [{"x": ts, "y": s["p1"] / scale, "label": "SPH, raw", "color": "0.75", "lw": 0.6},
            {"x": ts, "y": p1, "label": f"SPH, running mean over {p.smoothing} t*", "color": "C0"},
            {"x": exp1[:, 0], "y": exp1[:, 1], "label": src, "style": "o"}], xlim=(0, ts[-1]), ylim=(-0.2, 1.6))
    curves(folder / "pressure_p2.png", f"Dam break, P2 on the right wall (z = 0.9733 H), dx = {p.dx} m",
           "t sqrt(g/H)", "P / (rho g H)",
           [{"x": ts, "y": p2, "label": f"SPH, running mean over {p.smoothing} t*", "color": "C0"},
            {"x": exp2[:, 0], "y": exp2[:, 1], "label": src, "style": "o"}], xlim=(0, ts[-1]), ylim=(-0.2, 1.0))
    figures = pressure_figures(ts, p1, exp1)
    try:
        snap = read_snapshot(folder, SNAPSHOT_TSTAR * p.time_scale)
        particles(folder / "snapshot_tstar_6.4.png", snap, "p",
                  f"Dam break (one phase), t sqrt(g/H) = {snap['time'] / p.time_scale:.2f}", "P / (rho g H)",
                  p.dx, scale=scale, vmin=0.0, vmax=1.2)
    except ValueError:
        pass
    u_max = float(np.nanmax(s["u_max"]))
    c0 = scene.params["c0"]
    figures |= {"c0": c0, "mach_sqrt_2gH_over_c0": scene.params["mach"], "max_u": u_max, "mach_max_u": u_max / c0}
    if p.step is not None:
        figures["max_cfl"] = p.step * (c0 + u_max) / (p.h_factor * p.dx)
    return figures


STUDY = Study("dam_break", "the paper's dam break (Fig. 2), wall pressure vs Buchner's experiment", Params, build,
              report, quick={"dx": 0.01, "t_end": 0.2})
