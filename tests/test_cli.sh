#!/usr/bin/env bash
# The hopf command line: good input writes results; each kind of bad input gives exactly one line on
# stderr naming the problem, a non-zero exit, and leaves earlier results untouched.
set -u
hopf=$1; root=$2
source "$(dirname "$0")/harness.sh"

# expect_error NAME PATTERN COMMAND...: non-zero exit, one stderr line matching PATTERN
expect_error() {
  local name=$1 pattern=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"; local rc=$?
  local lines; lines=$(grep -c . "$work/err")
  if [ $rc -eq 0 ]; then bad "$name: exit 0"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines stderr lines:"; cat "$work/err"; return; fi
  if ! grep -q -- "$pattern" "$work/err"; then bad "$name: stderr lacks '$pattern':"; cat "$work/err"; return; fi
  ok
}

# A good mesh run first: its files must survive every bad run below.
"$hopf" mesh "$root/cases/naca0012_light.toml" --level coarse --out "$work/res" >"$work/log" 2>&1 \
  || { bad "mesh run failed"; cat "$work/log"; }
for f in grid.xyz summary.json; do [ -s "$work/res/$f" ] || bad "mesh did not write $f"; done
grep -q '"cells": 1024' "$work/res/summary.json" && ok || bad "coarse grid cells != 1024"
grep -q '"level": "coarse"' "$work/res/summary.json" && ok || bad "summary lacks level"
sum_before=$(cd "$work/res" && sha256sum grid.xyz summary.json)

printf '[flow\nmach = 0.5\n' >"$work/malformed.toml"
printf '[flow]\nmach = 0.5\nspeed = 3\n[structure]\nmu_s = 10\n' >"$work/unknown.toml"
printf '[flow]\nmach = "x"\n[structure]\nmu_s = 10\n' >"$work/type.toml"
printf '[flow]\nmach = 0.5\n' >"$work/nomu.toml"
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[mesh]\nplot3d = "missing.xyz"\n' >"$work/noplot3d.toml"
head -c 2000 "$work/res/grid.xyz" >"$work/trunc.xyz"
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[mesh]\nplot3d = "trunc.xyz"\nlevel = "fine"\n' >"$work/trunc.toml"

expect_error "malformed TOML" "malformed TOML" "$hopf" mesh "$work/malformed.toml" --out "$work/res"
expect_error "unknown key" "flow.speed: unknown key" "$hopf" mesh "$work/unknown.toml" --out "$work/res"
expect_error "wrong type" "flow.mach: expected a number" "$hopf" mesh "$work/type.toml" --out "$work/res"
expect_error "missing key" "structure.mu_s: required key is missing" "$hopf" mesh "$work/nomu.toml" --out "$work/res"
expect_error "missing file" "no such file" "$hopf" mesh "$work/nothere.toml" --out "$work/res"
expect_error "unknown level" "unknown grid level 'ultra'" "$hopf" mesh "$root/cases/naca0012_light.toml" --level ultra --out "$work/res"
expect_error "missing Plot3D" "cannot open" "$hopf" mesh "$work/noplot3d.toml" --out "$work/res"
expect_error "truncated Plot3D" "truncated" "$hopf" mesh "$work/trunc.toml" --out "$work/res"
expect_error "unknown option" "" "$hopf" mesh "$root/cases/naca0012_light.toml" --colour red
expect_error "results already there" "output folder '$work/res' already holds results (summary.json)" \
  "$hopf" mesh "$root/cases/naca0012_light.toml" --level coarse --out "$work/res"
expect_error "march without Ubar" "--ubar must be given" "$hopf" march "$root/cases/naca0012_light.toml" --out "$work/res"
expect_error "march bad bracket" "--bracket '2,1'" "$hopf" march "$root/cases/naca0012_light.toml" --bracket 2,1 --out "$work/res"
expect_error "march bad dt" "march.dt = -1" "$hopf" march "$root/cases/naca0012_light.toml" --ubar 1.6 --dt -1 --out "$work/res"
sum_after=$(cd "$work/res" && sha256sum grid.xyz summary.json)
[ "$sum_before" = "$sum_after" ] && ok || bad "earlier results changed"

# hopf steady on the very coarse grid: converges and writes every result file
"$hopf" steady "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.8 --alpha 1.25 --out "$work/st" >"$work/log" 2>&1 \
  || { bad "steady run failed"; tail -5 "$work/log"; }
