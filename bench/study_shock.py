#!/usr/bin/env python3
"""The steady shock against Mach in small steps (issue 47's first measurement): per Mach number the exact
steady derivatives dCL/dalpha and dCM/dalpha (about the elastic axis, through hopf.static at rest),
CD, and on the upper surface the shock's position in cells and in chords, its width in cells and Van
Albada's limiter factor s at the wall row's faces around it.

    PYTHONPATH=build/python python3 bench/study_shock.py CASE LEVEL M0:M1:DM OUT.csv [key=value ...]

key=value pairs are written into a copy of CASE's [solver] table (e.g. limiter_k=2), to compare schemes.
The wall row is the airfoil block's first row of cells (block 1 of the C-grid, cells stored i fastest);
the shock is the last place on the upper surface where the wall cells' Mach number falls through 1,
its position the fractional cell index there (linear in the Mach number between the two cells). Width:
the cells over which the pressure rises from 10% to 90% of the rise between the shock's last
supersonic peak (of the Mach number, within 6 cells upstream) and the pressure's first maximum
downstream (within 12 cells).
"""
import csv, math, os, sys, tempfile

import numpy as np

import hopf

GAMMA = 1.4


def case_with(case, extra):
    if not extra:
        return case
    text = open(case).read()
    lines, out, in_solver, done = text.splitlines(), [], False, False
    for ln in lines:
        s = ln.strip()
        if s.startswith("["):
            if in_solver and not done:
                out += extra
                done = True
            in_solver = s.startswith("[solver]")
        if in_solver and any(s.startswith(e.split("=")[0].strip() + " ") or s.startswith(e.split("=")[0].strip() + "=")
                             for e in extra):
            continue
        out.append(ln)
    if not done:
        if not in_solver:
            out.append("[solver]")
        out += extra
    fd, path = tempfile.mkstemp(suffix=".toml", dir=os.path.dirname(os.path.abspath(case)))
    os.write(fd, ("\n".join(out) + "\n").encode())
    os.close(fd)
    return path


def prim(w):
    rho = w[:, 0]
    u, v = w[:, 1] / rho, w[:, 2] / rho
    p = (GAMMA - 1) * (w[:, 3] - 0.5 * rho * (u * u + v * v))
    return rho, u, v, p


def main():
    if len(sys.argv) < 5:
        raise SystemExit(__doc__)
    case, level, span, out = sys.argv[1:5]
    overrides = dict(a.split("=", 1) for a in sys.argv[5:])
    extra = [f"{k} = {v}" for k, v in overrides.items()]
    lk = float(overrides.get("limiter_k", 5.0))  # the case's limiter constant unless overridden (5: the shipped case)
    path = case_with(case, extra)
    try:
        m0, m1, dm = (float(x) for x in span.split(":"))
        machs = [round(m0 + k * dm, 10) for k in range(int(round((m1 - m0) / dm)) + 1)]
        mesh = hopf.mesh(path, level=level)
        b0, b1 = mesh["blocks"][0], mesh["blocks"][1]
        off = (b0["x"].shape[0] - 1) * (b0["x"].shape[1] - 1)
        ni = b1["x"].shape[1] - 1
        xc = 0.5 * (b1["x"][0, :-1] + b1["x"][0, 1:])
        yc = 0.5 * (b1["y"][0, :-1] + b1["y"][0, 1:])
        upper = [i for i in range(ni) if yc[i] > 0]
        upper.sort(key=lambda i: xc[i])  # leading edge to trailing edge
        rows = []
        for M in machs:
            s = hopf.static(path, ubar=1.0, level=level, mach=M)
            w = s["state"][off:off + ni]
            rho, u, v, p = prim(w)
            mach_local = np.sqrt(u * u + v * v) / np.sqrt(GAMMA * p / rho)
            Mu = mach_local[upper]
            pu = p[upper]
            k = max((i for i in range(len(upper) - 1) if Mu[i] >= 1 > Mu[i + 1]), default=-1)
            row = dict(mach=M, dcl_dalpha=s["dcl_dalpha"], dcm_dalpha=s["dcm_dalpha"], cd=s["CD"])
            if k >= 0:
                f = (Mu[k] - 1) / (Mu[k] - Mu[k + 1])
                row["shock_cell"] = k + f
                row["shock_x"] = xc[upper[k]] + f * (xc[upper[k + 1]] - xc[upper[k]])
                lo = max(range(max(0, k - 6), k + 1), key=lambda i: Mu[i])
                hi = next((i for i in range(k + 1, min(len(upper) - 1, k + 13)) if pu[i + 1] <= pu[i]), min(len(upper) - 1, k + 12))
                p10, p90 = pu[lo] + 0.1 * (pu[hi] - pu[lo]), pu[lo] + 0.9 * (pu[hi] - pu[lo])
                def cross(level_p):
                    for i in range(lo, hi):
                        if pu[i] <= level_p < pu[i + 1]:
                            return i + (level_p - pu[i]) / (pu[i + 1] - pu[i])
                    return float("nan")
                row["shock_width_cells"] = cross(p90) - cross(p10)
                row["peak_mach"] = Mu[lo]
                # Van Albada's s on the pressure at the wall row's faces k-2 .. k+2 (face i between cells i and i+1)
                for d in range(-2, 3):
                    i = k + d
                    if 1 <= i < len(upper) - 2:
                        dm_, dp_ = pu[i] - pu[i - 1], pu[i + 1] - pu[i]
                        S = math.hypot(xc[upper[i + 1]] - xc[upper[i]], yc[upper[i + 1]] - yc[upper[i]])
                        eps = (lk * S) ** 3 * (1 / (GAMMA * M * M)) ** 2 if lk > 0 else 1e-6
                        row[f"s_p_face{d:+d}"] = (2 * dm_ * dp_ + eps) / (dm_ * dm_ + dp_ * dp_ + eps)
            rows.append(row)
            if hopf.rank() == 0:
                print(" ".join(f"{k_}={v_:.6g}" for k_, v_ in row.items()), flush=True)
        if hopf.rank() == 0:
            keys = []
            for r in rows:
                keys += [k_ for k_ in r if k_ not in keys]
            with open(out, "w", newline="") as fh:
                wr = csv.DictWriter(fh, keys)
                wr.writeheader()
                wr.writerows(rows)
    finally:
        if path != case:
            os.unlink(path)


if __name__ == "__main__":
    main()
