"""Corrupt FMUs are refused with a one-line FMUError naming the file and the reason, and leave nothing behind.

Every test runs with tempfile's folder pointed at an empty folder of its own
(``temp_root``) and asserts that the folder is empty afterwards and that the
working directory did not move. Broken binaries are tiny shared libraries
compiled here with every fmi2 function fmpy loads.
"""
from __future__ import annotations

import gc
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Callable, Iterator
from pathlib import Path

import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from bodies import BodySpec, make_solver
from bodies.fmu_solver import FMUError, check_fmu
from bodies_testing import needs_compiler

pytestmark = needs_compiler

SPEC = BodySpec.box(0.3, 0.2, 500.0, centre_of_mass=(1.0, 0.5))
LIBRARY = f"binaries/{fmpy.platform}/oceansph_body{fmpy.sharedLibraryExtension}"
FMI2_FUNCTIONS = sorted(name for name in dir(FMU2Slave) if name.startswith("fmi2"))
Change = Callable[[str, bytes], "tuple[str, bytes] | None"]


@pytest.fixture(scope="module")
def good_fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from bodies.fmu_export import export_fmu

    return export_fmu(SPEC, tmp_path_factory.mktemp("fmu") / "body.fmu")


@pytest.fixture
def temp_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """tempfile's folder for this test; it must be empty, and the working directory unmoved, at the end."""
    root = tmp_path / "tmp"
    root.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(root))
    cwd = os.getcwd()
    yield root
    assert os.getcwd() == cwd
    assert sorted(p.name for p in root.iterdir()) == []


def repacked(source: Path, target: Path, change: Change, compression: int = zipfile.ZIP_DEFLATED) -> Path:
    """A copy of source whose members (name, data) are change(name, data); a member is dropped where it gives None."""
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w", compression) as dst:
        for name in src.namelist():
            member = change(name, src.read(name))
            if member is not None:
                dst.writestr(*member)
    return target


def with_description(edit: Callable[[ET.Element], None]) -> Change:
    """A change that applies edit to the root of modelDescription.xml."""

    def change(name: str, data: bytes) -> tuple[str, bytes]:
        if name != "modelDescription.xml":
            return name, data
        root = ET.fromstring(data)
        edit(root)
        return name, ET.tostring(root, encoding="UTF-8", xml_declaration=True)

    return change


def replacing(member: str, data: bytes | None, new_name: str | None = None) -> Change:
    """A change that replaces member's data (None: drops it), optionally under new_name."""

    def change(name: str, old: bytes) -> tuple[str, bytes] | None:
        if name != member:
            return name, old
        return None if data is None else (new_name or name, data)

    return change


def renaming_variable(old: str, new: str) -> Change:
    def edit(root: ET.Element) -> None:
        for var in root.iter("ScalarVariable"):
            if var.get("name") == old:
                var.set("name", new)

    return with_description(edit)


def to_model_exchange(root: ET.Element) -> None:
    cs = root.find("CoSimulation")
    root.remove(cs)
    root.insert(0, ET.Element("ModelExchange", modelIdentifier=cs.get("modelIdentifier")))


