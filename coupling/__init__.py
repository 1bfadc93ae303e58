"""oceansph coupling layer: participants, coupling schemes, the co-simulation loop and run output."""
from .loop import BodySeries, RunResult, Scene, run_scene, write_summary
from .participants import (
    BodyParticipant,
    FixedStructure,
    FluidParticipant,
    Participant,
    PrescribedMotion,
    StructureParticipant,
)
from .schedule import Schedule
from .schemes import SCHEMES, CouplingScheme, ExplicitScheme, ImplicitScheme, StepReport, make_scheme

__all__ = [
    "Scene", "RunResult", "run_scene", "write_summary", "BodySeries",
    "Participant", "StructureParticipant", "PrescribedMotion", "FixedStructure", "BodyParticipant",
    "FluidParticipant", "Schedule", "SCHEMES", "CouplingScheme", "ExplicitScheme", "ImplicitScheme", "StepReport",
    "make_scheme",
]
