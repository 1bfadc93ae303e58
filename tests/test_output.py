"""Run output that the field's tools open as they are: run.xdmf with an explicit connectivity
(VTK's XDMF reader and ParaView see every particle of every snapshot, also when the count
changes), output times hit exactly, a unit for every series, and view.py in the run folder."""
import json
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np
import pytest

from coupling import Schedule, run_scene
from coupling.output import VIEW_SCRIPT, RunWriter, read_snapshot, read_units
from coupling.schedule import SNAP, aligned_step
from fluid import KIND_FLUID, KIND_WALL
from fluid.particles import ParticleSet
from studies.hydrostatic import Params, build

ROOT = Path(__file__).resolve().parents[1]
ARRAYS = ("velocity", "rho", "p", "kind", "phase", "group", "ident")
SIZES = (7, 12, 4)  # particles of each snapshot, as an open boundary makes them


def _particles(n_fluid: int, n_wall: int = 3) -> list[ParticleSet]:
    fluid = ParticleSet.build(np.column_stack([np.arange(n_fluid) * 0.1, np.ones(n_fluid)]), 1000.0, 0.01, KIND_FLUID)
    wall = ParticleSet.build(np.column_stack([np.arange(n_wall) * 0.1, np.zeros(n_wall)]), 1000.0, 0.01, KIND_WALL)
    fluid.p[:] = np.arange(n_fluid)
    return [fluid, wall]


def _varying_run(folder: Path) -> None:
    with RunWriter(folder, {"dx": 0.1}, ("a",), ("Pa",)) as out:
        for k, n in enumerate(SIZES):
            out.series_row(0.5 * k, (float(k),))
            out.snapshot(0.5 * k, _particles(n - 3))


def test_snapshots_of_varying_size_have_their_own_connectivity(tmp_path):
    _varying_run(tmp_path)
    root = ET.parse(tmp_path / "run.xdmf").getroot()
    grids = root.findall("./Domain/Grid/Grid")
    assert [float(g.find("Time").get("Value")) for g in grids] == [0.0, 0.5, 1.0]
    with h5py.File(tmp_path / "run.h5") as f:
        for grid, n in zip(grids, SIZES):
            topo = grid.find("Topology")
            assert (topo.get("TopologyType"), topo.get("NumberOfElements"), topo.get("NodesPerElement")) == \
                ("Polyvertex", str(n), "1")
            item = topo.find("DataItem")
            assert item.get("Dimensions") == str(n) and item.get("Format") == "HDF"
            h5name, path = item.text.split(":")
            assert h5name == "run.h5"
            assert np.array_equal(f[path][()], np.arange(n))
            for a in grid.findall("Attribute"):
                assert a.find("DataItem").get("Dimensions").split()[0] == str(n)
        assert f["snapshots/00001/p"].attrs["units"] == "Pa" and f["snapshots/00001/pos"].attrs["units"] == "m"
    assert sorted(a.get("Name") for a in grids[0].findall("Attribute")) == sorted(ARRAYS)
    assert not list(tmp_path.glob(".*.tmp"))  # written beside and renamed
    assert "connectivity" not in read_snapshot(tmp_path, 0.5)


def test_vtk_xdmf_reader_sees_every_particle(tmp_path):
    xdmf2 = pytest.importorskip("vtkmodules.vtkIOXdmf2")
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

    _varying_run(tmp_path)
    reader = xdmf2.vtkXdmfReader()
    reader.SetFileName(str(tmp_path / "run.xdmf"))
    reader.UpdateInformation()
    times = reader.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    assert list(times) == [0.0, 0.5, 1.0]
    for t, n in zip(times, SIZES):
        reader.UpdateTimeStep(t)
        data = reader.GetOutputDataObject(0)
        assert data.GetNumberOfPoints() == data.GetNumberOfCells() == n
        pd = data.GetPointData()
        assert sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())) == sorted(ARRAYS)
        assert all(pd.GetArray(a).GetNumberOfTuples() == n for a in ARRAYS)
        p = pd.GetArray("p")
        assert [p.GetValue(i) for i in range(n - 3)] == list(range(n - 3))


@pytest.mark.skipif(not (shutil.which("pvpython") and shutil.which("xvfb-run")), reason="needs ParaView and Xvfb")
def test_paraview_default_reader_sees_every_particle(tmp_path):
    _varying_run(tmp_path)
    png = tmp_path / "shot.png"
    server = str(100 + os.getpid() % 800)  # -a searches upwards from here: apart from others' xvfb-run
    command = ["xvfb-run", "-a", "-n", server, "-s", "-noreset", "pvpython",
               str(ROOT / "benchmarks" / "paraview_check.py"), str(tmp_path), "--png", str(png)]
    run = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    lines = [ln for ln in run.stdout.splitlines() if " t = " in ln]
    assert len(lines) == 2 * len(SIZES)
    assert [ln.split()[0] for ln in lines] == ["Xdmf3ReaderS"] * 3 + ["XdmfReader"] * 3
    assert [int(ln.split()[6]) for ln in lines] == [int(ln.split()[8]) for ln in lines] == list(SIZES) * 2
    assert png.stat().st_size > 1000


