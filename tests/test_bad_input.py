"""Bad input is rejected before the run with the field's name and the reason."""
import pytest

from studies.cli import main
from studies.params import ParameterError
from studies.runner import run_study


@pytest.mark.parametrize("values,field", [
    ({"dx": -0.01}, "dx"),
    ({"L": 2.0}, "L"),
    ({"H": 0.7, "tank_height": 0.6}, "H"),
    ({"probe_interval": 0.05}, "probe_interval"),
    ({"no_such_key": 1}, "no_such_key"),
    ({"dx": "abc"}, "dx"),
    ({"dt": 1e-3, "dx": 0.01}, "dt"),
    ({"kernel": "gauss", "dx": 0.01}, "kernel"),
    ({"dt_mode": "adaptive"}, "dt_mode"),
    ({"cfl": 1.5}, "cfl"),
    ({"wall_shear": "slippery"}, "wall_shear"),
    ({"wall_shear": "laminar"}, "wall_shear"),  # laminar no-slip needs mu
    ({"h_factor": 2.0, "wall_layers": 3}, "wall_layers"),  # 3 layers do not fill the support of h = 2 dx
])
def test_dam_break_rejects(values, field, tmp_path):
    with pytest.raises((ParameterError, ValueError), match=field):
        run_study("dam_break", values, tmp_path, progress=False)
    assert not (tmp_path / "run.h5").exists()


@pytest.mark.parametrize("values,field", [
    ({"damping_start": 1.0}, "damping_start"),
    ({"damping_start": 7.0, "damping_beta": -1.0}, "damping_beta"),
    ({"reflection_x": 5.8}, "reflection_x"),
    ({"freeboard": 0.05}, "freeboard"),
    ({"envelope_spacing": -0.25}, "envelope_spacing"),
    ({"envelope_spacing": 3.0}, "envelope_spacing"),  # fewer than three gauges
    ({"h_factor": 2.0, "wall_layers": 3}, "wall_layers"),  # 3 wall layers fit h <= 1.75 dx
])
def test_wave_tank_rejects(values, field, tmp_path):
    with pytest.raises((ParameterError, ValueError), match=field):
        run_study("wave_tank", values, tmp_path, progress=False)
    assert not (tmp_path / "run.h5").exists()


def test_cli_names_the_field(tmp_path, capsys):
    rc = main(["run", "dam_break", "--dx", "-1", "--out", str(tmp_path / "r")])
    assert rc == 2
    assert "dx" in capsys.readouterr().err


def test_cli_unknown_key_in_toml(tmp_path, capsys):
    scene = tmp_path / "scene.toml"
    scene.write_text('study = "hydrostatic"\ndepth = 0.4\nbogus = 3\n')
    assert main(["run", str(scene), "--out", str(tmp_path / "r")]) == 2
    assert "bogus" in capsys.readouterr().err


def test_cli_unknown_study(capsys):
    assert main(["run", "no_such_study"]) == 2
    assert "no_such_study" in capsys.readouterr().err


def test_shipped_scene_file_resolves():
    from pathlib import Path

    from studies.params import read_toml, resolve
    from studies.registry import get_study

    name, values = read_toml(Path(__file__).parent.parent / "studies" / "scenes" / "dam_break_coarse.toml")
    params = resolve(get_study(name).params, values)
    assert name == "dam_break" and params.dx == 0.01 and params.alpha == 0.05