for f in summary.json convergence.csv cp.csv solution.h5 solution.xdmf; do [ -s "$work/st/$f" ] || bad "steady did not write $f"; done
command -v gnuplot >/dev/null && { [ -s "$work/st/cp.png" ] && ok || bad "steady did not draw cp.png"; }
for key in mach alpha level cells ranks CL CD CM residual_initial residual_final residual_drop_orders \
           nonlinear_iterations linear_iterations wall_s; do
  grep -q "\"$key\":" "$work/st/summary.json" && ok || bad "steady summary lacks $key"
done
grep -q '"converged": true' "$work/st/summary.json" && ok || bad "steady did not converge"
grep -q "step .* CFL .* |R|" "$work/log" && ok || bad "steady printed no progress lines"
[ "$(wc -l <"$work/st/cp.csv")" -eq 25 ] && ok || bad "cp.csv should hold 24 wall faces"

# hopf point, spectrum and export on the very coarse grid, light case, M = 0.5
"$hopf" point "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.5 --out "$work/pt" >"$work/log" 2>&1 \
  || { bad "point run failed"; tail -5 "$work/log"; }
for f in summary.json newton.csv mode.h5 mode.xdmf; do [ -s "$work/pt/$f" ] || bad "point did not write $f"; done
for key in mach level ranks ubar omega converged newton_iterations residual_initial residual_final \
           linear_iterations_total steady_wall_s hopf_wall_s wall_s; do
  grep -q "\"$key\":" "$work/pt/summary.json" && ok || bad "point summary lacks $key"
done
grep -q '"converged": true' "$work/pt/summary.json" && ok || bad "point did not converge"
grep -q "newton .* |R_A| .* Ubar .* omega" "$work/log" && ok || bad "point printed no Newton progress lines"
ubar=$(sed -n 's/.*"ubar": \([0-9.e+-]*\).*/\1/p' "$work/pt/summary.json")
"$hopf" spectrum "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.5 --ubar "$ubar" --count 4 --out "$work/sp" \
  >"$work/log" 2>&1 || { bad "spectrum run failed"; tail -5 "$work/log"; }
grep -q '"eigenvalues"' "$work/sp/summary.json" && ok || bad "spectrum summary lacks eigenvalues"
# the leading eigenvalue sits on the imaginary axis at the Hopf point
lead=$(grep -A2 '"eigenvalues"' "$work/sp/summary.json" | tail -1 | tr -d ' [,')
awk -v x="$lead" 'BEGIN { exit !(x < 1e-6 && x > -1e-6) }' && ok || bad "leading eigenvalue real part $lead is not ~0 at Ubar*"
# hopf march: one response, then the bisection; the time-marching flutter speed is the Hopf point's
"$hopf" march "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.5 --ubar "$ubar" --cycles 3 --out "$work/mr" \
  >"$work/log" 2>&1 || { bad "march run failed"; tail -5 "$work/log"; }
for f in summary.json history.csv response.png; do [ -s "$work/mr/$f" ] || bad "march did not write $f"; done
for key in mach ubar dt steps_per_cycle cycles growth_rate frequency wall_s; do
  grep -q "\"$key\":" "$work/mr/summary.json" && ok || bad "march summary lacks $key"
done
head -1 "$work/mr/history.csv" | grep -q "^t,h,alpha,CL,CM" && ok || bad "history.csv header"
grep -q "step .* t .* alpha .* inner" "$work/log" && ok || bad "march printed no progress lines"
lo=$(awk -v u="$ubar" 'BEGIN { print 0.95 * u }'); hi=$(awk -v u="$ubar" 'BEGIN { print 1.05 * u }')
"$hopf" march "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.5 --bracket "$lo,$hi" --cycles 3 --out "$work/mb" \
  >"$work/log" 2>&1 || { bad "march --bracket failed"; tail -5 "$work/log"; }
uf=$(sed -n 's/.*"ubar_flutter": \([0-9.e+-]*\).*/\1/p' "$work/mb/summary.json")
awk -v a="$uf" -v b="$ubar" 'BEGIN { exit !(a > 0.995 * b && a < 1.005 * b) }' && ok \
  || bad "time-marching flutter speed $uf is not the Hopf point $ubar within 0.5%"
grep -q '"runs": ' "$work/mb/summary.json" && ok || bad "bracket summary lacks runs"
"$hopf" export "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.5 --out "$work/ex" >"$work/log" 2>&1 \
  || { bad "export run failed"; tail -5 "$work/log"; }