def flipped(path: Path, member: str) -> Path:
    """path with one byte in the middle of member's stored data inverted."""
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo(member)
    local = info.header_offset
    start = local + 30 + int.from_bytes(data[local + 26:local + 28], "little") + int.from_bytes(
        data[local + 28:local + 30], "little")
    data[start + info.compress_size // 2] ^= 0xFF
    path.write_bytes(bytes(data))
    return path


def stub_library(folder: Path, *, instance: bool, omit: tuple[str, ...] = ()) -> bytes:
    """A shared library with fmpy's fmi2 functions (less omit): fmi2Instantiate gives NULL (or, with
    instance, a dummy instance), every call with a status answers fmi2Error."""
    lines = ["static int dummy;"]
    for name in FMI2_FUNCTIONS:
        if name in omit:
            continue
        if name in ("fmi2GetVersion", "fmi2GetTypesPlatform"):
            lines.append(f'const char *{name}(void) {{ return "{"2.0" if name == "fmi2GetVersion" else "default"}"; }}')
        elif name == "fmi2Instantiate":
            lines.append(f"void *{name}(void) {{ return {'&dummy' if instance else '0'}; }}")
        elif name == "fmi2FreeInstance":
            lines.append(f"void {name}(void *c) {{ (void)c; }}")
        else:
            lines.append(f"int {name}(void) {{ return 3; }}")  # fmi2Error
    source, library = folder / "stub.c", folder / "stub.so"
    source.write_text("\n".join(lines) + "\n")
    subprocess.run([shutil.which("gcc") or "cc", "-shared", "-fPIC", "-o", str(library), str(source)], check=True)
    return library.read_bytes()


def corrupt(kind: str, good: Path, folder: Path) -> Path:
    """The good FMU broken in the way kind names."""
    target = folder / f"{kind}.fmu"
    if kind == "not a zip":
        target.write_text("this is not an FMU\n")
    elif kind == "empty file":
        target.write_bytes(b"")
    elif kind == "truncated zip":
        data = good.read_bytes()
        target.write_bytes(data[: len(data) // 2])
    elif kind == "flipped byte, stored":
        flipped(repacked(good, target, lambda n, d: (n, d), zipfile.ZIP_STORED), LIBRARY)
    elif kind == "flipped byte, deflated":
        flipped(repacked(good, target, lambda n, d: (n, d)), LIBRARY)
    elif kind == "member outside the folder":
        repacked(good, target, replacing("modelDescription.xml", good_member(good, "modelDescription.xml"),
                                         "../modelDescription.xml"))
    elif kind == "member with a backslash":
        repacked(good, target, replacing(LIBRARY, good_member(good, LIBRARY), LIBRARY.replace("/", "\\")))
    elif kind == "bad ModelStructure index":
        repacked(good, target, with_description(
            lambda root: root.find("ModelStructure/Outputs/Unknown").set("index", "999")))
    elif kind == "no modelDescription.xml":
        repacked(good, target, replacing("modelDescription.xml", None))
    elif kind == "modelDescription.xml not XML":
        repacked(good, target, replacing("modelDescription.xml", b"<fmiModelDescription fmiVersion="))
    elif kind in ("FMI 1.0", "FMI 3.0"):
        repacked(good, target, with_description(lambda root: root.set("fmiVersion", kind[4:])))
    elif kind == "schema-invalid":
        repacked(good, target, with_description(lambda root: root.attrib.pop("guid")))
    elif kind == "model exchange only":
        repacked(good, target, with_description(to_model_exchange))
    elif kind == "no binaries":
        repacked(good, target, lambda n, d: None if n.startswith("binaries/") else (n, d))
    elif kind == "other platform only":
        repacked(good, target, replacing(LIBRARY, good_member(good, LIBRARY), "binaries/win64/oceansph_body.dll"))
    elif kind == "no input My":
        repacked(good, target, renaming_variable("My", "moment"))
    elif kind == "no output omega":
        repacked(good, target, renaming_variable("omega", "pitch_rate"))
    elif kind == "garbage binary":
        repacked(good, target, replacing(LIBRARY, b"\x7fELF but not really"))
    elif kind == "binary lacks fmi2DoStep":
        repacked(good, target, replacing(LIBRARY, stub_library(folder, instance=True, omit=("fmi2DoStep",))))
    elif kind == "instantiate gives NULL":
        repacked(good, target, replacing(LIBRARY, stub_library(folder, instance=False)))
    elif kind == "calls answer fmi2Error":
        repacked(good, target, replacing(LIBRARY, stub_library(folder, instance=True)))
    else:
        raise AssertionError(kind)
    return target


def good_member(fmu: Path, name: str) -> bytes:
    with zipfile.ZipFile(fmu) as archive:
        return archive.read(name)


REFUSED_BY_CHECK = [
    ("not a zip", "is not a zip archive (an FMU is a zip file)"),
    ("empty file", "is not a zip archive"),
    ("truncated zip", "is a damaged zip archive (File is not a zip file)"),
    ("flipped byte, stored", f"is a damaged zip archive (member {LIBRARY} fails its CRC check)"),
    ("flipped byte, deflated", "is a damaged zip archive ("),
    ("member outside the folder", "has a member whose name is unsafe to extract ('../modelDescription.xml')"),
    ("member with a backslash", "has a member whose name is unsafe to extract ('binaries\\\\linux64"),
    ("no modelDescription.xml", "has no modelDescription.xml"),
    ("modelDescription.xml not XML", "modelDescription.xml is not well-formed XML"),
    ("FMI 1.0", "is FMI 1.0, an FMI 2.0 FMU is needed"),
    ("FMI 3.0", "is FMI 3.0, an FMI 2.0 FMU is needed"),
    ("schema-invalid", "modelDescription.xml is not valid FMI 2.0: ERROR (line 2, column 0): Element "
                       "'fmiModelDescription': The attribute 'guid' is required but missing."),
    ("bad ModelStructure index", "modelDescription.xml cannot be read: list index out of range"),
    ("model exchange only", "is not a co-simulation FMU (model exchange only)"),
    ("no binaries", f"has no binary for this platform ({LIBRARY}); platforms in it: c-code"),
    ("other platform only", f"has no binary for this platform ({LIBRARY}); platforms in it: c-code, win64"),
    ("no input My", "lacks the Real variable(s) My (input)"),
    ("no output omega", "lacks the Real variable(s) omega (output)"),
]
REFUSED_ON_LOAD = [
    ("garbage binary", f"its binary does not load: Failed to load shared library {LIBRARY}. {LIBRARY}: "),
    ("binary lacks fmi2DoStep", f"its binary does not load: {LIBRARY}: undefined symbol: fmi2DoStep"),
    ("instantiate gives NULL", "fmi2Instantiate failed: Failed to instantiate model"),
    ("calls answer fmi2Error", "initialise failed: fmi2SetupExperiment failed with status 3 (error)."),
]


def assert_refused(error: pytest.ExceptionInfo[FMUError], path: Path, reason: str) -> None:
    message = str(error.value)
    assert "\n" not in message
    assert message.startswith(f"FMU {path}: {reason}"), message


@pytest.mark.parametrize(("kind", "reason"), REFUSED_BY_CHECK)
def test_check_fmu_refuses(kind: str, reason: str, good_fmu: Path, tmp_path: Path, temp_root: Path) -> None:
    path = corrupt(kind, good_fmu, tmp_path)
    with pytest.raises(FMUError) as error:
        check_fmu(path)
    assert_refused(error, path, reason)
    with pytest.raises(FMUError) as error:
        make_solver("fmu", SPEC, path=path)
    assert_refused(error, path, reason)


@pytest.mark.parametrize(("kind", "reason"), REFUSED_ON_LOAD)
def test_solver_refuses_what_only_loading_shows(
    kind: str, reason: str, good_fmu: Path, tmp_path: Path, temp_root: Path
) -> None:
    path = corrupt(kind, good_fmu, tmp_path)
    check_fmu(path)  # cheap: extracts, loads and instantiates nothing
    with pytest.raises(FMUError) as error:
        make_solver("fmu", SPEC, path=path)
    assert_refused(error, path, reason)


def test_paths_that_are_not_files(tmp_path: Path, temp_root: Path) -> None:
    with pytest.raises(FMUError) as error:
        check_fmu(tmp_path / "absent.fmu")
    assert_refused(error, tmp_path / "absent.fmu", "no such file")
    with pytest.raises(FMUError) as error:
        make_solver("fmu", SPEC, path=tmp_path)
    assert_refused(error, tmp_path, "is not a file")


def test_good_fmu_passes_and_its_folder_goes_at_close_and_collection(good_fmu: Path, temp_root: Path) -> None:
    check_fmu(good_fmu)
    with make_solver("fmu", SPEC, path=good_fmu) as solver:
        solver.advance(0.01, (0.0, 0.0), 0.0)
        assert len(list(temp_root.iterdir())) == 1
    assert list(temp_root.iterdir()) == []
    solver = make_solver("fmu", SPEC, path=good_fmu)
    assert len(list(temp_root.iterdir())) == 1
    del solver
    gc.collect()
    assert list(temp_root.iterdir()) == []


def test_folder_goes_at_interpreter_exit(good_fmu: Path, temp_root: Path) -> None:
    """The solver is left open and referenced until the interpreter ends: weakref.finalize removes the folder."""
    script = ("import os, sys; from bodies import BodySpec, make_solver; "
              "spec = BodySpec.box(0.3, 0.2, 500.0, centre_of_mass=(1.0, 0.5)); "
              "solver = make_solver('fmu', spec, path=sys.argv[1]); "
              "solver.advance(0.01, (0.0, 0.0), 0.0); assert len(os.listdir(sys.argv[2])) == 1")
    env = {**os.environ, "TMPDIR": str(temp_root)}
    subprocess.run([sys.executable, "-c", script, str(good_fmu), str(temp_root)], check=True, env=env)


def test_extraction_that_fails_leaves_nothing(good_fmu: Path, temp_root: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import bodies.fmu_solver

    def disk_full(filename: str, unzipdir: str) -> None:
        (Path(unzipdir) / "modelDescription.xml").write_text("half")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(bodies.fmu_solver, "extract", disk_full)
    with pytest.raises(FMUError) as error:
        make_solver("fmu", SPEC, path=good_fmu)
    assert_refused(error, good_fmu, "cannot be extracted: No space left on device")
