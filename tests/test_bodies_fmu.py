"""FMU export of the body model, and the ``fmu`` solver on exported and on broken FMUs."""
from __future__ import annotations

import argparse
import dataclasses
import math
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from bodies import Damper, Spring, make_solver
from bodies.fmu_solver import FMUError
from bodies_testing import needs_compiler, paper_box, reference, run, sinusoid_load

pytestmark = needs_compiler

DT, N_STEPS = 0.01, 150


def box_spec(**kwargs: object):
    """The paper's box, free, moored by one spring, with a damper."""
    defaults = dict(centre_of_mass=(1.0, 0.5),
                    springs=(Spring((1.0, 1.5), 800.0, attachment=(0.05, 0.1), rest_length=0.5),),
                    damper=Damper(5.0, 8.0, 0.1))
    return paper_box(**{**defaults, **kwargs})


@pytest.fixture(scope="module")
def box_fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from bodies.fmu_export import export_fmu

    return export_fmu(box_spec(), tmp_path_factory.mktemp("fmu") / "box.fmu")


def rewritten(fmu: Path, target: Path, edit) -> Path:  # type: ignore[no-untyped-def]
    """A copy of fmu whose modelDescription.xml is edit(root) applied, or whose members edit filters."""
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(target, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                root = ET.fromstring(data)
                edit(root)
                data = ET.tostring(root, encoding="UTF-8", xml_declaration=True)
            dst.writestr(item, data)
    return target


def test_exported_fmu_passes_fmpy_validate(box_fmu: Path) -> None:
    problems = validate_fmu(str(box_fmu))
    print(f"\nfmpy validate {box_fmu.name}: {problems or 'no problems'}")
    assert problems == []


def test_model_description_declares_the_body(box_fmu: Path) -> None:
    md = read_model_description(str(box_fmu))
    assert md.fmiVersion == "2.0" and md.coSimulation is not None and md.modelExchange is None
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    variables = {v.name: v for v in md.modelVariables}
    assert [variables[n].causality for n in ("Fx", "Fz", "My")] == ["input"] * 3
    assert all(variables[n].causality == "output" for n in ("x", "z", "theta", "vx", "vz", "omega", "ax", "az", "alpha"))
    assert float(variables["mass"].start) == pytest.approx(30.0)
    assert float(variables["inertia"].start) == pytest.approx(0.325)
    assert float(variables["spring1_stiffness"].start) == 800.0
    with zipfile.ZipFile(box_fmu) as archive:
        names = set(archive.namelist())
    library = f"binaries/{fmpy.platform}/oceansph_body{fmpy.sharedLibraryExtension}"
    assert {"sources/body_fmi2.c", "sources/body_model.c", library} <= names


def test_fmu_trajectory_matches_rigid(box_fmu: Path) -> None:
    spec = box_spec()
    load = sinusoid_load(spec)
    with make_solver("fmu", spec, path=box_fmu) as solver:
        fmu = run(solver, load, DT, N_STEPS)
        accelerations = solver.state.acceleration
    rigid_solver = make_solver("rigid", spec)
    rigid = run(rigid_solver, load, DT, N_STEPS)
    print(f"\nmax |fmu - rigid| over {N_STEPS} steps: {np.max(np.abs(fmu - rigid)):.1e}")
    assert np.max(np.abs(fmu - rigid)) <= 1e-12
    assert np.allclose(accelerations, rigid_solver.state.acceleration, rtol=1e-12, atol=1e-12)
    assert np.ptp(rigid[:, 2]) > 0.01  # it pitches


def test_parameters_follow_the_spec(box_fmu: Path) -> None:
    """The same FMU with a heavier, heave-only spec follows rigid on that spec: the numbers are FMI parameters."""
    spec = box_spec(dofs="heave", centre_of_mass=(0.5, 0.2))
    spec = dataclasses.replace(spec, mass=45.0)
    load = sinusoid_load(spec)
    with make_solver("fmu", spec, path=box_fmu) as solver:
        fmu = run(solver, load, DT, N_STEPS)
    rigid = run(make_solver("rigid", spec), load, DT, N_STEPS)
    assert np.max(np.abs(fmu - rigid)) <= 1e-12
    assert np.all(fmu[:, 0] == 0.5) and np.all(fmu[:, 2] == 0.0)


def test_internal_steps_converge_at_second_order(tmp_path: Path) -> None:
    from bodies.fmu_export import export_fmu

    spec = box_spec()
    load = sinusoid_load(spec)
    times = np.linspace(0.0, DT * N_STEPS, N_STEPS + 1)
    exact = reference(spec, lambda t: load((math.floor(t / DT) + 0.5) * DT), times,
                      breakpoints=tuple(times[1:-1]))  # the load as held over each communication step
    path = export_fmu(spec, tmp_path / "sub.fmu", dt_internal=DT / 4)
    errors = []
    for options in ({}, {"parameters": {"dt_internal": DT / 2}}, {}):
        name = "rigid" if not errors else "fmu"
        extra = {"path": path, **options} if name == "fmu" else {}
        solver = make_solver(name, spec, **extra)
        errors.append(float(np.max(np.abs(run(solver, load, DT, N_STEPS)[:, :3] - exact[:, :3]))))
    print(f"\nmax |q error|, internal step dt, dt/2, dt/4: {errors[0]:.2e}, {errors[1]:.2e}, {errors[2]:.2e}")
    assert errors[1] == pytest.approx(errors[0] / 4, rel=0.15)
    assert errors[2] == pytest.approx(errors[0] / 16, rel=0.15)


def test_fmu_state_serialises_through_fmpy(box_fmu: Path, tmp_path: Path) -> None:
    md = read_model_description(str(box_fmu))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(box_fmu), tmp_path / "x"),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setReal([0, 1, 2], [3.0, 300.0, 0.2])
    fmu.doStep(0.0, 0.1)
    blob = fmu.serializeFMUstate(fmu.getFMUstate())
    fmu.doStep(0.1, 0.1)
    after = fmu.getReal(list(range(3, 12)))
    fmu.setFMUstate(fmu.deSerializeFMUstate(blob))
    fmu.doStep(0.1, 0.1)
    assert fmu.getReal(list(range(3, 12))) == after
    fmu.terminate()
    fmu.freeInstance()


