"""`oceansph animate`: a run folder's snapshots as a movie or one PNG frame."""
import numpy as np
import pytest
from PIL import Image

from coupling.output import RunWriter
from fluid import KIND_FLUID, KIND_MOVING, KIND_WALL
from fluid.particles import ParticleSet
from studies.animate import group_outlines, movie_path, scan
from studies.cli import main

N_SNAPS = 4


def _scene_run(folder, spike: float = 0.0) -> None:
    """Fluid on a lattice, a wall row, and a 3 x 3 box (group 0) that moves right each snapshot;
    fluid pressure 0..99 Pa, with one particle at ``spike`` Pa in the last snapshot."""
    xs, zs = np.meshgrid(np.arange(10) * 0.1, np.arange(10) * 0.1 + 0.1)
    with RunWriter(folder, {"dx": 0.1}, ()) as out:
        for k in range(N_SNAPS):
            fluid = ParticleSet.build(np.column_stack([xs.ravel(), zs.ravel()]), 1000.0, 0.01, KIND_FLUID)
            fluid.p[:] = np.arange(100.0)
            if spike and k == N_SNAPS - 1:
                fluid.p[0] = spike
            wall = ParticleSet.build(np.column_stack([np.arange(12) * 0.1 - 0.1, np.zeros(12)]), 1000.0, 0.01, KIND_WALL)
            bx, bz = np.meshgrid(np.arange(3) * 0.1 + 1.2 + 0.1 * k, np.arange(3) * 0.1 + 0.3)
            box = ParticleSet.build(np.column_stack([bx.ravel(), bz.ravel()]), 1000.0, 0.01, KIND_MOVING, group=0)
            out.snapshot(0.1 * k, [fluid, wall, box])


def test_gif_has_a_frame_per_snapshot(tmp_path):
    _scene_run(tmp_path)
    out = tmp_path / "m.gif"
    assert main(["animate", str(tmp_path), "--field", "speed", "--out", str(out), "--quiet"]) == 0
    with Image.open(out) as im:
        assert im.n_frames == N_SNAPS


def test_png_frame_and_fields(tmp_path):
    _scene_run(tmp_path)
    for field in ("p", "rho", "kind", "phase"):
        out = tmp_path / f"{field}.png"
        assert main(["animate", str(tmp_path), "--field", field, "--out", str(out), "--time", "0.1", "--quiet"]) == 0
        with Image.open(out) as im:
            assert im.size[0] >= 800


def test_colour_scale_ignores_a_spike_and_the_view_ends_above_the_fluid(tmp_path):
    _scene_run(tmp_path, spike=1e6)
    (lo, hi), top = scan(tmp_path, "p")
    assert top == pytest.approx(1.0)
    assert lo == pytest.approx(np.percentile(np.arange(100.0), 1), abs=1.0)
    assert hi < 200.0  # the 1e6 Pa particle does not stretch the scale


def test_outline_of_a_group_is_its_hull():
    xs, zs = np.meshgrid(np.arange(3) * 0.1, np.arange(3) * 0.1)
    pos = np.column_stack([xs.ravel(), zs.ravel()])
    rings = group_outlines(np.vstack([pos, [[5.0, 5.0]]]), np.array([0] * 9 + [-1]))
    assert len(rings) == 1
    ring = rings[0]
    assert np.array_equal(ring[0], ring[-1]) and len(ring) == 5  # four corners, closed
    assert {tuple(np.round(v, 9)) for v in ring} == {(0.0, 0.0), (0.2, 0.0), (0.0, 0.2), (0.2, 0.2)}
    line = group_outlines(np.array([[0.0, 0.0], [0.1, 0.0], [0.2, 0.0]]), np.zeros(3, dtype=int))[0]
    assert line[:2].tolist() == [[0.0, 0.0], [0.2, 0.0]]  # collinear: the segment between its ends


def test_mp4_falls_back_to_gif_without_ffmpeg(tmp_path, monkeypatch):
    monkeypatch.setattr("studies.animate.shutil.which", lambda name: None)
    assert movie_path(tmp_path, "p", tmp_path / "m.mp4") == tmp_path / "m.gif"
    assert movie_path(tmp_path, "p", None) == tmp_path / "movie_p.gif"
    monkeypatch.setattr("studies.animate.shutil.which", lambda name: "/usr/bin/ffmpeg")
    assert movie_path(tmp_path, "p", None) == tmp_path / "movie_p.mp4"