def test_view_script_and_units_are_written(tmp_path):
    _varying_run(tmp_path)
    assert (tmp_path / "view.py").read_text() == VIEW_SCRIPT.read_text()
    compile((tmp_path / "view.py").read_text(), "view.py", "exec")
    assert read_units(tmp_path) == {"time": "s", "a": "Pa"}
    with h5py.File(tmp_path / "run.h5") as f:
        assert {k: f["series"][k].attrs["units"] for k in f["series"]} == {"time": "s", "a": "Pa"}
    assert (tmp_path / "probes.csv").read_text().splitlines()[0] == "time,a"  # one plain header row
    with pytest.raises(ValueError, match="units"):
        RunWriter(tmp_path / "bad", {}, ("a", "b"), ("Pa",))


def test_aligned_step():
    assert aligned_step(0.0, 0.3, [1.0]) == 0.3  # far from the output time: unchanged
    assert aligned_step(0.9, 0.3, [1.0, None]) == 1.0 - 0.9  # would pass it: shortened onto it
    assert aligned_step(0.0, 1.0 - 0.5 * SNAP, [1.0]) == 1.0  # would stop a hair short: stretched
    assert aligned_step(0.0, 1.0 - 5 * SNAP, [1.0]) == 1.0 - 5 * SNAP
    assert aligned_step(1.0, 0.3, [1.0, 1.2]) == pytest.approx(0.2)  # the reached time is ignored
    t = sum([0.1] * 9)  # 0.8999999999999999: a multiple of dt lands on 1.0 within round-off
    assert aligned_step(t, 0.1, [1.0]) == 0.1


def test_schedule_next_time():
    s = Schedule(interval=0.1)
    assert s.next_time() == 0.0 and s.due(0, 0.0) and s.next_time() == 0.1
    assert not s.due(1, 0.05)
    assert s.due(2, 0.1) and s.next_time() == pytest.approx(0.2)
    assert s.due(3, 0.35) and s.next_time() == pytest.approx(0.4)  # skips what it passed
    assert Schedule(steps=5).next_time() is None


def _tiny(**changes):
    """The hydrostatic tank at dx = 5 cm for 0.05 s (about 40 steps of 8e-4 s)."""
    return build(Params(dx=0.05, t_end=0.05, **changes))


def test_output_times_land_on_their_schedule(tmp_path):
    scene = _tiny()  # time step from eqs. 17-19 each step (dt_mode cfl): no multiple of it hits the times
    scene.probe_schedule = Schedule(interval=0.003)
    scene.snapshot_schedule = Schedule(interval=0.02)
    scene.snapshot_times = (0.0123, 0.04)  # 0.04 is also on the schedule: written once
    result = run_scene(scene, tmp_path, progress=False)
    assert result.error is None
    with h5py.File(tmp_path / "run.h5") as f:
        snaps = [f["snapshots"][k].attrs["time"] for k in f["snapshots"]]
        probes = f["series"]["time"][()]
    np.testing.assert_allclose(snaps, [0.0, 0.0123, 0.02, 0.04], rtol=1e-12, atol=0)
    np.testing.assert_allclose(probes, 0.003 * np.arange(17), rtol=1e-12, atol=1e-15)
    assert result.t == pytest.approx(0.05, rel=1e-12)


def test_alignment_leaves_a_fitting_fixed_step_alone(tmp_path):
    runs = []
    for align in (True, False):
        scene = _tiny(dt_mode="fixed", dt=5e-4)  # probes every 4 steps, snapshots every 20
        scene.probe_schedule, scene.snapshot_schedule = Schedule(interval=0.002), Schedule(interval=0.01)
        scene.align_to_outputs = align
        result = run_scene(scene, tmp_path / str(align), progress=False)
        runs.append((result.n_steps, scene.solver.fluid.pos.copy(), scene.solver.t))
    assert runs[0][0] == runs[1][0] == 100
    assert np.array_equal(runs[0][1], runs[1][1]) and runs[0][2] == runs[1][2]


def test_a_study_run_has_units_for_every_column(tmp_path):
    run_scene(_tiny(), tmp_path, progress=False)
    units = json.loads((tmp_path / "probes.units.json").read_text())
    assert units == {"time": "s", "p_bottom": "Pa", "u_max": "m/s"}
    assert (tmp_path / "run.xdmf").exists() and (tmp_path / "view.py").exists()

