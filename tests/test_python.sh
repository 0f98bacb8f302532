#!/usr/bin/env bash
# The Python module: hopf.point gives the command line's Ubar to 1e-12 relative (coarse grid, M = 0.5), in
# one process and under mpirun on 2 ranks (the same dict on both); errors arrive as hopf.Error naming the
# key; the other functions return their arrays; hopf.vg's crossing is the Hopf point (vcoarse, 1e-4); at 1 deg
# incidence hopf.point gives the command line's general Hopf point (1e-12), hopf.static its equilibrium and margin, and
# hopf.vg (each Ubar about its own equilibrium) its crossing (1e-5).
set -u
hopf=$1; root=$2; python=$3; module=$4; mpiexec=${MPIEXEC:-mpiexec}
source "$(dirname "$0")/harness.sh"
export PYTHONPATH=$module
case=$root/cases/naca0012_light.toml
"$hopf" point "$case" --level coarse --mach 0.5 --out "$work/cli" >"$work/log" 2>&1 || bad "hopf point failed"
cli=$("$python" -c "import json; print(repr(json.load(open('$work/cli/summary.json'))['ubar']))")
compare() {  # NAME UBAR
  "$python" -c "import sys; a, b = float('$cli'), float('$2'); sys.exit(0 if abs(a - b) <= 1e-12 * abs(a) else 1)" \
    && ok || bad "$1: Ubar $2, the command line's $cli"
}
one=$("$python" -c "import hopf; print(repr(hopf.point('$case', level='coarse', mach=0.5)['ubar']))" 2>>"$work/log" | tail -1)
compare "one process" "$one"
# each rank writes its own file: the two ranks' stdout can interleave within a line under mpirun
"$mpiexec" -n 2 "$python" -c "import hopf; p = hopf.point('$case', level='coarse', mach=0.5); open('$work/np2.%d' % hopf.rank(), 'w').write('%d %r %s\\n' % (hopf.rank(), p['ubar'], p['converged']))" \
  >>"$work/log" 2>&1 || bad "under mpirun -n 2: failed"
cat "$work/np2.0" "$work/np2.1" >"$work/np2" 2>/dev/null
[ "$(grep -c ' True$' "$work/np2")" -eq 2 ] && ok || { bad "under mpirun -n 2: not two converged answers"; cat "$work/np2"; }
for r in 0 1; do compare "rank $r of 2" "$(awk -v r=$r '$1 == r { print $2 }' "$work/np2")"; done
"$hopf" point "$case" --level vcoarse --alpha 1 --out "$work/cli1" >"$work/log1" 2>&1 || bad "hopf point --alpha 1 failed"
"$python" - >"$work/inc" 2>&1 <<PY && ok || { bad "point, static, spectrum at incidence"; cat "$work/inc"; }
import hopf, json
cli = json.load(open("$work/cli1/summary.json"))
p = hopf.point("$case", level="vcoarse", alpha=1.0)
assert p["converged"] and p["system"] == "general" and cli["system"] == "general", (p["system"], cli["system"])
assert abs(p["ubar"] / cli["ubar"] - 1) < 1e-12 and abs(p["omega"] / cli["omega"] - 1) < 1e-12, (p["ubar"], cli["ubar"])
assert abs(p["equilibrium_alpha_deg"] - cli["equilibrium_alpha_deg"]) < 1e-9, (p["equilibrium_alpha_deg"], cli["equilibrium_alpha_deg"])
s = hopf.static("$case", ubar=p["ubar"], level="vcoarse", alpha=1.0)
assert s["converged"] and not s["symmetric"] and s["structure_residual"] < 1e-12, s["structure_residual"]
assert abs(s["alpha_deg"] - p["equilibrium_alpha_deg"]) < 1e-8 and s["incidence_deg"] > 1.0, (s["alpha_deg"], p["equilibrium_alpha_deg"])
z = hopf.static("$case", ubar=p["ubar"], level="vcoarse")
assert z["symmetric"] and abs(z["alpha_deg"]) < 1e-12 and abs(z["h"]) < 1e-12, (z["alpha_deg"], z["h"])
e = hopf.spectrum("$case", ubar=0.98 * p["ubar"], level="vcoarse", alpha=1.0, count=2, shift=p["omega"])
assert e["system"] == "general" and e["eigenvalues"][0].real < 0, e["eigenvalues"]
assert p["equilibrium_static_margin"] > 0 and abs(s["static_margin"] - p["equilibrium_static_margin"]) < 1e-6, (s["static_margin"], p["equilibrium_static_margin"])
v = hopf.vg("$case", ubar=[0.97 * p["ubar"], 0.99 * p["ubar"], 1.01 * p["ubar"], 1.03 * p["ubar"]], level="vcoarse", alpha=1.0)
x = [c for c in v["crossings"] if c["kind"] == "hopf" and c["destabilising"]]
assert v["system"] == "general" and len(v["static_margin"]) == 4 and abs(x[0]["ubar"] / p["ubar"] - 1) < 1e-5, (x, p["ubar"])
print("incidence ok")
PY
"$python" - >"$work/api" 2>&1 <<PY && ok || { bad "errors, spectrum, steady, mesh"; cat "$work/api"; }
import hopf, numpy as np
try:
    hopf.point("$case", level="vcoarse", mach=float("nan"))
    raise SystemExit("mach nan accepted")