for f in A.mtx Abar.mtx hopf_system.mtx hopf_rhs.mtx summary.json; do [ -s "$work/ex/$f" ] || bad "export did not write $f"; done
head -1 "$work/ex/A.mtx" | grep -q "MatrixMarket matrix coordinate real general" && ok || bad "A.mtx header"
sed -n 3p "$work/ex/A.mtx" | grep -q "^1028 1028 " && ok || bad "A.mtx size (256 cells x 4 + 4)"
# at the converged point the right-hand side -R_A vanishes
awk 'NR > 3 { if ($1 > m) m = $1; if (-$1 > m) m = -$1 } END { exit !(m < 1e-8) }' "$work/ex/hopf_rhs.mtx" && ok \
  || bad "hopf_rhs.mtx is not ~0 at the converged point"
# export reports the case's preconditioner: the multilevel cycle's full GMRES iterations to 1e-6 on the same
# system fewer than BILU(0)'s (very coarse: 22 against 31), both solves converged
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 1.6311\nomega_start = 0.75\npreconditioner = "multilevel"\n' >"$work/exml.toml"
"$hopf" export "$work/exml.toml" --level vcoarse --out "$work/exml" >"$work/log" 2>&1 || { bad "export (multilevel) failed"; tail -5 "$work/log"; }
grep -q '"kind": "multilevel cycle' "$work/exml/summary.json" && ok || bad "export summary does not name the multilevel cycle"
gm_its() { awk '/"gmres_full": \[/ { on = 1 } on && /"iterations"/ { gsub(/[^0-9]/, ""); v = $0 } on && /^  \]/ { print v; exit }' "$1"; }
gml=$(gm_its "$work/exml/summary.json"); gbl=$(gm_its "$work/ex/summary.json")
[ -n "$gml" ] && [ -n "$gbl" ] && [ "$gml" -lt "$gbl" ] && ok || bad "full GMRES to 1e-6: multilevel $gml, BILU(0) $gbl iterations"
[ "$(grep -c '"converged": true' "$work/exml/summary.json")" -ge 6 ] && ok || bad "export (multilevel): a solve did not converge"

# inverse power whose linear solves stop at hopf.max_linear_iterations (25: each of its three solves needs
# about 74 BILU(0) iterations here) is run again with four times the limit, and Newton starts from its
# eigenvalue as with the default limit (not from the shift): the same Hopf point
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 1.6311\nomega_start = 0.75\nmax_linear_iterations = 25\n' >"$work/lim.toml"
"$hopf" point "$work/lim.toml" --level vcoarse --out "$work/lim" >"$work/log" 2>&1 \
  && grep -q "did not converge within 25 Krylov iterations (75 in all); again with 100" "$work/log" \
  && ! grep -q "Newton starts from omega" "$work/log" && ok || { bad "inverse power: no retry with a larger Krylov limit"; grep "^inverse\|hopf point" "$work/log"; }
ul=$(sed -n 's/.*"ubar": \([0-9.e+-]*\).*/\1/p' "$work/lim/summary.json")
awk -v a="$ul" -v b="$ubar" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-9 * b) }' && ok \
  || bad "the retried inverse power's point Ubar $ul is not the point $ubar"

# Newton from poor starts (very coarse, M = 0.5): from Ubar 5.5, omega 0.35 the first run diverges and the
# retry with half the relaxation converges, to the second Hopf point of this grid (Ubar 28.54, omega 0.021,
# a plunge-like mode), the one a run from Ubar 4, omega 0.2 reaches directly; from Ubar 3, omega 0.1 Newton
# ends on a real eigenvalue (omega = 0, static divergence), which is refused with exit 1. (Starts found by
# a scan of Ubar 2.5-12 and omega 0.1-0.5 with the defaults of 2026-12-15; with kappa = 0 the high point
# was Ubar 32.42 and the starts 4 / 0.4 and 3 / 0.2.)
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 5.5\nomega_start = 0.35\n' >"$work/far.toml"
"$hopf" point "$work/far.toml" --level vcoarse --out "$work/far" >"$work/log" 2>&1 && grep -q "after a retry with relaxation 0.5" "$work/log" \
  && ok || { bad "poor start: no converged retry"; grep "hopf point" "$work/log"; }
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 4.0\nomega_start = 0.2\n' >"$work/near.toml"
"$hopf" point "$work/near.toml" --level vcoarse --out "$work/near" >"$work/log" 2>&1 && ! grep -q "after a retry" "$work/log" \
  && ok || { bad "the direct start did not converge without a retry"; grep "hopf point" "$work/log"; }
