"""A run that blows up stops with step, time and particle, and leaves readable output."""
import h5py
import pytest
import numpy as np

from coupling import run_scene
from studies.dam_break import Params, build


def test_escaping_particle_stops_the_run(tmp_path):
    scene = build(Params(dx=0.01, t_end=0.1, tank_height=0.6))  # the paper's lid, 0.3 m above the water
    fluid = scene.solver.fluid
    k = int(np.argmax(fluid.pos[:, 1]))
    fluid.vel[k] = (0.0, 400.0)  # leaves the closed tank within a few steps
    ident = int(fluid.ident[k])
    result = run_scene(scene, tmp_path, progress=False)
    assert result.error is not None
    assert "step" in result.error and f"particle {ident}" in result.error
    assert result.n_steps < 20
    with h5py.File(tmp_path / "run.h5") as f:
        assert f["series"]["time"].shape[0] >= 1
        assert len(f["snapshots"]) >= 1
    assert (tmp_path / "probes.csv").read_text().startswith("time,")


def test_nan_stops_the_run(tmp_path):
    scene = build(Params(dx=0.01, t_end=0.1))
    scene.solver.fluid.rho[5] = np.nan
    result = run_scene(scene, tmp_path, progress=False)
    assert result.error is not None and "non-finite" in result.error


def test_density_band_is_the_studys(tmp_path):
    """A particle at 1.25 rho0 stops the run in the default band (0.8-1.2 rho0, named in the
    message); with the study's rho_band = (0.7, 1.3) the same start runs its steps."""
    def start(band):
        scene = build(Params(dx=0.01, t_end=0.003, rho_band=band))
        fluid = scene.solver.fluid
        k = int(np.argmin(np.hypot(fluid.pos[:, 0] - 0.3, fluid.pos[:, 1] - 0.15)))  # inside the column
        fluid.rho[k] = 1.25 * 1000.0
        return scene
    stopped = run_scene(start(None), tmp_path / "default", progress=False)
    assert stopped.error is not None and "density outside the sane band (0.8-1.2 rho0" in stopped.error
    wide = run_scene(start([0.7, 1.3]), tmp_path / "wide", progress=False)
    assert wide.error is None and wide.n_steps >= 10


def test_bad_density_band_is_named():
    from studies.params import ParameterError, resolve
    for band in ([1.1, 1.3], [0.8], "wide"):
        with pytest.raises(ParameterError, match=r"^rho_band:"):
            resolve(Params, {"rho_band": band})


def _escape(params, phase):
    """The scene of ``params`` with its highest particle of ``phase`` shot upwards at 400 m/s
    (out of the closed tank within a few steps); (scene, its id)."""
    scene = build(params)
    fluid = scene.solver.fluid
    z = np.where(fluid.phase == phase, fluid.pos[:, 1], -np.inf)
    k = int(np.argmax(z))
    fluid.vel[k] = (0.0, 400.0)
    return scene, int(fluid.ident[k])


def test_escaping_particle_removed_and_counted(tmp_path):
    """out_of_domain = remove: the particle that leaves the tank is taken out and counted, the
    run goes on to its end with every other particle, ids unchanged."""
    scene, ident = _escape(Params(dx=0.01, t_end=0.01, tank_height=0.6, out_of_domain="remove"), 0)
    before = set(scene.solver.fluid.ident.tolist())
    result = run_scene(scene, tmp_path, progress=False)
    assert result.error is None and result.n_steps >= 20
    left = scene.solver.fluid.ident.tolist()
    assert set(left) == before - {ident} and len(left) == len(set(left))
    assert scene.solver.lifecycle["removed_water"] == 1 and scene.solver.lifecycle["removed_air"] == 0


def test_remove_air_takes_air_only(tmp_path):
    """out_of_domain = remove_air with two phases: an air particle outside the box is removed,
    a water particle outside still stops the run, naming it.  (Each is put just above the
    lid, within the neighbour grid's margin: shot there, air is compressed past the density
    band at the lid first.)"""
    def outside(phase):
        scene = build(Params(dx=0.02, t_end=0.004, phases=2, out_of_domain="remove_air"))
        solver = scene.solver
        k = int(np.argmax(np.where(solver.fluid.phase == phase, solver.fluid.pos[:, 1], -np.inf)))
        solver.fluid.pos[k, 1] = solver.domain_hi[1] + 0.3 * solver.opt.h
        return scene, int(solver.fluid.ident[k])
    scene, ident = outside(1)
    n0 = scene.solver.fluid.n
    result = run_scene(scene, tmp_path / "air", progress=False)
    assert result.error is None and result.n_steps >= 20
    assert scene.solver.lifecycle["removed_air"] == 1 and scene.solver.lifecycle["removed_water"] == 0
    assert scene.solver.fluid.n == n0 - 1 and ident not in scene.solver.fluid.ident
    scene, ident = outside(0)
    stopped = run_scene(scene, tmp_path / "water", progress=False)
    assert stopped.error is not None and "particle left the domain" in stopped.error
    assert f"particle {ident}" in stopped.error


def test_out_of_domain_is_checked():
    from studies.params import ParameterError, resolve
    with pytest.raises(ParameterError, match=r"^out_of_domain: must be one of"):
        resolve(Params, {"out_of_domain": "ignore"})


def test_out_of_band_removes_air_only(tmp_path):
    """out_of_band = remove_air with two phases: an air particle whose density leaves the band
    is removed and counted, the run goes on; a water particle out of the band still stops the
    run, naming it (as out_of_domain's remove_air)."""
    def off_band(phase, factor):
        scene = build(Params(dx=0.02, t_end=0.004, phases=2, out_of_band="remove_air"))
        solver = scene.solver
        k = int(np.argmin(np.where(solver.fluid.phase == phase, np.abs(solver.fluid.pos[:, 0] - 0.3), np.inf)))
        solver.fluid.rho[k] *= factor
        return scene, int(solver.fluid.ident[k])
    scene, ident = off_band(1, 2.0)
    n0 = scene.solver.fluid.n
    result = run_scene(scene, tmp_path / "air", progress=False)
    assert result.error is None and result.n_steps >= 20
    assert scene.solver.lifecycle["removed_air"] == 1 and scene.solver.lifecycle["removed_water"] == 0
    assert scene.solver.fluid.n == n0 - 1 and ident not in scene.solver.fluid.ident
    scene, ident = off_band(0, 1.25)
    stopped = run_scene(scene, tmp_path / "water", progress=False)
    assert stopped.error is not None and "density outside the sane band" in stopped.error
    assert f"particle {ident}" in stopped.error


def test_out_of_band_is_checked():
    from studies.params import ParameterError, resolve
    with pytest.raises(ParameterError, match=r"^out_of_band: must be one of"):
        resolve(Params, {"out_of_band": "drop"})
