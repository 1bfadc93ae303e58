"""benchmarks/option_comparison.py reuses a completed run only when it was made with the
parameters asked for (a folder linked from elsewhere, or left by an earlier comparison, must
not be tabulated as what it is not)."""
from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def load_module():
    spec = importlib.util.spec_from_file_location("option_comparison", ROOT / "benchmarks" / "option_comparison.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def completed_run(folder: Path, parameters: dict) -> None:
    folder.mkdir()
    (folder / "summary.json").write_text(json.dumps({"status": "completed", "parameters": parameters}))


def test_reuses_a_run_made_with_the_asked_parameters(tmp_path):
    oc = load_module()
    completed_run(tmp_path / "a", {"dx": 0.02, "phases": 2, "rho_band": [0.5, 1.5]})
    s = oc.run_or_reuse("wave_tank", {"dx": 0.02, "phases": "2", "rho_band": "0.5,1.5"}, tmp_path / "a")
    assert s["parameters"]["phases"] == 2


def test_refuses_a_run_made_with_other_parameters(tmp_path):
    oc = load_module()
    completed_run(tmp_path / "b", {"dx": 0.02, "phases": 1})
    with pytest.raises(SystemExit, match=r"phases: saved 1, asked 2"):
        oc.run_or_reuse("wave_tank", {"dx": 0.02, "phases": "2"}, tmp_path / "b")
    with pytest.raises(SystemExit, match=r"c_air: saved '\(absent\)'"):
        oc.run_or_reuse("wave_tank", {"dx": 0.02, "phases": "1", "c_air": "24.4"}, tmp_path / "b")