uf=$(sed -n 's/.*"ubar": \([0-9.e+-]*\).*/\1/p' "$work/far/summary.json")
un=$(sed -n 's/.*"ubar": \([0-9.e+-]*\).*/\1/p' "$work/near/summary.json")
awk -v a="$uf" -v b="$un" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-7 * b && b > 25 && b < 35) }' && ok \
  || bad "the retried Newton run ends at Ubar $uf, the direct one at $un"
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 3.0\nomega_start = 0.1\n' >"$work/div.toml"
"$hopf" point "$work/div.toml" --level vcoarse --out "$work/div" >"$work/log" 2>&1; rc=$?
[ $rc -eq 1 ] && grep -q "static divergence), not a Hopf point" "$work/log" && ok || { bad "omega -> 0 not refused (exit $rc)"; grep "hopf point" "$work/log"; }

# sweep.check_lowest: a sweep started on the second (high) Hopf point, Ubar 28.5, finds the pitch mode
# unstable below it and moves to the lowest crossing, the point of the default start; without the check
# the sweep stays on the high point
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 4.0\nomega_start = 0.2\n[sweep]\ncheck_lowest = true\n' >"$work/low.toml"
"$hopf" sweep "$work/low.toml" --level vcoarse --mach 0.5 --out "$work/low" >"$work/log" 2>&1 \
  && grep -q "not the lowest crossing; spectral restart" "$work/log" && ok || { bad "check_lowest did not flag the high point"; tail -5 "$work/log"; }
ul=$(awk -F, 'NR == 2 { print $2 }' "$work/low/boundary.csv")
awk -v a="$ul" -v b="$ubar" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-8 * b) }' && ok \
  || bad "check_lowest ends at Ubar $ul, not the lowest crossing $ubar"
"$hopf" sweep "$work/near.toml" --level vcoarse --mach 0.5 --out "$work/high" >"$work/log" 2>&1
uh=$(awk -F, 'NR == 2 { print $2 }' "$work/high/boundary.csv")
awk -v a="$uh" 'BEGIN { exit !(a > 25) }' && ok || bad "without check_lowest the sweep should stay at the high point (Ubar $uh)"

# --help for every command
for c in mesh steady point sweep march spectrum export; do
  "$hopf" $c --help >"$work/help" 2>&1 && grep -q "CASE" "$work/help" && ok || bad "hopf $c --help"
done

# --overwrite replaces an earlier run's results
"$hopf" mesh "$root/cases/naca0012_light.toml" --level vcoarse --out "$work/ow" >/dev/null 2>&1 \
  && "$hopf" mesh "$root/cases/naca0012_light.toml" --level coarse --out "$work/ow" --overwrite >/dev/null 2>&1 \
  && grep -q '"cells": 1024' "$work/ow/summary.json" && ok || bad "--overwrite did not replace the results"

