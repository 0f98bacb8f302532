#!/usr/bin/env python3
"""What any preconditioner built from the paper's modified-order Jacobian can reach (issue 17).

The Newton systems are solved with the exact Jacobian A (eq. 20, steady Newton-Krylov) and
preconditioned by an approximation of the modified-order matrix Abar: BILU(0) or the multilevel cycle.
However good that approximation, the Krylov iterations cannot fall below those preconditioned by the
exact inverse of Abar's system. This script measures that floor on the systems `hopf export` writes:

  Hopf: the bordered Newton system H of eq. (20) at the converged point (hopf_system.mtx, its
        right-hand side hopf_rhs.mtx), preconditioned by the exact LU of Hbar, H with Abar in place of
        A in its two fluid-structure blocks (what BILU(0) and the cycle approximate); and the same for
        b = H x ones, the right-hand side on which `hopf export` counts its own preconditioner's full
        GMRES iterations (summary.json gmres_full, printed beside: the solver against the floor);
  steady: A x = b (the steady Newton system as the CFL number grows), preconditioned by the exact LU of
        Abar; b random (seeded), since export writes no steady right-hand side.

Full (unrestarted) GMRES, right-preconditioned, so its residual is the true one; the iterations to
1e-2, 1e-4, 1e-6 of |b|. Needs SciPy (Debian: apt-get install -y python3-scipy).
Usage: python3 bench/floor.py OUT.json EXPORT_DIR...   (bench/bench_floor.sh runs the exports)
"""
import json
import os
import sys
import time

import numpy as np
import scipy
import scipy.io as sio
import scipy.sparse as sp
import scipy.sparse.linalg as sla

TOLERANCES = (1e-2, 1e-4, 1e-6)
MAX_ITERATIONS = 600


def gmres_counts(K, lu, b):
    """Iterations of full GMRES on K (K lu^-1) y = b until the residual first falls below each tolerance."""
    KM = sla.LinearOperator(K.shape, matvec=lambda v: K @ lu.solve(v), dtype=K.dtype)
    history = []
    kw = {"rtol" if tuple(map(int, scipy.__version__.split(".")[:2])) >= (1, 12) else "tol": TOLERANCES[-1]}
    y, _ = sla.gmres(KM, b, atol=0.0, restart=MAX_ITERATIONS, maxiter=1, callback=history.append,
                     callback_type="pr_norm", **kw)
    x = lu.solve(y)
    true = float(np.linalg.norm(b - K @ x) / np.linalg.norm(b))
    counts = [next((i + 1 for i, r in enumerate(history) if r <= t), None) for t in TOLERANCES]
    return counts, true


class BorderedLU:
    """Exact solves with Hbar = [[K, C], [R, E]], K = [[Abar, w I], [-w I, Abar]] (H's fluid-structure part with
    Abar for A; as a complex matrix Abar - i w I on x1 + i x2), the border (C, R, E: Ubar, omega) by its 2 x 2
    Schur complement, as in the solver's bordered systems."""

    def __init__(self, H, Abar, n):
        self.n, w = n, H[0, n]
        self.lu = sla.splu((Abar - 1j * w * sp.identity(n)).tocsc())
        self.C = H[:2 * n, 2 * n:].toarray()
        self.R = H[2 * n:, :2 * n]
        self.W = np.column_stack([self.k_solve(c) for c in self.C.T])
        self.S = np.linalg.inv(H[2 * n:, 2 * n:].toarray() - self.R @ self.W)

    def k_solve(self, f):
        z = self.lu.solve(f[:self.n] + 1j * f[self.n:])
        return np.concatenate([z.real, z.imag])

    def solve(self, v):
        u = self.k_solve(v[:2 * self.n])
        y = self.S @ (v[2 * self.n:] - self.R @ u)
        return np.concatenate([u - self.W @ y, y])


def study(folder):
    s = json.load(open(folder + "/summary.json"))
    A = sio.mmread(folder + "/A.mtx").tocsr()
    Abar = sio.mmread(folder + "/Abar.mtx").tocsr()
    H = sio.mmread(folder + "/hopf_system.mtx").tocsr()
    rhs = np.asarray(sio.mmread(folder + "/hopf_rhs.mtx")).ravel()
    n, N = A.shape[0], H.shape[0]
    if s.get("ordering_hopf", "").split(",")[0] != "P1 (ordering_A)" or N != 2 * n + 2:
        sys.exit(f"floor.py: {folder}: the Hopf system is not ordered P1, P2, Ubar, omega ({N} unknowns, A {n})")
    for r in (0, n):  # the fluid-structure blocks of H are A itself
        if sla.norm(H[r:r + n, r:r + n] - A) > 1e-12 * sla.norm(A):
            sys.exit(f"floor.py: {folder}: H's diagonal block at {r} is not A")
    row = {"level": s["level"], "mach": s["mach"], "cells": (n - 4) // 4, "ubar": s["ubar"], "omega": s["omega"],
           "abar_vs_a": float(sla.norm(A - Abar) / sla.norm(A))}
    t = time.time()
    exact = BorderedLU(H, Abar, n)
    row["hopf"], row["hopf_true_residual"] = gmres_counts(H, exact, rhs)
    row["hopf_ones"], _ = gmres_counts(H, exact, H @ np.ones(N))
    row["solver_preconditioner"] = s.get("preconditioner", {}).get("kind", "")
    row["solver_gmres_full"] = [r["iterations"] for r in s.get("gmres_full", [])]
    b = np.random.default_rng(1).standard_normal(n)
    row["steady"], row["steady_true_residual"] = gmres_counts(A, sla.splu(Abar.tocsc()), b)
    row["seconds"] = round(time.time() - t, 1)
    return row


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rows = []
    print(f"{'level':7} {'mach':>5} {'cells':>7}  {'Hopf its to 1e-2/1e-4/1e-6':>26}  {'steady its':>14}  |A-Abar|/|A|"
          f"  {'b = H 1: floor':>16}  {'solver':>14}")
    for folder in sys.argv[2:]:
        r = study(folder)
        rows.append(r)
        fmt = lambda c: " / ".join("-" if k is None else str(k) for k in c)
        print(f"{r['level']:7} {r['mach']:5} {r['cells']:7}  {fmt(r['hopf']):>26}  {fmt(r['steady']):>14}  {r['abar_vs_a']:12.3f}"
              f"  {fmt(r['hopf_ones']):>16}  {fmt(r['solver_gmres_full']):>14}", flush=True)
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "")
    json.dump({"benchmark": "floor", "machine": {"nproc": os.cpu_count(), "cpu_model": cpu}, "what": "full GMRES preconditioned by the exact inverse of the modified-order "
               "(Abar) systems", "tolerances": TOLERANCES, "rows": rows}, open(sys.argv[1], "w"), indent=1)
    print("wrote", sys.argv[1])


if __name__ == "__main__":
    main()
