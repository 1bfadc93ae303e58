"""A body solver that drives an FMI 2.0 co-simulation FMU through fmpy (name ``fmu``)."""
from __future__ import annotations

import ctypes
import os
import shutil
import tempfile
import weakref
import xml.etree.ElementTree as ET
import zipfile
import zlib
from collections import deque
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import numpy as np
from fmpy import calloc, extract, free, platform, read_model_description, sharedLibraryExtension, supported_platforms
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.model_description import ModelDescription, ModelVariable, ValidationError
from numpy.typing import NDArray

from bodies.dynamics import parameter_names, parameter_values
from bodies.kinematics import PointKinematics
from bodies.protocol import check_step
from bodies.spec import BodySpec
from bodies.state import BodyState

INPUT_NAMES = ("Fx", "Fz", "My")
OUTPUT_NAMES = ("x", "z", "theta", "vx", "vz", "omega")
ACCELERATION_NAMES = ("ax", "az", "alpha")


MODEL_DESCRIPTION = "modelDescription.xml"
_ZIP_ERRORS = (zipfile.BadZipFile, zlib.error, EOFError, NotImplementedError, OSError)
"""What zipfile raises on a damaged archive (a bad header, a bad deflate stream, a cut-off member)."""


class FMUError(RuntimeError):
    """An FMU that cannot serve as a body: load failure, wrong kind, missing variables, failed call."""


def _one_line(error: object) -> str:
    return " ".join(str(error).split())


def check_fmu(path: str | Path) -> None:
    """Refuse, with an FMUError naming the file and the reason, an FMU the ``fmu`` solver cannot use.

    Cheap (nothing is extracted, compiled or instantiated): the file must be a
    zip archive whose members all pass their CRC check, with a
    modelDescription.xml of FMI 2.0 that fmpy reads and validates, a
    CoSimulation element, a binary for this platform and the Real inputs
    INPUT_NAMES and outputs OUTPUT_NAMES. What only loading can show (a
    binary that does not load, an instantiate that fails) FMUSolver reports.
    """
    _checked_description(Path(path))


def _checked_description(path: Path) -> ModelDescription:
    """The model description of the FMU at path, after the checks of check_fmu."""
    if not path.exists():
        raise FMUError(f"FMU {path}: no such file")
    if not path.is_file():
        raise FMUError(f"FMU {path}: is not a file")
    try:
        with path.open("rb") as file:
            magic = file.read(4)
    except OSError as err:
        raise FMUError(f"FMU {path}: cannot be read: {err.strerror}") from err
    if magic not in (b"PK\x03\x04", b"PK\x05\x06"):
        raise FMUError(f"FMU {path}: is not a zip archive (an FMU is a zip file)")
    try:
        with zipfile.ZipFile(path) as archive:
            return _checked_archive(path, archive)
    except _ZIP_ERRORS as err:
        raise FMUError(f"FMU {path}: is a damaged zip archive ({_one_line(err)})") from err


def _checked_archive(path: Path, archive: zipfile.ZipFile) -> ModelDescription:
    bad = archive.testzip()
    if bad is not None:
        raise FMUError(f"FMU {path}: is a damaged zip archive (member {bad} fails its CRC check)")
    names = set(archive.namelist())
    unsafe = sorted(n for n in names if "\\" in n or ":" in n or n.startswith("/") or ".." in n.split("/"))
    if unsafe:
        raise FMUError(f"FMU {path}: has a member whose name is unsafe to extract ({unsafe[0]!r})")
    if MODEL_DESCRIPTION not in names:
        raise FMUError(f"FMU {path}: has no {MODEL_DESCRIPTION}")
    try:
        version = ET.fromstring(archive.read(MODEL_DESCRIPTION)).get("fmiVersion")
    except ET.ParseError as err:
        raise FMUError(f"FMU {path}: {MODEL_DESCRIPTION} is not well-formed XML ({err})") from err
    if version != "2.0":
        raise FMUError(f"FMU {path}: is FMI {version}, an FMI 2.0 FMU is needed")
    try:
        description = read_model_description(str(path))
    except ValidationError as err:
        more = f" (and {len(err.problems) - 1} more)" if len(err.problems) > 1 else ""
        reason = f"{MODEL_DESCRIPTION} is not valid FMI 2.0: {_one_line(err.problems[0])}{more}"
        raise FMUError(f"FMU {path}: {reason}") from err
    except Exception as err:  # fmpy's reader raises what its parsing meets, e.g. IndexError for a bad index
        raise FMUError(f"FMU {path}: {MODEL_DESCRIPTION} cannot be read: {_one_line(err)}") from err
    if description.coSimulation is None:
        raise FMUError(f"FMU {path}: is not a co-simulation FMU (model exchange only)")
    library = f"binaries/{platform}/{description.coSimulation.modelIdentifier}{sharedLibraryExtension}"
    if library not in names:
        found = ", ".join(supported_platforms(str(path))) or "none"
        raise FMUError(f"FMU {path}: has no binary for this platform ({library}); platforms in it: {found}")
    _check_variables(path, {v.name: v for v in description.modelVariables})
    return description


