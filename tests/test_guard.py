"""A run that blows up stops with step, time and particle, and leaves readable output."""
import h5py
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