# Two ranks: same grid, a balanced split.
if [ -n "${MPIEXEC:-}" ]; then
  # the refusal is agreed by every rank: no rank is left waiting
  timeout 60 "$MPIEXEC" -n 2 "$hopf" steady "$root/cases/naca0012_light.toml" --level vcoarse --out "$work/res" \
    >"$work/log" 2>&1; rc=$?
  [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "already holds results" "$work/log" && ok \
    || { bad "2-rank refusal of an occupied folder: exit $rc"; tail -3 "$work/log"; }
  # a NaN injected into rank 1's residual from its 8th evaluation on: the whole job ends promptly, exit 1,
  # and the message names the rank, block and cell
  start=$(date +%s)
  HOPF_INJECT_NAN=1:8 timeout 120 "$MPIEXEC" -n 2 -x HOPF_INJECT_NAN "$hopf" steady "$root/cases/naca0012_light.toml" \
    --level coarse --mach 0.8 --out "$work/nan" >"$work/log" 2>&1; rc=$?
  took=$(( $(date +%s) - start ))
  [ $rc -eq 1 ] && ok || { bad "NaN injection: exit $rc (expected 1)"; tail -5 "$work/log"; }
  [ $took -lt 30 ] && ok || bad "NaN injection: the job took $took s to end"
  grep -q "rank 1, block [0-9]*, cell ([0-9]*, [0-9]*), mass residual: nan" "$work/log" && ok \
    || { bad "NaN injection: no message naming rank, block and cell"; grep "hopf steady" "$work/log"; }
  "$MPIEXEC" -n 2 "$hopf" mesh "$root/cases/naca0012_light.toml" --level medium --out "$work/np2" >"$work/log" 2>&1 \
    || { bad "mesh on 2 ranks failed"; cat "$work/log"; }
  grep -q '"ranks": 2' "$work/np2/summary.json" && grep -q '"cells": 4096' "$work/np2/summary.json" && ok \
    || bad "2-rank summary"
  imb=$(sed -n 's/.*"imbalance": \([0-9.e+-]*\).*/\1/p' "$work/np2/summary.json")
  awk -v x="$imb" 'BEGIN { exit !(x != "" && x <= 0.05) }' && ok || bad "2-rank imbalance '$imb' above 5%"
fi
# grid sequencing (hopf.sequenced): the coarse point started from the very coarse one is the same point
sed "s/^residual_drop = 8.0 .*/residual_drop = 8.0\nsequenced = true/" "$root/cases/naca0012_light.toml" >"$work/seq.toml"
"$hopf" point "$root/cases/naca0012_light.toml" --level coarse --out "$work/plain" >"$work/log" 2>&1 || bad "point failed"
"$hopf" point "$work/seq.toml" --level coarse --out "$work/seq" >"$work/log" 2>&1 || bad "sequenced point failed"
python3 -c "
import json, sys
a = json.load(open('$work/plain/summary.json')); b = json.load(open('$work/seq/summary.json'))
du, dw = abs(b['ubar'] / a['ubar'] - 1), abs(b['omega'] / a['omega'] - 1)
print('  sequenced start: Ubar %.12f vs %.12f (%.1e), omega %.1e; power %.2f s vs %.2f s' % (b['ubar'], a['ubar'], du, dw, b['power_wall_s'], a['power_wall_s']))
if not (b['sequenced'] and b['power_wall_s'] == 0 and du < 1e-10 and dw < 1e-10 and b['converged'] and b['sequence_warning'] == ''): sys.exit(1)
" && ok || bad "sequenced point differs from the inverse-power one (or warns of a jump)"
# a start beside the point (Ubar to 10 digits, omega within 6e-3: |R_A| 5e-5 after inverse power) converges: Newton's
# orders are counted from the larger of its start and omega |P|, not from a start near the floor
python3 -c "
import json
a = json.load(open('$work/plain/summary.json'))
t = open('$root/cases/naca0012_light.toml').read()
import re
t = re.sub(r'(?m)^ubar_start = .*$', 'ubar_start = %.10f' % a['ubar'], t)
t = re.sub(r'(?m)^omega_start = .*$', 'omega_start = %.4f' % (a['omega'] + 0.005), t)
open('$work/beside.toml', 'w').write(t)
"
"$hopf" point "$work/beside.toml" --level coarse --out "$work/beside" >"$work/log" 2>&1 || { bad "point started beside itself"; tail -3 "$work/log"; }
python3 -c "
import json, sys
a = json.load(open('$work/plain/summary.json')); b = json.load(open('$work/beside/summary.json'))
du = abs(b['ubar'] / a['ubar'] - 1)
print('  start beside the point: |R_A| %.1e -> %.1e in %d steps, Ubar %.1e' % (b['residual_initial'], b['residual_final'], b['newton_iterations'], du))
sys.exit(0 if b['converged'] and b['newton_iterations'] <= 5 and b['residual_initial'] < 1e-3 and du < 1e-10 else 1)
" && ok || bad "a point started beside itself did not converge (or to another point)"
# a point far from the coarser grid's is flagged: at M 0.9 the very coarse grid's (Ubar 2.176) is 30% below
"$hopf" point "$work/seq.toml" --level coarse --mach 0.9 --out "$work/seq9" >"$work/log9" 2>&1 || bad "sequenced point at M 0.9 failed"
grep -q "grid sequencing: warning: the point (Ubar 2.82.*) lies +29.*% from the coarser grid's (2.17" "$work/log9" &&
  grep -q '"sequence_warning": "the point (Ubar 2.82' "$work/seq9/summary.json" && ok || bad "no warning of the sequenced point's jump at M 0.9"
sed "s/^points_normal = 65 .*/points_normal = 25/" "$work/seq.toml" >"$work/seq25.toml"  # 3 cells at vcoarse: no halving
expect_error "sequenced without a coarser grid" "hopf.sequenced: no grid with half the cells" "$hopf" point "$work/seq25.toml" --level vcoarse --out "$work/seqbad"
[ ! -e "$work/seqbad" ] && ok || bad "a refused sequenced point created its output folder"
# a grid whose model cannot be built from the prolonged start (a failed steady or static solve there, injected by
# HOPF_FAIL_SEQUENCED_LEVEL) is left out: fine on 2 ranks (coarse, medium, fine), medium failing, then fine itself
# failing; each ends on the point of the normal sequenced run, fine's own grid solved afresh
for n in 0 2 3; do
  HOPF_FAIL_SEQUENCED_LEVEL=$n ${MPIEXEC:-mpirun} -n 2 -x HOPF_FAIL_SEQUENCED_LEVEL "$hopf" point "$work/seq.toml" --level fine \
    --out "$work/fail$n" >"$work/fail$n.log" 2>&1 || { bad "sequenced point with level $n failing"; tail -3 "$work/fail$n.log"; }
done
grep -q "grid sequencing: level 2: HOPF_FAIL_SEQUENCED_LEVEL: .*; the next level starts afresh" "$work/fail2.log" &&
  grep -q "grid sequencing: level 3: HOPF_FAIL_SEQUENCED_LEVEL: .*; again without the prolonged start" "$work/fail3.log" &&
  /usr/bin/env python3 -c "
import json, sys
a, b, c = (json.load(open('$work/fail%d/summary.json' % n)) for n in (0, 2, 3))
d2, d3 = abs(b['ubar'] / a['ubar'] - 1), abs(c['ubar'] / a['ubar'] - 1)
print('  a sequenced level left out: medium %.1e, fine %.1e; sequence %s' % (d2, d3, b['sequence_ubar']))
good = a['sequenced'] and not b['sequenced'] and not c['sequenced'] and b['converged'] and c['converged']
good = good and b['sequence_ubar'][1] is None and len(b['sequence_ubar']) == 3 and max(d2, d3) < 1e-10
sys.exit(0 if good else 1)
" && ok || bad "a sequenced level that fails to build is not left out (or the point differs)"

# Mean incidence: the static equilibrium (2 ranks) satisfies eq. (8) and is deflected nose-up and raised;
# the Hopf point takes the general system; the commands not written for it yet refuse before any work
${MPIEXEC:-mpirun} -n 2 "$hopf" static "$root/cases/naca0012_light.toml" --level vcoarse --alpha 1 --ubar 1.6 --out "$work/static" >"$work/log" 2>&1 \
  || { bad "static run failed"; tail -5 "$work/log"; }
[ -s "$work/static/static.csv" ] && [ -s "$work/static/solution.xdmf" ] && ok || bad "static did not write static.csv, solution.xdmf"
/usr/bin/env python3 -c "
import json, sys
s = json.load(open('$work/static/summary.json'))
print('  static: alpha %.6f deg, h %.6f, |R_s| %.1e, dC_m/dalpha %.4f, divergence Ubar %.4f' % (s['alpha_deg'], s['h'], s['structure_residual'], s['dcm_dalpha'], s['divergence_ubar']))
if not (s['converged'] and s['alpha_deg'] > 0.5 and s['h'] > 0.05 and s['structure_residual'] < 1e-12 and s['divergence_ubar'] > 1.6): sys.exit(1)
" && ok || bad "static summary"
"$hopf" point "$root/cases/naca0012_light.toml" --level vcoarse --alpha 1 --out "$work/pinc" >"$work/log" 2>&1 || { bad "point at incidence failed"; tail -5 "$work/log"; }
grep -q '"system": "general"' "$work/pinc/summary.json" && grep -q '"converged": true' "$work/pinc/summary.json" \
  && grep -q '"equilibrium_alpha_deg"' "$work/pinc/summary.json" && ok || bad "point at incidence: summary"
# The damping diagram about each Ubar's own static equilibrium crosses the axis at the Hopf point (an
# independent route at incidence: shift-invert Arnoldi along Ubar against Newton on the general system)
"$hopf" vg "$root/cases/naca0012_light.toml" --level vcoarse --alpha 1 --ubar 1.52:1.85:12 --out "$work/vginc" >"$work/log" 2>&1 \
  || { bad "vg at incidence failed"; tail -5 "$work/log"; }
/usr/bin/env python3 -c "
import json, sys
p, v = json.load(open('$work/pinc/summary.json')), json.load(open('$work/vginc/summary.json'))
x = [c for c in v['crossings'] if c['kind'] == 'hopf' and c['destabilising']]
print('  vg at 1 deg: crossing Ubar %.8f omega %.8f; Hopf point %.8f %.8f' % (x[0]['ubar'], x[0]['omega'], p['ubar'], p['omega']))
sys.exit(0 if v['system'] == 'general' and abs(x[0]['ubar'] / p['ubar'] - 1) < 2e-6 and abs(x[0]['omega'] / p['omega'] - 1) < 2e-6 else 1)
" && head -1 "$work/vginc/vg.csv" | grep -q ",equilibrium_alpha_deg,static_margin$" && ok || bad "vg at incidence: crossing is not the Hopf point"
# Past the undeflected section's divergence speed (about 2.0 here) Newton from rest lands on a statically
# unstable nose-down branch (alpha -5.1 deg, margin -0.21): the static solve continues from half the speed
# instead, to the nose-up equilibrium the section reaches from rest (alpha between its values at 2.0 and 2.4)
for u in 2.0 2.2 2.4; do
  "$hopf" static "$root/cases/naca0012_light.toml" --level vcoarse --mach 0.7 --alpha 1 --ubar $u --out "$work/st$u" >"$work/log" 2>&1 \
    || { bad "static at Ubar $u failed"; tail -5 "$work/log"; }
done
/usr/bin/env python3 -c "
import json, sys
a, b, c = (json.load(open('$work/st%s/summary.json' % u)) for u in ('2.0', '2.2', '2.4'))
print('  M 0.7, 1 deg: alpha %.4f / %.4f / %.4f deg, static margin %.3f / %.3f / %.3f at Ubar 2.0 / 2.2 / 2.4' % tuple([s['alpha_deg'] for s in (a, b, c)] + [s['static_margin'] for s in (a, b, c)]))
sys.exit(0 if a['alpha_deg'] < b['alpha_deg'] < c['alpha_deg'] and min(s['static_margin'] for s in (a, b, c)) > 0 else 1)
" && ok || bad "static past the undeflected divergence speed: not the nose-up branch"
expect_error "l1 at incidence" "hopf sweep --lyapunov at mean incidence is not available yet" "$hopf" sweep "$root/cases/naca0012_light.toml" --alpha 1 --lyapunov --out "$work/swinc"
[ ! -e "$work/swinc" ] && ok || bad "a refused sweep created its output folder"
# A cambered section at zero incidence carries loads at rest: the general system, about a nose-down equilibrium
# (NACA 2412 about x_ea 0.4), from the 4-digit generator and from a coordinate file of the same section
sed 's/airfoil = "naca0012" /airfoil = "naca2412" /' "$root/cases/naca0012_light.toml" >"$work/camber.toml"
sed 's|airfoil = "naca0012" |coordinates = "naca2412.dat" |' "$root/cases/naca0012_light.toml" >"$work/camfile.toml"
/usr/bin/env python3 -c "
import math
m, p, t, n = 0.02, 0.4, 0.12, 120
def pt(beta, side):
    x = 0.5 * (1 - math.cos(beta))
    yt = 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
    yc, dy = (m / p**2 * (2 * p * x - x * x), 2 * m / p**2 * (p - x)) if x < p else (m / (1 - p)**2 * (1 - 2 * p + 2 * p * x - x * x), 2 * m / (1 - p)**2 * (p - x))
    th = math.atan(dy)
    return x - side * yt * math.sin(th), yc + side * yt * math.cos(th)
pts = [pt(math.pi * (n - k) / n, 1) for k in range(n + 1)] + [pt(math.pi * k / n, -1) for k in range(1, n + 1)]
open('$work/naca2412.dat', 'w').write('NACA 2412\n' + ''.join('%.8f %.8f\n' % q for q in pts))
"
"$hopf" point "$work/camber.toml" --level vcoarse --out "$work/pcam" >"$work/log" 2>&1 || { bad "point, cambered section"; tail -5 "$work/log"; }
"$hopf" point "$work/camfile.toml" --level vcoarse --out "$work/pfile" >"$work/log" 2>&1 || { bad "point, cambered coordinate file"; tail -5 "$work/log"; }
/usr/bin/env python3 -c "
import json, sys
a, b = (json.load(open('$work/%s/summary.json' % d)) for d in ('pcam', 'pfile'))
print('  NACA 2412 at 0 deg: Ubar %.8f (generator) %.8f (file), alpha0 %.4f / %.4f deg' % (a['ubar'], b['ubar'], a['equilibrium_alpha_deg'], b['equilibrium_alpha_deg']))
good = all(s['converged'] and s['system'] == 'general' and -2.0 < s['equilibrium_alpha_deg'] < -1.0 for s in (a, b))
sys.exit(0 if good and abs(a['ubar'] / b['ubar'] - 1) < 5e-3 else 1)
" && ok || bad "cambered section: not the general system about a nose-down equilibrium, or file and generator disagree"
# grid sequencing on the general system (a section with lift at rest, one at incidence): the coarse point started
# from the very coarse one's (its equilibrium's flow and deflection, Ubar, omega, mode), without inverse power, is
# the point solved on the coarse grid alone; the coarse static solve starts at the very coarse point's Ubar and
# deflection (its first iterate's h is not 0); the incidence case on 2 ranks
sed 's/^\[hopf\]/[hopf]\nsequenced = true/' "$work/camber.toml" >"$work/camseq.toml"
for run in "camseq:$work/camseq.toml:0:1" "camone:$work/camber.toml:0:1" "incseq:$work/seq.toml:1:2" "incone:$root/cases/naca0012_light.toml:1:1"; do
  IFS=: read -r name file alpha ranks <<<"$run"
  ${MPIEXEC:-mpirun} -n "$ranks" "$hopf" point "$file" --level coarse --alpha "$alpha" --out "$work/$name" >"$work/$name.log" 2>&1 \
    || { bad "point $name"; tail -5 "$work/$name.log"; }
done
/usr/bin/env python3 -c "
import json, re, sys
good = True
for s, u in (('camseq', 'camone'), ('incseq', 'incone')):
    a, b = (json.load(open('$work/%s/summary.json' % d)) for d in (s, u))
    du, dw, da = abs(a['ubar'] / b['ubar'] - 1), abs(a['omega'] / b['omega'] - 1), abs(a['equilibrium_alpha_deg'] - b['equilibrium_alpha_deg'])
    log = open('$work/%s.log' % s).read().split('grid sequencing: level 2 of 2')[1]
    at = float(re.search(r'static equilibrium: M = \S+, alpha_inf = \S+ deg, Ubar = (\S+),', log).group(1))
    h1 = float(re.search(r'static  1  h (\S+)', log).group(1))
    print('  sequenced, general system (%s): Ubar %.12f vs %.12f (%.1e), omega %.1e, alpha0 %.1e deg; coarse statics from Ubar %.8g (very coarse %.8g), h %.4f' % (s, a['ubar'], b['ubar'], du, dw, da, at, a['sequence_ubar'][0], h1))
    good = good and a['sequenced'] and not b['sequenced'] and a['power_wall_s'] == 0 and a['system'] == b['system'] == 'general'
    good = good and a['converged'] and max(du, dw) < 1e-10 and da < 1e-8 and a['sequence_warning'] == ''
    good = good and abs(at / a['sequence_ubar'][0] - 1) < 1e-7 and h1 != 0
sys.exit(0 if good else 1)
" && ok || bad "a sequenced point on the general system differs from the one on its own grid (or used inverse power, or not the coarser point's equilibrium)"
# Spectral restart at incidence (vcoarse, 1 deg): continuation from M 0.7 fails at 0.75 (a mode switch) and the
# point restarts from the spectra of the static equilibria along Ubar (before: the point failed)
"$hopf" sweep "$root/cases/naca0012_light.toml" --level vcoarse --alpha 1 --mach 0.7,0.75 --out "$work/swr" >"$work/log" 2>&1 \
  || { bad "sweep at incidence failed"; tail -5 "$work/log"; }
grep -q "M = 0.7500: continuation failed.*spectral restart" "$work/log" && [ "$(grep -c ',1,' "$work/swr/boundary.csv")" -eq 2 ] \
  && ok || { bad "sweep at incidence: no spectral restart at M 0.75, or a point not converged"; grep "sweep M" "$work/log"; }
# Isogai's case A (cases/isogai_a.toml: the NACA 64A010 from its coordinate file, the elastic axis half a chord
# ahead of the leading edge, the centre of mass 1.8 semichords behind it): at M 0.3 (coarse) the Hopf point
# lies near Theodorsen's incompressible flutter point for the same data, Ubar 18.38, omega / omega_alpha 2.53
# (a k-method on the same equations; the coarse grid gives 18.82, 2.44). A sign or an axis wrong moves it far.
"$hopf" point "$root/cases/isogai_a.toml" --level coarse --mach 0.3 --out "$work/iso" >"$work/log" 2>&1 || { bad "point, Isogai case A"; tail -5 "$work/log"; }
/usr/bin/env python3 -c "
import json, math, sys
s = json.load(open('$work/iso/summary.json'))
print('  Isogai A, M 0.3: Ubar %.5f (Theodorsen 18.38), omega/omega_alpha %.4f (2.53), V_f %.4f' % (s['ubar'], s['omega_over_omega_alpha'], s['flutter_speed_index']))
sys.exit(0 if s['converged'] and abs(s['ubar'] / 18.38 - 1) < 0.05 and abs(s['omega_over_omega_alpha'] / 2.53 - 1) < 0.05
         and abs(s['flutter_speed_index'] - s['ubar'] / math.sqrt(60)) < 1e-9 else 1)
" && ok || bad "Isogai case A at M 0.3: not near Theodorsen's incompressible flutter point"
finish
