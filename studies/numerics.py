"""The SPH numerics every study shares, as one parameter block."""
from __future__ import annotations

from dataclasses import dataclass

from fluid import FluidOptions

from .params import require
from .tank import sound_speed, water_eos


@dataclass
class Numerics:
    """dx (m); h = h_factor dx; kernel; alpha: artificial viscosity (eq. 5) or None; delta:
    density diffusion (eq. 3) or None, in delta_form "molteni" or "antuono"; c0 = c0_factor
    sqrt(g d) with the study's depth scale d; wall_shear (FluidOptions); mu: laminar dynamic viscosity
    (Pa s) or None; g (m/s^2).  Time step: dt_mode "fixed" uses dt (s), or where dt is
    None the study's paper dt scaled with dx (a constant CFL number); "cfl" takes each
    step's dt from eqs. 17-19 with the CFL number ``cfl``."""

    dx: float = 0.01
    h_factor: float = 1.5
    kernel: str = "wendland_c2"
    alpha: float | None = 0.05
    delta: float | None = 0.1
    delta_form: str = "molteni"
    c0_factor: float = 10.0
    wall_shear: str = "none"
    mu: float | None = None
    g: float = 9.81
    dt: float | None = None
    dt_mode: str = "fixed"
    cfl: float = 0.25

    def __post_init__(self) -> None:
        require(self.dx > 0, "dx", f"must be positive, got {self.dx}")
        require(self.c0_factor > 0, "c0_factor", f"must be positive, got {self.c0_factor}")
        require(self.g >= 0, "g", f"must be >= 0, got {self.g}")
        require(self.dt_mode in ("fixed", "cfl"), "dt_mode", f"must be 'fixed' or 'cfl', got {self.dt_mode!r}")
        require(self.dt is None or self.dt > 0, "dt", f"must be positive, got {self.dt}")
        require(0 < self.cfl <= 1, "cfl", f"must be in (0, 1], got {self.cfl}")

    def time_step(self, paper_dt: float | None = None, paper_dx: float | None = None) -> float | None:
        """The fixed dt (s), or None where each step takes it from eqs. 17-19 (dt_mode "cfl")."""
        if self.dt_mode == "cfl":
            return None
        if self.dt is not None:
            return self.dt
        require(paper_dt is not None and paper_dx is not None, "dt",
                "dt_mode 'fixed' needs a dt for this study (or set dt_mode=cfl)")
        return paper_dt * self.dx / paper_dx

    def fluid_options(self, depth_scale: float) -> FluidOptions:
        """FluidOptions for water with c0 = c0_factor sqrt(g depth_scale) and gravity along -z."""
        c0 = sound_speed(self.c0_factor, self.g, depth_scale)
        return FluidOptions(dx=self.dx, phases=(water_eos(c0),), h_factor=self.h_factor, kernel=self.kernel,
                            gravity=(0.0, -self.g), alpha=self.alpha, delta=self.delta, delta_form=self.delta_form,
                            wall_shear=self.wall_shear, mu=None if self.mu is None else (self.mu,))
