#!/usr/bin/env bash
# hopf trace where the flutter mode changes character along the boundary: coarse grid, heavy case, M 0.825
# to 0.83 (2 ranks), where the sweep jumps from the plunge-like mode (Ubar 4.73 at M 0.825) to a pitch-like
# one (4.48 at 0.83). The trace passes continuously over a peak of the boundary about 2e-4 wide in Mach
# (Ubar above 6 near M 0.8271) while |h| / |alpha| falls from above 2 to below 0.3: every point converged,
# no jump of the mode shape between neighbours (a natural step onto the other mode, or past the peak, is
# refused by the mode comparison), and the end point equals an independent `hopf point` at M 0.83 started
# on the pitch-like mode. Twice: with the arclength in the (Mach, Ubar) plane (the default) and with omega
# in it (trace.omega_scale = 1: the corrector on a plane through (Mach, Ubar, omega)).
set -u
hopf=$1; root=$2; mpiexec=${MPIEXEC:-mpiexec}
source "$(dirname "$0")/harness.sh"
case_with() {  # case_with UBAR OMEGA [TRACE KEYS]: the heavy case started at Ubar, omega
  sed -e "s/^ubar_start = .*/ubar_start = $1/" -e "s/^omega_start = .*/omega_start = $2/" "$root/cases/naca0012_heavy.toml"
  printf '\n[trace]\nstep = 0.001\n%b' "${3:-}"
}
case_with 4.7 0.197 >"$work/heavy.toml"
case_with 4.7 0.197 'omega_scale = 1.0\n' >"$work/heavy_w.toml"
case_with 4.48 0.40 >"$work/pitch.toml"
grep -q "^ubar_start = 4.7" "$work/heavy.toml" && grep -q "^omega_start = 0.40" "$work/pitch.toml" && grep -q "^omega_scale = 1.0$" "$work/heavy_w.toml" \
  && ok || bad "the case files were not written"

# trace_check CASE DIR: the trace over the peak, its points converged and on one mode throughout
trace_check() {
  "$mpiexec" -n 2 "$hopf" trace "$1" --level coarse --from 0.825 --to 0.83 --out "$2" >"$2.log" 2>&1 \
    || { bad "trace failed"; tail -5 "$2.log"; }
  grep -q '"reached_end": true' "$2/summary.json" && ok || { bad "the trace did not reach M 0.83"; grep "^hopf trace" "$2.log"; }
  # the points: converged; the largest Ubar (the peak); the mode mix at the start and the end; the modal
  # assurance criterion of the structural eigenvector (h, i omega h, alpha, i omega alpha; alpha = 1) between
  # neighbours, its smallest value
  awk -F, 'function mac(r1, p1, w1, r2, p2, w2,   a1, b1, a2, b2, re, im, n1, n2) {
             a1 = r1 * cos(p1); b1 = r1 * sin(p1); a2 = r2 * cos(p2); b2 = r2 * sin(p2)
             # x = (h1, i w1 h1, 1, i w1), y likewise: x^H y = conj(h1) h2 (1 + w1 w2) + (1 + w1 w2)
             re = (a1 * a2 + b1 * b2 + 1) * (1 + w1 * w2); im = (a1 * b2 - b1 * a2) * (1 + w1 * w2)
             n1 = (r1 * r1 + 1) * (1 + w1 * w1); n2 = (r2 * r2 + 1) * (1 + w2 * w2)
             return (re * re + im * im) / (n1 * n2) }
           NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; least = 1; next }
           { if ($c["converged"] != 1) bad = 1
             r = $c["plunge_pitch_ratio"]; p = $c["plunge_phase_deg"] * 3.14159265358979 / 180; w = $c["omega"]
             if (NR == 2) first = r; else { m = mac(rp, pp, wp, r, p, w); if (m < least) least = m }
             if ($c["ubar"] > top) top = $c["ubar"]
             rp = r; pp = p; wp = w; last = r; n++ }
           END { printf "  %d points, largest Ubar %.4f, |h|/|alpha| %.3f -> %.3f, smallest MAC between neighbours %.4f\n", n, top, first, last, least
                 exit bad || n < 10 || top < 6 || first < 2 || last > 0.3 || least < 0.9 }' "$2/boundary.csv" && ok \
    || bad "the trace did not pass over the peak continuously from the plunge-like to the pitch-like mode"
}
trace_check "$work/heavy.toml" "$work/t"
# omega in the arclength (the corrector on a plane through (Mach, Ubar, omega)): the same passage, the same end
trace_check "$work/heavy_w.toml" "$work/tw"

# the end point against a Hopf point solved on its own at M 0.83 from the pitch-like mode
"$mpiexec" -n 2 "$hopf" point "$work/pitch.toml" --level coarse --mach 0.83 --out "$work/p" >"$work/p.log" 2>&1 || bad "point failed"
pt=$(sed -n 's/.*"ubar": *\([-0-9.eE+]*\).*/\1/p' "$work/p/summary.json" | head -1)
for d in t tw; do
  end=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { u = $c["ubar"] } END { printf "%.15g", u }' "$work/$d/boundary.csv")
  echo "  M 0.83: trace ($d) end Ubar $end, hopf point $pt"
  awk -v a="$end" -v b="$pt" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(b > 0 && d < 1e-8) }' && ok \
    || bad "the trace's ($d) end differs from the Hopf point at M 0.83"
done
finish
