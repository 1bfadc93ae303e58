"""The wall pressure sensor (fluid.probes.WallSensor) against hydrostatics, and its reading
where its kernel support is only partly wet."""
import numpy as np
import pytest

from fluid import FluidOptions, PhaseEOS
from fluid.geometry import lattice
from fluid.probes import WallSensor
from studies.tank import water_in_box

DX, WIDTH, DEPTH, G, RHO = 0.005, 0.3, 0.2, 9.81, 1000.0


def _tank(depth: float):
    opt = FluidOptions(dx=DX, phases=(PhaseEOS(RHO, 20.0),), gravity=(0.0, -G))
    return water_in_box(opt, (0.0, 0.0, WIDTH, depth), (WIDTH, 0.4), 3, closed_top=True, still_level=depth)


def _sensor(z: float, wet: bool) -> WallSensor:
    lat = lattice(WIDTH - 6 * DX, 0.0, WIDTH, 0.4, DX) if wet else None
    return WallSensor("p", WIDTH, z, 0.004, 5, wet_lattice=lat, dx=DX)


@pytest.mark.parametrize("z", [0.003, 0.05, 0.15])
@pytest.mark.parametrize("wet", [True, False])
def test_sensor_reads_hydrostatic_pressure(z, wet):
    """A still tank, sensor at height z on the right wall: rho g (d - z), fully wet, so the
    wet-lattice normalisation equals Shepard's (3 % covers the lattice's first half cell)."""
    solver = _tank(DEPTH)
    (p,) = _sensor(z, wet).sample(solver)
    assert p == pytest.approx(RHO * G * (DEPTH - z), rel=0.03)


def test_a_film_on_the_sensor_reads_nearly_atmospheric():
    """Two rows of water (a film 2 dx deep) under a sensor 1.5 dx above them: plain Shepard
    gives the film's own pressure extrapolated upwards (eq. 8's g term makes it negative); with the wet lattice the missing
    water counts as air at p = 0, so the reading is a small fraction of it."""
    solver = _tank(2 * DX)
    z = 3.5 * DX
    (shepard,) = _sensor(z, wet=False).sample(solver)
    (wet,) = _sensor(z, wet=True).sample(solver)
    film = RHO * G * 2 * DX
    print(f"film reading: Shepard {shepard:.2f} Pa, wet-normalised {wet:.2f} Pa, film bed pressure {film:.1f} Pa")
    assert abs(shepard) > 0.5 * film  # plain Shepard: the film's pressure extrapolated above its surface
    assert abs(wet) < 0.05 * film
