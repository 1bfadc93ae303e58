"""A checkpoint of the fluid engine, so that a step can be repeated (implicit coupling)
and a run can be resumed.

A ``FluidState`` holds copies of everything a step reads or writes: every array of the
fluid and solid particle sets (in their current, cell-sorted order), the solver's work
arrays (each phase's wall states and ghost velocities, particle and group forces,
the group table, the guard), the clock and statistics (t, n_steps, u_max, max_cfl) and
the neighbourhood (cell lists, Verlet lists, reference positions of the last build,
solids' displacement since it).  Restoring copies the state back into the solver's live
arrays, so the restored step runs the same floating-point operations in the same order
and reproduces the original step to the last bit.

Saving into an existing ``FluidState`` (``save_state(into=state)``) and restoring reuse
its buffers: no allocation, unless a Verlet list has been reallocated between the two.
The neighbourhood's arrays change only when the lists are rebuilt, and each build has a
unique ``generation``: a save into a state of the same build, and a restore onto the
same build, skip them (about 70 % of the bytes), so repeating a step between rebuilds
copies only the particle and work arrays.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

_SCALARS = ("t", "n_steps", "u_max", "max_cfl")


@dataclass
class FluidState:
    """Copies of a FluidSolver's arrays by name and its scalars; see ``capture`` / ``restore``."""

    arrays: dict[str, np.ndarray] = field(default_factory=dict)
    scalars: dict[str, float | int] = field(default_factory=dict)

    @property
    def t(self) -> float:
        """Simulated time of the checkpoint (s)."""
        return float(self.scalars["t"])

    @property
    def nbytes(self) -> int:
        """Memory held by the copies (bytes)."""
        return sum(a.nbytes for a in self.arrays.values())


def _live_arrays(solver, neighbourhood: bool = True) -> dict[str, np.ndarray]:
    """The solver's live arrays by name (no copies), in a fixed order; with the
    neighbourhood's (which change only when the lists are rebuilt) where asked."""
    out: dict[str, np.ndarray] = {}
    for set_name, ps in (("fluid", solver.fluid), ("solid", solver.solid)):
        for name in ps.array_names():
            out[f"{set_name}.{name}"] = getattr(ps, name)
    for name in ("wall_rho", "wall_p", "wall_ghost", "wall_mass", "wall_pvol2"):
        out[name] = getattr(solver, name)
    out["solid_force"] = solver.solid_force
    out["group_force"] = solver.group_force
    out["group_table"] = solver._table
    out["guard"] = solver._guard
    if solver.shift is not None:
        out["shift"] = solver.shift
    if not neighbourhood:
        return out
    nbh = solver.nbh
    for name, cells in (("fcells", nbh.fcells), ("scells", nbh.scells)):
        out[f"{name}.start"] = cells.start
        out[f"{name}.cell"] = cells.cell
    for name in ("ff", "fs", "sf"):
        lst = getattr(nbh, name)
        out[f"{name}.index"] = lst.index
        out[f"{name}.rows"] = lst.rows
    out["fref"] = nbh.fref
    out["sref"] = nbh.sref
    return out


def capture(solver, into: FluidState | None = None) -> FluidState:
    """A checkpoint of ``solver`` (a FluidSolver); fills ``into``'s buffers where given."""
    state = into if into is not None else FluidState()
    same_build = state.scalars.get("generation") == solver.nbh.generation  # its lists are the live ones
    for name, live in _live_arrays(solver, not same_build).items():
        buf = state.arrays.get(name)
        if buf is None or buf.shape != live.shape or buf.dtype != live.dtype:
            state.arrays[name] = live.copy()
        else:
            np.copyto(buf, live)
    for name in _SCALARS:
        state.scalars[name] = getattr(solver, name)
    state.scalars["solid_disp2"] = solver.nbh.solid_disp2
    state.scalars["n_builds"] = solver.nbh.n_builds
    for name in ("ff", "fs", "sf"):  # the lists' slack sizes the next build's segments (their layout)
        state.scalars[f"{name}.slack"] = getattr(solver.nbh, name).slack
    state.scalars["generation"] = solver.nbh.generation
    state.scalars["n_fluid"] = solver.fluid.n
    state.scalars["next_ident"] = solver.next_ident
    for k, v in solver.lifecycle.items():
        state.scalars[f"lifecycle.{k}"] = v
    return state


def restore(solver, state: FluidState) -> None:
    """Put ``solver`` (a FluidSolver) back in the checkpoint ``state`` made by ``capture``."""
    nbh = solver.nbh
    same_build = state.scalars["generation"] == nbh.generation  # the lists have not been rebuilt since
    n_fluid = int(state.scalars.get("n_fluid", solver.fluid.n))
    if n_fluid != solver.fluid.n:  # open boundaries created or deleted particles since the checkpoint
        solver.resize_fluid(n_fluid)
    if not same_build:
        for name in ("ff", "fs", "sf"):  # a list reallocated since the checkpoint gets the saved size back
            saved = state.arrays.get(f"{name}.index")
            if saved is not None:
                getattr(nbh, name).reserve(saved.shape[0], saved.dtype)
    live = _live_arrays(solver, not same_build)
    if not live.keys() <= state.arrays.keys():
        raise ValueError(f"state: made by a solver of another layout (arrays {sorted(set(live) ^ set(state.arrays))}): "
                         "a checkpoint of an older oceansph or of other options does not fit this solver; rerun "
                         "the run from its start")
    for name, arr in live.items():
        saved = state.arrays[name]
        if arr.shape != saved.shape:
            raise ValueError(f"state: {name} has shape {saved.shape}, the solver's {arr.shape}")
        np.copyto(arr, saved)
    for name in _SCALARS:
        setattr(solver, name, state.scalars[name])
    nbh.solid_disp2 = state.scalars["solid_disp2"]
    nbh.n_builds = state.scalars["n_builds"]
    for name in ("ff", "fs", "sf"):
        lst = getattr(nbh, name)
        lst.slack = float(state.scalars.get(f"{name}.slack", lst.SLACK))
    nbh.generation = state.scalars["generation"]
    solver.next_ident = int(state.scalars.get("next_ident", solver.next_ident))
    for k in solver.lifecycle:
        solver.lifecycle[k] = int(state.scalars.get(f"lifecycle.{k}", solver.lifecycle[k]))