def test_fmu_runs_in_a_plain_c_host(box_fmu: Path, tmp_path: Path) -> None:
    """Compiled against the FMU's own sources/ headers, no Python involved; the FMU-state replay is exact."""
    unzipped = Path(extract(str(box_fmu), tmp_path / "x"))
    host = tmp_path / "fmi2_host"
    source = Path(__file__).parents[1] / "bodies" / "fmi2" / "fmi2_host.c"
    subprocess.run([shutil.which("gcc") or "cc", "-std=c99", "-O2", "-I", str(unzipped / "sources"), str(source), "-o", str(host), "-ldl"],
                   check=True)
    spec = box_spec()
    guid = read_model_description(str(box_fmu)).guid
    library = unzipped / "binaries" / fmpy.platform / f"oceansph_body{fmpy.sharedLibraryExtension}"
    out = subprocess.run([str(host), str(library), guid, "200", str(DT),
                          "3", "300", "0.2"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    final = [float(v) for v in out.stdout.split("\n")[0].split()]
    rigid = run(make_solver("rigid", spec), lambda t: (3.0, 300.0, 0.2), DT, 200)[-1]
    assert np.max(np.abs(np.array(final) - rigid)) <= 1e-12
    print(f"\nplain C host: {out.stdout.splitlines()[1]}")


def test_export_cli_writes_a_valid_fmu(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from bodies import export_cli

    parser = argparse.ArgumentParser()
    export_cli.add_arguments(parser)
    out = tmp_path / "cli.fmu"
    args = parser.parse_args(["--box", "0.3", "0.2", "500", "--com", "1", "0.5", "--dofs", "surge-heave",
                              "--spring", "1", "1.5", "0", "0.1", "800", "0.5", "--damper", "5", "8", "0.1",
                              "--out", str(out)])
    assert export_cli.run(args) == 0
    assert validate_fmu(str(out)) == []
    variables = {v.name: v for v in read_model_description(str(out)).modelVariables}
    assert float(variables["mass"].start) == pytest.approx(30.0)
    assert float(variables["free_pitch"].start) == 0.0
    assert "wrote" in capsys.readouterr().out
    bad = parser.parse_args(["--box", "0.3", "0.2", "500", "--mass", "3", "--out", str(tmp_path / "b.fmu")])
    assert export_cli.run(bad) == 2
    assert "--box" in capsys.readouterr().err
    bad = parser.parse_args(["--mass", "-3", "--inertia", "1", "--out", str(tmp_path / "b.fmu")])
    assert export_cli.run(bad) == 2
    assert "mass: must be positive" in capsys.readouterr().err


def test_export_rejects_bad_arguments(tmp_path: Path) -> None:
    from bodies.fmu_export import FMUExportError, export_fmu

    with pytest.raises(ValueError, match="dt_internal"):
        export_fmu(box_spec(), tmp_path / "a.fmu", dt_internal=-1.0)
    with pytest.raises(ValueError, match="model_identifier"):
        export_fmu(box_spec(), tmp_path / "a.fmu", model_identifier="not an identifier")
    with pytest.raises(FMUExportError, match="no C compiler"):
        export_fmu(box_spec(), tmp_path / "a.fmu", compiler="no-such-compiler-here")
    with pytest.raises(ValueError, match="path: .* is a directory"):
        export_fmu(box_spec(), tmp_path)
    with pytest.raises(ValueError, match="path: the folder .*absent does not exist"):
        export_fmu(box_spec(), tmp_path / "absent" / "a.fmu")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_export_that_cannot_write_leaves_no_partial_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from bodies.fmu_export import FMUExportError, export_fmu

    def disk_full(*args: object, **kwargs: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(zipfile.ZipFile, "write", disk_full)
    with pytest.raises(FMUExportError, match=f"cannot write {re.escape(str(tmp_path / 'a.fmu'))}: No space left"):
        export_fmu(box_spec(), tmp_path / "a.fmu")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_missing_variable_is_named(box_fmu: Path, tmp_path: Path) -> None:
    def rename_omega(root: ET.Element) -> None:
        for var in root.iter("ScalarVariable"):
            if var.get("name") == "omega":
                var.set("name", "pitch_rate")

    path = rewritten(box_fmu, tmp_path / "no_omega.fmu", rename_omega)
    with pytest.raises(FMUError, match=re.escape("lacks the Real variable(s) omega (output)")):
        make_solver("fmu", box_spec(), path=path)


def test_model_exchange_only_fmu_is_rejected(box_fmu: Path, tmp_path: Path) -> None:
    def to_model_exchange(root: ET.Element) -> None:
        cs = root.find("CoSimulation")
        root.remove(cs)
        me = ET.Element("ModelExchange", modelIdentifier=cs.get("modelIdentifier"))
        root.insert(0, me)

    path = rewritten(box_fmu, tmp_path / "me.fmu", to_model_exchange)
    with pytest.raises(FMUError, match="not a co-simulation FMU"):
        make_solver("fmu", box_spec(), path=path)


def test_fmu_that_fails_to_load(box_fmu: Path, tmp_path: Path) -> None:
    no_binary = tmp_path / "no_binary.fmu"
    with zipfile.ZipFile(box_fmu) as src, zipfile.ZipFile(no_binary, "w") as dst:
        for item in src.infolist():
            if not item.filename.startswith("binaries/"):
                dst.writestr(item, src.read(item))
    with pytest.raises(FMUError, match="has no binary for this platform"):
        make_solver("fmu", box_spec(), path=no_binary)
    garbage = tmp_path / "garbage.fmu"
    garbage.write_bytes(b"not a zip file")
    with pytest.raises(FMUError, match="is not a zip archive"):
        make_solver("fmu", box_spec(), path=garbage)
    with pytest.raises(FMUError, match="no such file"):
        make_solver("fmu", box_spec(), path=tmp_path / "absent.fmu")


def test_spec_and_fmu_must_agree_on_springs(box_fmu: Path) -> None:
    with pytest.raises(FMUError, match="1 spring"):
        make_solver("fmu", box_spec(springs=()), path=box_fmu)
    with pytest.raises(FMUError, match="no Real parameter"):
        make_solver("fmu", box_spec(), path=box_fmu, parameters={"no_such_parameter": 1.0})


def test_invalid_parameters_fail_initialisation(box_fmu: Path) -> None:
    with pytest.raises(FMUError, match="initialise failed.*the FMU said: invalid parameters"):
        make_solver("fmu", box_spec(), path=box_fmu, parameters={"free_surge": 0.5})


def test_no_rollback_without_fmu_state_support(box_fmu: Path, tmp_path: Path) -> None:
    def no_state(root: ET.Element) -> None:
        root.find("CoSimulation").set("canGetAndSetFMUstate", "false")

    with make_solver("fmu", box_spec(), path=rewritten(box_fmu, tmp_path / "ns.fmu", no_state)) as solver:
        solver.advance(DT, (0.0, 0.0), 0.0)
        with pytest.raises(FMUError, match="canGetAndSetFMUstate"):
            solver.save_state()


def test_failed_step_reports_the_fmu_message(box_fmu: Path) -> None:
    with make_solver("fmu", box_spec(), path=box_fmu, parameters={"dt_internal": 1e-15}) as solver:
        with pytest.raises(FMUError, match="doStep from t = 0.0 s.*the FMU said: fmi2DoStep: dt_internal too small"):
            solver.advance(DT, (0.0, 0.0), 0.0)


def test_accelerations_from_velocity_change_when_the_fmu_has_none(box_fmu: Path, tmp_path: Path) -> None:
    def hide_accelerations(root: ET.Element) -> None:
        for var in root.iter("ScalarVariable"):
            if var.get("name") in ("ax", "az", "alpha"):
                var.set("name", "internal_" + var.get("name"))

    path = rewritten(box_fmu, tmp_path / "no_acc.fmu", hide_accelerations)
    with make_solver("fmu", box_spec(), path=path) as solver:
        solver.advance(DT, (3.0, 300.0), 0.2)
        before = solver.state
        solver.advance(DT, (3.0, 300.0), 0.2)
        after = solver.state
    expected = [(a - b) / DT for a, b in zip(after.velocity, before.velocity)]
    assert after.acceleration == pytest.approx(expected, rel=1e-9)


def test_checkpoints_are_freed(box_fmu: Path) -> None:
    with make_solver("fmu", box_spec(), path=box_fmu) as solver:
        for _ in range(50):
            solver.save_state()  # dropped at once
            solver.advance(DT, (0.0, 0.0), 0.0)
        kept = solver.save_state()
        assert len(solver._pool.live) == 1
        solver.advance(DT, (0.0, 0.0), 0.0)
        solver.restore_state(kept)
        assert solver.state == kept.state
    with pytest.raises(FMUError, match="after close"):
        solver.restore_state(kept)
