"""Cell lists and Verlet lists against brute force on random sets, with the skin."""
import numpy as np
import pytest

from fluid.cells import CellGrid
from fluid.particles import KIND_FLUID, KIND_WALL, ParticleSet
from fluid.solver import CellList, Neighbourhood


def _brute_pairs(a, b, radius, same):
    d = np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(-1))
    close = d < radius
    if same:
        np.fill_diagonal(close, False)
    return [set(np.nonzero(row)[0].tolist()) for row in close]


def _row(nl, i):
    start, count = nl.rows[i]
    return nl.index[start: start + count]


def _listed(nl, i):
    return set(_row(nl, i).tolist())


def _pairs_within(nl, a, b, radius):
    """Pairs of the list closer than radius now (what a pass keeps)."""
    out = []
    for i in range(a.shape[0]):
        js = _row(nl, i)
        d = np.hypot(*(a[i] - b[js]).T) if js.size else np.zeros(0)
        out.append(set(js[d < radius].tolist()))
    return out


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_verlet_lists_match_brute_force(seed):
    rng = np.random.default_rng(seed)
    support, skin = 0.045, 0.1
    fluid = ParticleSet.build(rng.uniform([0.0, 0.0], [1.0, 0.6], size=(1200, 2)), rho=1000.0, vol=1e-4,
                              kind=KIND_FLUID)
    solid = ParticleSet.build(rng.uniform([0.0, 0.0], [1.0, 0.6], size=(300, 2)), rho=1000.0, vol=1e-4,
                              kind=KIND_WALL)
    grid = CellGrid.covering((-0.1, -0.1), (1.1, 0.7), support * (1 + skin))
    nbh = Neighbourhood(grid, fluid, solid, support)
    assert nbh.rebuild(fluid, solid) is None
    assert sorted(fluid.ident.tolist()) == list(range(1200))  # sorted by cell: a permutation
    for nl, a, b, same in ((nbh.ff, fluid.pos, fluid.pos, True), (nbh.fs, fluid.pos, solid.pos, False),
                           (nbh.sf, solid.pos, fluid.pos, False)):
        truth = _brute_pairs(a, b, nbh.radius, same)
        assert all(_listed(nl, i) == truth[i] for i in range(a.shape[0]))
    # move every particle by just under half the skin: no rebuild, and the lists
    # still hold every pair within the kernel support
    for ps in (fluid, solid):
        step = rng.normal(size=ps.pos.shape)
        step *= (0.49 * support * skin / np.linalg.norm(step, axis=1))[:, None]
        ps.pos += step
    assert not nbh.needs_rebuild(fluid, solid)
    for nl, a, b, same in ((nbh.ff, fluid.pos, fluid.pos, True), (nbh.fs, fluid.pos, solid.pos, False),
                           (nbh.sf, solid.pos, fluid.pos, False)):
        truth = _brute_pairs(a, b, support, same)
        assert _pairs_within(nl, a, b, support) == truth
    fluid.pos[0, 0] += support * skin  # now more than half the skin from where it was listed
    assert nbh.needs_rebuild(fluid, solid)


def test_list_grows_when_it_overflows():
    """A set that gathers into a dense clump after a sparse first build: the blocks outgrow
    the segments sized from the first build's counts, the build is repeated with the counted
    sizes, and the rows are right, inside the index and disjoint."""
    rng = np.random.default_rng(3)
    sparse = rng.uniform(0.0, 1.0, size=(1000, 2))
    fluid = ParticleSet.build(sparse, rho=1000.0, vol=1e-2, kind=KIND_FLUID)
    grid = CellGrid.covering((-0.1, -0.1), (1.1, 1.1), 0.05)
    nbh = Neighbourhood(grid, fluid, ParticleSet.empty(), 0.045)
    nbh.rebuild(fluid, ParticleSet.empty())
    retries = nbh.ff.n_retries  # the first build has no counts to size its segments
    fluid.pos[:] = rng.uniform(0.4, 0.5, size=(1000, 2))  # very dense: 100 and more neighbours each
    nbh.rebuild(fluid, ParticleSet.empty())
    assert nbh.ff.n_retries == retries + 1
    assert nbh.ff.rows[:, 1].min() > 100
    truth = _brute_pairs(fluid.pos, fluid.pos, nbh.radius, True)
    assert all(_listed(nbh.ff, i) == truth[i] for i in range(1000))
    start, count = nbh.ff.rows.T.astype(np.int64)
    order = np.argsort(start)
    assert (start[order][1:] >= (start + count)[order][:-1]).all()  # disjoint rows
    assert (start + count).max() <= nbh.ff.index.shape[0]
    nbh.rebuild(fluid, ParticleSet.empty())  # the same clump: the segments fit now
    assert nbh.ff.n_retries == retries + 1


def test_particle_outside_grid_is_reported():
    ps = ParticleSet.build(np.array([[0.1, 0.1], [5.0, 0.1]]), rho=1000.0, vol=1e-4, kind=KIND_FLUID)
    grid = CellGrid.covering((0.0, 0.0), (1.0, 1.0), 0.1)
    assert CellList(grid, 2).build(ps) == 1