def _check_variables(path: Path, variables: Mapping[str, ModelVariable]) -> None:
    needed = [(n, "input") for n in INPUT_NAMES] + [(n, "output") for n in OUTPUT_NAMES]
    missing = [
        f"{name} ({causality})"
        for name, causality in needed
        if name not in variables or variables[name].causality != causality or variables[name].type != "Real"
    ]
    if missing:
        raise FMUError(f"FMU {path}: lacks the Real variable(s) {', '.join(missing)}")


def _collecting_callbacks(messages: deque[str]) -> fmi2CallbackFunctions:
    """FMI callbacks whose logger keeps the FMU's last messages (for error reports)."""

    def log(env: object, instance: bytes, status: int, category: bytes, message: bytes) -> None:
        messages.append(message.decode("utf-8", "replace"))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return callbacks


class _StatePool:
    """FMU states handed out as checkpoints, freed when a checkpoint dies or the FMU closes."""

    def __init__(self, fmu: FMU2Slave) -> None:
        self.fmu: FMU2Slave | None = fmu
        self.live: dict[int, ctypes.c_void_p] = {}

    def free(self, key: int) -> None:
        pointer = self.live.pop(key, None)
        if pointer is not None and self.fmu is not None:
            self.fmu.freeFMUstate(pointer)

    def close(self) -> None:
        for key in list(self.live):
            self.free(key)
        self.fmu = None


class FMUCheckpoint:
    """An opaque checkpoint of an FMUSolver: the FMU's own state and the reported BodyState."""

    def __init__(self, pool: _StatePool, pointer: ctypes.c_void_p, state: BodyState) -> None:
        self.key = id(self)
        self.state = state
        self._pool = pool
        pool.live[self.key] = pointer
        weakref.finalize(self, pool.free, self.key)

    def pointer(self, pool: _StatePool) -> ctypes.c_void_p:
        """The FMU state, if this checkpoint belongs to pool and is still alive."""
        if pool is not self._pool or self.key not in pool.live:
            raise ValueError("checkpoint: made by another FMUSolver, or that FMU was closed")
        return pool.live[self.key]


class _Held:
    """What an FMUSolver holds outside Python: the extracted folder, the FMU's library, instance and states.

    close releases what there is, in order, and removes the folder whatever fails.
    """

    def __init__(self, unzip_dir: str) -> None:
        self.unzip_dir = unzip_dir
        self.fmu: FMU2Slave | None = None
        self.pool: _StatePool | None = None
        self.initialised = False

    def close(self) -> None:
        try:
            if self.pool is not None:
                self.pool.close()
            fmu = self.fmu
            if fmu is not None:
                try:
                    if self.initialised:
                        fmu.terminate()
                finally:
                    if fmu.component is not None:
                        fmu.freeInstance()  # and the library
                    else:
                        fmu.freeLibrary()
        finally:
            shutil.rmtree(self.unzip_dir, ignore_errors=True)