except hopf.Error as e:
    assert "flow.mach = nan" in str(e), e
try:
    hopf.spectrum("$case", ubar=-1.0, level="vcoarse")
    raise SystemExit("ubar -1 accepted")
except hopf.Error as e:
    assert "ubar" in str(e), e
s = hopf.spectrum("$case", ubar=1.0, level="vcoarse", count=4)
assert s["eigenvalues"].dtype == np.complex128 and s["eigenvalues"].shape == (4,), s
assert s["eigenvalues"][0].real < 0, "the least stable mode at Ubar 1.0 (below flutter) must decay"
st = hopf.steady("$case", level="vcoarse")
assert st["converged"] and st["state"].shape == (st["cells"], 4) and abs(st["CL"]) < 1e-8, st["CL"]
m = hopf.mesh("$case", level="vcoarse")
assert sum((b["x"].shape[0] - 1) * (b["x"].shape[1] - 1) for b in m["blocks"]) == m["cells"]
p = hopf.point("$case", level="vcoarse")
q = hopf.point("$case", level="vcoarse", lyapunov=True)
open("$work/seq.toml", "w").write(open("$case").read().replace("[hopf]", "[hopf]\nsequenced = true", 1))
sq = hopf.point("$work/seq.toml", level="coarse")
pc = hopf.point("$case", level="coarse")
assert sq["converged"] and abs(sq["ubar"] / pc["ubar"] - 1) < 1e-10, (sq["ubar"], pc["ubar"])
assert sq["sequenced"] and not pc["sequenced"], (sq["sequenced"], pc["sequenced"])  # coarse: auto keeps the usual start
assert q["ubar"] == p["ubar"] and "lyapunov_l1" not in p, q
assert q["criticality"] in ("supercritical", "subcritical", "undetermined") and np.isfinite(q["lyapunov_l1"]), q
v = hopf.vg("$case", ubar=list(np.linspace(0.9, 1.1, 12) * p["ubar"]), level="vcoarse")
assert v["eigenvalues"].shape == (2, 12) and v["damping"].shape == (2, 12), v["eigenvalues"].shape
on = [c for c in v["crossings"] if c["destabilising"]]
assert len(on) == 1 and abs(on[0]["ubar"] / p["ubar"] - 1) < 1e-4, (on, p["ubar"])
try:
    hopf.vg("$case", ubar="1:2", level="vcoarse")
    raise SystemExit("ubar '1:2' accepted")
except hopf.Error as e:
    assert "LO:HI:N" in str(e), e
t = hopf.trace("$case", 0.5, 0.6, level="vcoarse")  # arclength continuation: its station equals the sweep there
sw = hopf.sweep("$case", level="vcoarse", mach=[0.5, 0.55])
assert t["reached_end"] and list(t["mach"][t["station"]]) == [0.55] and t["mach"][-1] == 0.6, t
assert abs(t["ubar"][t["station"]][0] / sw["ubar"][1] - 1) < 1e-8, (t["ubar"], sw["ubar"])
assert np.all(np.diff(t["arclength"]) > 0) and t["folds"] == [], t["arclength"]
lv = hopf.sweep_levels("$case", ["vcoarse", "coarse"], mach=[0.5, 0.55])  # the --levels band: the vcoarse level is the sweep
assert lv["ubar"].shape == (2, 2) and np.allclose(lv["ubar"][:, 0], sw["ubar"], rtol=1e-9), (lv["ubar"], sw["ubar"])
f1, f2 = lv["ubar"][:, 1], lv["ubar"][:, 0]
assert np.allclose(lv["ubar_extrapolated"], f1 + (f1 - f2) / 3, rtol=1e-12) and np.allclose(lv["gci"], abs(f1 - f2), rtol=1e-12)
assert lv["convergence"] == ["two levels"] * 2, lv["convergence"]
try:
    hopf.sweep_levels("$case", ["vcoarse", "medium"])
    raise SystemExit("levels vcoarse, medium accepted")
except hopf.Error as e:
    assert "the next finer one" in str(e), e
print("api ok")
PY
finish
