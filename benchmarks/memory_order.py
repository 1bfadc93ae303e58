"""How much the memory order of the particles costs: the momentum pass on a saved flowing
dam-break state (benchmarks/flowing_window.py prepare --dx DX) with the fluid renumbered in
the engine's cell order, in Morton order and at random (the lists renumbered alike).

    python benchmarks/memory_order.py DX
"""
import pickle
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
import numpy as np  # noqa: E402

from benchmarks.flowing_window import KERNEL, state_path  # noqa: E402
from fluid.equations import momentum_pass  # noqa: E402
from studies.dam_break import Params, build  # noqa: E402

dx = float(sys.argv[1])
saved = pickle.load(open(state_path(dx), "rb"))
sc = build(Params(dx=saved["dx"], **(KERNEL | saved["tank"])))
s = sc.solver
s.restore_state(saved["state"])
f, so, nb_ = s.fluid, s.solid, s.nbh
n = f.n

def morton(pos, size):
    q = ((pos - pos.min(axis=0)) / size).astype(np.int64)
    key = np.zeros(len(pos), dtype=np.int64)
    for b in range(16):
        key |= ((q[:, 0] >> b) & 1) << (2 * b) | ((q[:, 1] >> b) & 1) << (2 * b + 1)
    return key

orders = {"cells (engine)": np.arange(n), "morton (cell/4)": np.argsort(morton(f.pos, s.grid.size / 4), kind="stable"),
          "random": np.random.default_rng(1).permutation(n)}
res = {}
for name, perm in orders.items():
    inv = np.empty(n, dtype=np.int64); inv[perm] = np.arange(n)
    ff = np.zeros(nb_.ff.index.shape[0], dtype=np.uint32)  # absolute 32-bit entries: each row keeps its place
    i_all, j_all = nb_.ff.pairs()
    start, count = nb_.ff.rows[:, :2].T.astype(np.int64)
    ff[np.repeat(start - np.cumsum(count) + count, count) + np.arange(count.sum())] = inv[j_all]
    ffn = nb_.ff.rows[perm].copy(); ffn[:, 2] = 0
    fs = nb_.fs.index.copy(); fsn = nb_.fs.rows[perm].copy()
    A = (f.pos[perm].copy(), f.vel[perm].copy(), f.rho[perm].copy(), f.pvol2[perm].copy(), f.mass[perm].copy(),
         f.phase[perm].copy(), ff, ffn, so.pos, so.vel, s.wall_ghost, s.wall_rho, s.wall_pvol2, s.wall_mass, fs, fsn,
         s.opt.h, s.cubic, s.gx, s.gz, s.c0_t, s.alpha, s.alpha_within, None, s.mu_t, s.wall_lam, s.period,
         np.zeros((n, 2)))
    momentum_pass(*A)
    acc = A[-1][inv]
    t = []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(10):
            momentum_pass(*A)
        t.append((time.perf_counter() - t0) / 10)
    res[name] = np.median(t)
    if name == "cells (engine)":
        ref = acc.copy()
    print(f"n = {n}: {name:16s} {1e3 * res[name]:7.2f} ms  {1e9 * res[name] / n:6.1f} ns per fluid particle"
          f"  (acc equal to the engine's order: {np.allclose(acc, ref, rtol=1e-12, atol=1e-9)})", flush=True)