class FMUSolver(PointKinematics):
    """A body solver on any FMI 2.0 co-simulation FMU with the body's variables.

    The FMU needs Real inputs Fx, Fz (N/m) and My (N m/m) and Real outputs
    x, z (m), theta (rad), vx, vz (m/s), omega (rad/s); outputs ax, az
    (m/s2) and alpha (rad/s2) are used when present, else the accelerations
    are the change of velocity over the step divided by dt. Each advance
    sets the inputs, calls doStep and reads the outputs. save_state uses the
    FMU's get/set FMU state, so it needs canGetAndSetFMUstate="true".

    apply_spec: write the spec's numbers (see bodies.dynamics.parameter_names)
    to the FMU's Real parameters of the same names (an FMU exported by
    bodies.fmu_export has them all); names the FMU lacks keep its start values.
    parameters: further Real parameters by name (e.g. dt_internal), each must exist.

    The FMU is refused as check_fmu refuses it, then extracted into a
    temporary folder that close, garbage collection or interpreter exit
    removes, as does any failure to load, instantiate or initialise (each an
    FMUError). A binary that crashes the process cannot be caught here.
    """

    def __init__(
        self,
        spec: BodySpec,
        path: str | Path,
        *,
        apply_spec: bool = True,
        parameters: Mapping[str, float] | None = None,
        instance_name: str = "body",
    ) -> None:
        self.spec = spec
        self.path = Path(path)
        description = _checked_description(self.path)
        variables = {v.name: v for v in description.modelVariables}
        self._has_acceleration = all(
            n in variables and variables[n].causality == "output" for n in ACCELERATION_NAMES
        )
        self.can_rollback = bool(description.coSimulation.canGetAndSetFMUstate)
        values = self._parameter_values(spec, variables, apply_spec, parameters or {})
        self._messages: deque[str] = deque(maxlen=4)
        held = _Held(tempfile.mkdtemp(prefix="oceansph_fmu_"))
        self._closer = weakref.finalize(self, held.close)  # also at interpreter exit
        try:
            self._fmu = self._load(held, description, instance_name)
            self._pool = held.pool = _StatePool(self._fmu)
            outputs = OUTPUT_NAMES + (ACCELERATION_NAMES if self._has_acceleration else ())
            self._vr_in = (ctypes.c_uint * 3)(*(variables[n].valueReference for n in INPUT_NAMES))
            self._vr_out = (ctypes.c_uint * len(outputs))(*(variables[n].valueReference for n in outputs))
            self._in = (ctypes.c_double * 3)()
            self._out = (ctypes.c_double * len(outputs))()
            self._call("initialise", self._initialise, values)
            held.initialised = True
            self._state = self._read_state(0.0, None)
        except BaseException:
            self._closer()
            raise

    def _load(self, held: _Held, description: ModelDescription, instance_name: str) -> FMU2Slave:
        """Extract into held's folder, load the binary and instantiate; FMUError naming the step that failed."""
        folder = held.unzip_dir
        try:
            extract(str(self.path), folder)
        except OSError as err:
            raise FMUError(f"FMU {self.path}: cannot be extracted: {err.strerror or err}") from err
        cwd = os.getcwd()
        try:
            held.fmu = FMU2Slave(
                guid=description.guid,
                unzipDirectory=folder,
                modelIdentifier=description.coSimulation.modelIdentifier,
                instanceName=instance_name,
            )
        except Exception as err:  # ctypes' OSError, or AttributeError for a missing fmi2 function
            reason = _one_line(err).replace(os.path.abspath(folder) + os.sep, "")
            raise FMUError(f"FMU {self.path}: its binary does not load: {reason}") from err
        finally:
            os.chdir(cwd)  # fmpy stays in the binary's folder when loading fails
        try:
            held.fmu.instantiate(callbacks=_collecting_callbacks(self._messages))
        except Exception as err:
            raise FMUError(f"FMU {self.path}: fmi2Instantiate failed: {_one_line(err)}{self._said()}") from err
        return held.fmu

    def _parameter_values(
        self, spec: BodySpec, variables: Mapping[str, ModelVariable], apply_spec: bool, extra: Mapping[str, float]
    ) -> dict[int, float]:
        def is_parameter(name: str) -> bool:
            v = variables.get(name)
            return v is not None and v.causality == "parameter" and v.type == "Real"

        values: dict[str, float] = {}
        if apply_spec:
            fmu_springs = sum(1 for name in variables if name.startswith("spring") and name.endswith("_stiffness"))
            if fmu_springs and fmu_springs != len(spec.springs):
                raise FMUError(f"FMU {self.path}: has {fmu_springs} spring(s), the spec {len(spec.springs)}")
            names = parameter_names(len(spec.springs))
            values.update((n, v) for n, v in zip(names, parameter_values(spec)) if is_parameter(n))
        unknown = [name for name in extra if not is_parameter(name)]
        if unknown:
            raise FMUError(f"FMU {self.path}: has no Real parameter(s) {', '.join(unknown)}")
        values.update((name, float(value)) for name, value in extra.items())
        return {variables[n].valueReference: v for n, v in values.items()}

    def _initialise(self, values: dict[int, float]) -> None:
        fmu = self._fmu
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        if values:
            fmu.setReal(list(values), list(values.values()))
        fmu.exitInitializationMode()

    def _said(self) -> str:
        said = "; the FMU said: " + " | ".join(self._messages) if self._messages else ""
        self._messages.clear()
        return said

    def _check_open(self, what: str) -> None:
        if not self._closer.alive:
            raise FMUError(f"FMU {self.path}: {what} after close()")

    def _call(self, what: str, function: Callable[..., object], *args: object) -> None:
        self._check_open(what)
        try:
            function(*args)
        except Exception as err:
            raise FMUError(f"FMU {self.path}: {what} failed: {err}{self._said()}") from err

    def _read_state(self, t: float, previous: BodyState | None) -> BodyState:
        fmu = self._fmu
        fmu.fmi2GetReal(fmu.component, self._vr_out, len(self._vr_out), self._out)
        out = self._out
        if self._has_acceleration:
            return BodyState(*out[0:9], t)
        if previous is None:
            return BodyState(*out[0:6], t=t)
        dt = t - previous.t
        return BodyState(
            *out[0:6], (out[3] - previous.vx) / dt, (out[4] - previous.vz) / dt, (out[5] - previous.omega) / dt, t
        )

    @property
    def state(self) -> BodyState:
        """The state after the last step."""
        return self._state

    def advance(self, dt: float, force: Sequence[float] | NDArray[np.float64], moment: float) -> None:
        """Set (Fx, Fz) in N/m and My in N m/m, doStep over dt (s), read the outputs."""
        dt, load = check_step(dt, force, moment)
        self._check_open("advance")
        fmu, t = self._fmu, self._state.t
        self._in[0], self._in[1], self._in[2] = load
        try:
            fmu.fmi2SetReal(fmu.component, self._vr_in, 3, self._in)
            fmu.fmi2DoStep(fmu.component, t, dt, 1)
            self._state = self._read_state(t + dt, self._state)
        except Exception as err:
            raise FMUError(f"FMU {self.path}: doStep from t = {t} s over {dt} s failed: {err}{self._said()}") from err

    def save_state(self) -> FMUCheckpoint:
        """A checkpoint holding the FMU's state (fmi2GetFMUstate)."""
        if not self.can_rollback:
            raise FMUError(f"FMU {self.path}: cannot save its state (canGetAndSetFMUstate is not true)")
        pointer = ctypes.c_void_p()
        self._call("fmi2GetFMUstate", self._fmu.fmi2GetFMUstate, self._fmu.component, ctypes.byref(pointer))
        return FMUCheckpoint(self._pool, pointer, self._state)

    def restore_state(self, checkpoint: object) -> None:
        """Return to a checkpoint from save_state (fmi2SetFMUstate)."""
        if not isinstance(checkpoint, FMUCheckpoint):
            raise TypeError(f"checkpoint: expected an FMUCheckpoint from save_state, got {type(checkpoint).__name__}")
        self._check_open("restore_state")
        self._call("fmi2SetFMUstate", self._fmu.setFMUstate, checkpoint.pointer(self._pool))
        self._state = checkpoint.state

    def close(self) -> None:
        """Free the FMU instance, its library and checkpoints and remove its folder (also done when collected)."""
        self._closer()

    def __enter__(self) -> FMUSolver:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
