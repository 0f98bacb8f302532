#!/usr/bin/env python3
"""A coarse-grid flutter boundary through the Python module, plotted with matplotlib.

    bash cases/setup                      # builds build/python/hopf*.so
    PYTHONPATH=build/python python3 cases/sweep_example.py [out.png]
    mpirun -n 2 env PYTHONPATH=build/python python3 cases/sweep_example.py   # the same on 2 ranks
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import hopf

case = "cases/naca0012_light.toml"
out = sys.argv[1] if len(sys.argv) > 1 else "out/sweep_example.png"
b = hopf.sweep(case, level="coarse", mach="0.5:0.8:0.05")
start = hopf.point(case, level="coarse", mach=0.5)
if hopf.rank() == 0:
    ok = b["converged"]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 7))
    top.plot(b["mach"][ok], b["ubar"][ok], "o-", label="Hopf points (coarse grid)")
    top.plot([0.5], [start["ubar"]], "k+", ms=12, label="hopf.point at M = 0.5")
    top.set_ylabel("Ubar"); top.grid(True); top.legend()
    top.set_title(f"NACA0012, mu_s = {b['mu_s']:g}: flutter boundary")
    bottom.plot(b["mach"][ok], b["omega"][ok] * b["ubar"][ok] / 2, "s-")
    bottom.set_xlabel("Mach"); bottom.set_ylabel("omega / omega_alpha"); bottom.grid(True)
    import os
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    fig.savefig(out, dpi=100)
    print(f"{int(ok.sum())} of {len(ok)} points converged; Ubar at M = 0.5: {start['ubar']:.8f}; wrote {out}")
