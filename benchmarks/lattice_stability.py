"""Which particle lattices stay at rest under pressure: the lowest eigenvalue of the
dynamical matrix (fluid.lattice_stability) for each kernel, h / dx and lattice, and the
growth rate it gives at the bed of the still wave tank (p = rho g d, d = 0.27 m).

    python benchmarks/lattice_stability.py [--h 1.2,1.3,...] [--samples 41]
"""
from __future__ import annotations

import argparse

from fluid.kernels import KERNELS
from fluid.lattice_stability import LATTICES, growth_rate, least_stable_mode

RHO, G, DEPTH = 1000.0, 9.81, 0.27


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h", default="1.2,1.3,1.4,1.5,1.6,1.7,1.75,1.8,1.9,2.0,2.2",
                    help="h / dx values, comma-separated")
    ap.add_argument("--samples", type=int, default=41, help="wave vectors a side of the Brillouin zone")
    args = ap.parse_args()
    print("| kernel | lattice | h/dx | lowest eigenvalue (W, dx = 1) | at k dx / pi | growth at the bed, dx 0.02 / 0.01 m (1/s) |")
    print("|---|---|---|---|---|---|")
    for kernel in KERNELS:
        for kind in LATTICES:
            for hf in (float(v) for v in args.h.split(",")):
                lam, k, _ = least_stable_mode(hf, kind, kernel, args.samples)
                rates = [growth_rate(lam, RHO * G * DEPTH, RHO, dx) for dx in (0.02, 0.01)]
                verdict = f"{rates[0]:.1f} / {rates[1]:.1f}" if lam < 0 else "stable"
                print(f"| {kernel} | {kind} | {hf:g} | {lam:+.2e} | ({k[0]:.2f}, {k[1]:.2f}) | {verdict} |")


if __name__ == "__main__":
    main()
