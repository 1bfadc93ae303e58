"""``oceansph export-fmu`` refuses bad values with one line 'error: --option: reason', exit status 2,
before any CasADi work, and leaves nothing behind (no .fmu, no partial file, no temporary folder)."""
from __future__ import annotations

import tempfile
from pathlib import Path

import pytest

from studies.cli import main

BODY = ["--mass", "30", "--inertia", "0.325"]


@pytest.mark.parametrize(("options", "message"), [
    (["--box", "1e300", "0.2", "500"], "--box: 1e+300 x 0.2 m of 500 kg/m3 gives mass 1e+302 kg/m and inertia inf "
                                       "kg m2/m, out of floating-point range"),
    (["--box", "1e200", "1e200", "500"], "--box: 1e+200 x 1e+200 m of 500 kg/m3 gives mass inf kg/m"),
    (["--box", "1e-200", "1e-200", "500"], "--box: 1e-200 x 1e-200 m of 500 kg/m3 gives mass 0 kg/m"),
    (["--box", "-0.3", "0.2", "500"], "--box: length: must be positive and finite, got -0.3"),
    (["--box", "0.3", "0", "500"], "--box: height: must be positive and finite, got 0.0"),
    (["--box", "0.3", "inf", "500"], "--box: height: must be positive and finite, got inf"),
    (["--box", "0.3", "0.2", "nan"], "--box: density: must be positive and finite, got nan"),
    (["--box", "0.3", "0.2", "-500"], "--box: density: must be positive and finite, got -500.0"),
    (["--box", "0.3", "0.2", "0"], "--box: density: must be positive and finite, got 0.0"),
    (["--box", "0.3", "0.2", "500", "--mass", "3"], "--box: gives mass and inertia, so do not also give --mass"),
    (["--mass", "30"], "--inertia: is needed: give --mass and --inertia, or --box L H RHO"),
    (["--inertia", "0.3"], "--mass: is needed"),
    *((["--mass", value, "--inertia", "0.325"], f"--mass: must be positive and finite, got {float(value)}")
      for value in ("-30", "0", "nan", "inf")),
    (["--mass=-inf", "--inertia", "0.325"], "--mass: must be positive and finite, got -inf"),
    *((["--mass", "30", "--inertia", value], f"--inertia: must be positive and finite, got {float(value)}")
      for value in ("-0.3", "0", "nan", "inf")),
    ([*BODY, "--gravity", "-9.81"], "--gravity: must be non-negative, got -9.81"),
    ([*BODY, "--gravity", "nan"], "--gravity: must be finite, got nan"),
    ([*BODY, "--gravity", "inf"], "--gravity: must be finite, got inf"),
    ([*BODY, "--spring", "0", "1", "0", "0", "-800", "0.5"],
     "--spring: Spring.stiffness: must be non-negative, got -800.0"),
    ([*BODY, "--spring", "0", "1", "0", "0", "nan", "0.5"], "--spring: Spring.stiffness: must be finite, got nan"),
    ([*BODY, "--spring", "0", "1", "0", "0", "inf", "0.5"], "--spring: Spring.stiffness: must be finite, got inf"),
    ([*BODY, "--spring", "0", "1", "0", "0", "800", "-0.5"], "--spring: Spring.rest_length: must be non-negative"),
    ([*BODY, "--spring", "inf", "1", "0", "0", "800", "0.5"], r"--spring: Spring.anchor[0]: must be finite, got inf"),
    ([*BODY, "--damper", "-5", "8", "0.1"], "--damper: Damper.surge: must be non-negative, got -5.0"),
    ([*BODY, "--com", "1", "nan"], "--com: centre_of_mass[1]: must be finite, got nan"),
    ([*BODY, "--theta", "inf"], "--theta: must be finite, got inf"),
    ([*BODY, "--dofs", "roll"], "--dofs: unknown degree(s) of freedom ['roll'] in 'roll'"),
    ([*BODY, "--dofs", "heave+yaw"], "--dofs: unknown degree(s) of freedom ['yaw'] in 'heave+yaw'"),
    *(([*BODY, "--dt-internal", value], f"--dt-internal: must be positive and finite, got {float(value)} "
       "(leave it out for one internal step per communication step)") for value in ("0", "-0.01", "nan", "inf")),
    ([*BODY, "--model-identifier", "2body"], "--model-identifier: must be a C identifier, got '2body'"),
    ([*BODY, "--model-identifier", "my body"], "--model-identifier: must be a C identifier, got 'my body'"),
    ([*BODY, "--model-identifier", ""], "--model-identifier: must be a C identifier, got ''"),
])
def test_bad_value_is_refused_by_option(options: list[str], message: str, tmp_path: Path,
                                        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    assert_refused(options, tmp_path / "out" / "body.fmu", message, tmp_path, monkeypatch, capsys)


def test_out_that_is_no_file_in_a_folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "out" / "no_such_folder" / "body.fmu"
    assert_refused(BODY, missing, f"--out: the folder {missing.parent} does not exist", tmp_path, monkeypatch, capsys)
    folder = tmp_path / "out" / "a_folder"
    folder.mkdir()
    assert_refused(BODY, folder, f"--out: {folder} is a directory; give the path of the .fmu file to write",
                   tmp_path, monkeypatch, capsys)


def assert_refused(options: list[str], out: Path, message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                   capsys: pytest.CaptureFixture[str]) -> None:
    """export-fmu with options and --out out exits 2 with one line 'error: message...' and writes nothing."""
    (tmp_path / "out").mkdir(exist_ok=True)
    temp = tmp_path / "tmp"
    temp.mkdir(exist_ok=True)
    monkeypatch.setattr(tempfile, "tempdir", str(temp))
    before = sorted((tmp_path / "out").rglob("*"))
    assert main(["export-fmu", *options, "--out", str(out)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith(f"error: {message}") and captured.err.count("\n") == 1, captured.err
    assert sorted((tmp_path / "out").rglob("*")) == before
    assert list(temp.iterdir()) == []
