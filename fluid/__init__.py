"""oceansph fluid engine: weakly-compressible SPH in 2D (one or two phases)."""
import os

# numba's OpenMP threads spin-wait at every barrier by default; with any other job on
# the cores a spinning thread is descheduled and each parallel pass stalls for a time
# slice (measured here: 40 ms instead of 5 ms a step on 2 busy cores).  Passive
# waiting avoids that; a user's own setting wins.
os.environ.setdefault("OMP_WAIT_POLICY", "passive")
from .eos import PhaseEOS
from .options import FluidOptions
from .particles import KIND_FLUID, KIND_MOVING, KIND_WALL, PHASE_AIR, PHASE_WATER, ParticleSet
from .solver import FluidSolver, GroupKinematics, SimulationError
from .state import FluidState

__all__ = [
    "PhaseEOS", "FluidOptions", "ParticleSet", "FluidSolver", "GroupKinematics", "SimulationError", "FluidState",
    "KIND_FLUID", "KIND_WALL", "KIND_MOVING", "PHASE_WATER", "PHASE_AIR",
]
