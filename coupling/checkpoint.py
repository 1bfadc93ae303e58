"""Checkpoints of a whole run, so that a stopped or killed run can be resumed and go on as
if it had never stopped, to the last bit.

A checkpoint holds the fluid's state (fluid.state: the same copies that the implicit scheme
uses to repeat a step), every participant's ``save_state``, the coupling scheme's load
history, the output schedules' next times, the step counter and the run's statistics, and
how far each output file had got (rows of the series and coupling.csv, snapshots), so that
a resumed run cuts its files back to that point and appends from there.  It is written with
pickle to a temporary file in the run folder and renamed over ``checkpoint.pkl`` (atomic:
a kill mid-write leaves the previous checkpoint).  A pickle runs code when it is read: read
only checkpoints of runs you made.
"""
from __future__ import annotations

import os
import pickle
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

CHECKPOINT_NAME = "checkpoint.pkl"
FORMAT = 1


class CheckpointError(ValueError):
    """A checkpoint that cannot be written or read back, with the reason."""


@dataclass
class Checkpoint:
    """A run's state at the end of a step (see the module)."""

    t: float
    n_steps: int
    fluid: Any
    participants: dict[int, Any]
    scheme: dict
    schedules: dict[str, float | None]
    output: dict[str, int]
    stats: dict[str, Any] = field(default_factory=dict)
    format: int = FORMAT


def write_checkpoint(folder: Path, checkpoint: Checkpoint) -> Path:
    """Write ``checkpoint`` atomically as folder/checkpoint.pkl; returns its path."""
    path = Path(folder) / CHECKPOINT_NAME
    tmp = path.with_suffix(".pkl.tmp")
    try:
        with open(tmp, "wb") as f:
            pickle.dump(checkpoint, f, protocol=pickle.HIGHEST_PROTOCOL)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except (pickle.PicklingError, TypeError, AttributeError) as err:
        tmp.unlink(missing_ok=True)
        raise CheckpointError(f"checkpoint: the run's state cannot be written ({err})") from None
    return path


def read_checkpoint(folder: Path) -> Checkpoint:
    """The checkpoint of a run folder (CheckpointError where there is none or it is unreadable)."""
    path = Path(folder) / CHECKPOINT_NAME
    if not path.is_file():
        raise CheckpointError(f"checkpoint: {folder} holds no {CHECKPOINT_NAME} (run with --checkpoint-every T)")
    try:
        with open(path, "rb") as f:
            cp = pickle.load(f)
    except Exception as err:  # any unpickling failure is a bad file
        raise CheckpointError(f"checkpoint: {path} cannot be read ({type(err).__name__}: {err})") from None
    if not isinstance(cp, Checkpoint) or cp.format != FORMAT:
        raise CheckpointError(f"checkpoint: {path} is not a checkpoint of this version")
    return cp


def check_picklable(states: dict[int, Any]) -> None:
    """CheckpointError naming the first participant whose state cannot be written to disk."""
    for g, state in states.items():
        try:
            pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL)
        except Exception as err:  # the body solver's own checkpoint type decides
            raise CheckpointError(f"checkpoint_every: the state of solid group {g} cannot be written to disk "
                                  f"({type(err).__name__}: {err}); an FMU's state lives in its library") from None
