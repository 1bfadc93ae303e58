"""Hydrostatics: a water column at rest in a tank (the engine's first analytic check).

Pass: after 1 s the bed pressure is within 2 % of rho g d, and max |u| stays
below 1 % of sqrt(g d) all along.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from coupling import RunResult, Scene, Schedule
from coupling.output import read_series
from fluid.probes import MaxSpeed, PressureProbe

from .params import require
from .plots import curves
from .numerics import Numerics
from .registry import Study
from .tank import water_in_box


@dataclass
class Params(Numerics):
    """Hydrostatic tank: width (m), depth d (m), c0 = c0_factor sqrt(g d), run t_end (s)."""

    delta_form: str = "antuono"
    depth: float = 0.5
    width: float = 0.5
    t_end: float = 1.0
    dt_mode: str = "cfl"
    wall_layers: int = 3

    def __post_init__(self) -> None:
        super().__post_init__()
        require(self.depth > 0, "depth", f"must be positive (m), got {self.depth}")
        require(self.width > 0, "width", f"must be positive (m), got {self.width}")
        require(self.width >= 4 * self.dx, "width", f"{self.width} m is fewer than 4 particles wide (dx = {self.dx} m)")
        require(self.dx <= self.depth / 8, "dx", f"{self.dx} m is too coarse for a depth of {self.depth} m (need dx <= d/8)")
        require(self.t_end > 0, "t_end", f"must be positive, got {self.t_end}")
        require(self.wall_layers >= 3, "wall_layers", "need at least 3 layers to fill the kernel support (h = 1.5 dx)")
        require(self.wall_layers <= 10, "wall_layers", f"{self.wall_layers} layers: 3 fill the kernel support, "
                "more than 10 only cost particles")


    @property
    def depth_scale(self) -> float:
        return self.depth

    @property
    def particle_estimate(self) -> float:
        """The water and the walls of an open box 1.5 d high."""
        t = self.wall_layers * self.dx
        h = 1.5 * self.depth
        return (self.width * self.depth + (self.width + 2 * t) * (h + t) - self.width * h) / self.dx ** 2


def build(p: Params) -> Scene:
    opt = p.fluid_options(p.depth)
    c0 = opt.c_max
    solver = water_in_box(opt, (0.0, 0.0, p.width, p.depth), (p.width, 1.5 * p.depth), p.wall_layers,
                          closed_top=False, still_level=p.depth)
    probes = [PressureProbe("p_bottom", 0.5 * p.width, 0.0), MaxSpeed()]
    return Scene("hydrostatic", solver, p.t_end, p.step, asdict(p) | {"c0": c0}, probes,
                 Schedule(interval=p.t_end / 200), Schedule(interval=p.t_end / 4), cfl=p.cfl)


def report(p: Params, scene: Scene, result: RunResult, folder: Path) -> dict:
    s = read_series(folder)
    t, pb, umax = s["time"], s["p_bottom"], s["u_max"]
    ref = 1000.0 * p.g * p.depth
    late = t >= t[-1] - 0.1 * p.t_end
    curves(folder / "bottom_pressure.png", "Hydrostatic tank: bed pressure", "t (s)", "p / (rho g d)",
           [{"x": t, "y": pb / ref, "label": "SPH, bed centre (eq. 8 extrapolation)"},
            {"x": t, "y": np.ones_like(t), "label": "rho g d", "style": "--", "color": "k"}])
    return {
        "p_bottom_rel_err": float(abs(np.nanmean(pb[late]) - ref) / ref),
        "max_u_over_sqrt_gd": float(np.nanmax(umax) / math.sqrt(p.g * p.depth)),
        "c0": scene.params["c0"],
    }


STUDY = Study("hydrostatic", "water column at rest in a tank (bed pressure vs rho g d)", Params, build, report,
              quick={"dx": 0.025, "t_end": 0.3})
