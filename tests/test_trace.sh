#!/usr/bin/env bash
# hopf trace (pseudo-arclength continuation of the Hopf curve in (Mach, Ubar)) on the very coarse grid,
# light case, M 0.5 to 0.75: its points at the case's sweep Mach numbers (the stations) equal a sweep's,
# Ubar and omega to 1e-8; every point converged, the arclength increasing; the outputs; a trace killed
# during a checkpoint write and restarted ends as the uninterrupted one; on 2 ranks the stations agree
# to 1e-10; bad input gets one clear line.
set -u
hopf=$1; root=$2; mpiexec=${MPIEXEC:-mpiexec}
source "$(dirname "$0")/harness.sh"
case=$root/cases/naca0012_light.toml
trace=("$hopf" trace "$case" --level vcoarse --from 0.5 --to 0.75)

# the rows of a boundary.csv as "mach ubar omega" for the stations (and the two ends): column numbers by name
stations() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
           $c["station"] == 1 || $c["arclength"] == 0 || NR == last { printf "%.12f %.17g %.17g\n", $c["mach"], $c["ubar"], $c["omega"] }' \
      last="$(wc -l <"$1")" "$1"
}
# a.txt b.txt TOL: the same Mach numbers, Ubar and omega to TOL relative
agree() {
  awk -v tol="$3" 'NR == FNR { u[$1] = $2; w[$1] = $3; next }
           { n++; if (!($1 in u)) { print "  no point at M = " $1; bad = 1; next }
             du = ($2 - u[$1]) / u[$1]; dw = ($3 - w[$1]) / w[$1]; if (du < 0) du = -du; if (dw < 0) dw = -dw
             if (du > m) m = du; if (dw > m) m = dw; if (du > tol || dw > tol) { print "  M = " $1 ": " $2 " vs " u[$1]; bad = 1 } }
           END { printf "  %d points, largest relative difference %.2e (tolerance %s)\n", n, m, tol; exit bad || n < 2 }' "$1" "$2"
}

"${trace[@]}" --out "$work/t" >"$work/t.log" 2>&1 || { bad "trace failed"; tail -5 "$work/t.log"; }
for f in boundary.csv boundary.png folds.csv checkpoint.h5 summary.json; do [ -s "$work/t/$f" ] && ok || bad "no $f"; done
grep -q '"command": "trace"' "$work/t/summary.json" && grep -q '"reached_end": true' "$work/t/summary.json" && ok \
  || bad "summary.json: not a trace that reached its end"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
         { if ($c["converged"] != 1) bad = 1; if (NR > 2 && $c["arclength"] <= s) bad = 1; s = $c["arclength"] }
         END { exit bad || NR < 8 }' "$work/t/boundary.csv" && ok || bad "a point not converged, or the arclength not increasing"
"$hopf" sweep "$case" --level vcoarse --mach 0.5:0.75:0.05 --out "$work/s" >"$work/s.log" 2>&1 || bad "sweep failed"
stations "$work/t/boundary.csv" >"$work/t.txt"
awk -F, 'NR > 1 { printf "%.12f %.17g %.17g\n", $1, $2, $3 }' "$work/s/boundary.csv" >"$work/s.txt"
[ "$(wc -l <"$work/t.txt")" -eq 6 ] && ok || bad "the trace should hold points at the 6 Mach numbers 0.5, 0.55 ... 0.75"
echo "trace against the sweep (vcoarse, M 0.5 to 0.75):"
agree "$work/s.txt" "$work/t.txt" 1e-8 && ok || bad "the trace's stations differ from the sweep"

# killed half way through its 6th checkpoint write, then restarted: the same trace (every point)
HOPF_KILL_DURING_CHECKPOINT=6 "${trace[@]}" --out "$work/k" >"$work/k.log" 2>&1
[ -f "$work/k/checkpoint.h5.tmp" ] && ok || bad "the kill did not happen during a checkpoint write"
"${trace[@]}" --out "$work/k" --restart >>"$work/k.log" 2>&1 || bad "the restart failed"
n=$(sed -n 's/.*restart after point \([0-9]*\) .*/\1/p' "$work/k.log")
[ -n "$n" ] && [ "$n" -ge 5 ] && ok || bad "the restart did not resume after the checkpointed points (${n:-none})"
cut -d, -f1-3 "$work/t/boundary.csv" >"$work/t3.csv"; cut -d, -f1-3 "$work/k/boundary.csv" >"$work/k3.csv"
cmp -s "$work/t3.csv" "$work/k3.csv" && ok || { bad "the restarted trace differs from the uninterrupted one"; diff "$work/t3.csv" "$work/k3.csv" | head -4; }

# 2 ranks: the stations agree (the steps between them may differ with the iteration counts)
"$mpiexec" -n 2 "${trace[@]}" --out "$work/t2" >"$work/t2.log" 2>&1 || bad "trace on 2 ranks failed"
stations "$work/t2/boundary.csv" >"$work/t2.txt"
echo "1 rank against 2 ranks:"
agree "$work/t.txt" "$work/t2.txt" 1e-10 && ok || bad "the trace on 2 ranks differs"

# at 1 deg of incidence: every point's equilibrium has its static margin (one fluid solve about it), at the
# stations the sweep's to 1e-8
"$hopf" trace "$case" --level vcoarse --alpha 1 --from 0.5 --to 0.6 --out "$work/ta" >"$work/ta.log" 2>&1 || bad "trace at 1 deg failed"
"$hopf" sweep "$case" --level vcoarse --alpha 1 --mach 0.5:0.55:0.05 --out "$work/sa" >"$work/sa.log" 2>&1 || bad "sweep at 1 deg failed"
echo "static margins at 1 deg, trace against sweep:"
awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
         NR == FNR { m[sprintf("%.9f", $c["mach"])] = $c["equilibrium_static_margin"]; next }
         { n++; v = $c["equilibrium_static_margin"]; if (v !~ /^-?[0-9]/) { print "  no margin at M = " $c["mach"] ": " v; bad = 1 }
           k = sprintf("%.9f", $c["mach"]); if (k in m) { d = (v - m[k]) / m[k]; if (d < 0) d = -d; if (d > w) w = d; s++; if (d > 1e-8) bad = 1 } }
         END { printf "  %d points, %d stations, largest relative difference %.2e\n", n, s, w; exit bad || s < 2 }' \
  "$work/sa/boundary.csv" "$work/ta/boundary.csv" && ok || bad "the traced margins at incidence are missing or differ from the sweep's"

# bad input: one line naming the value, non-zero exit, nothing written
expect_error() {  # expect_error PATTERN ARGS...: fails with one line on stderr matching PATTERN
  local pat=$1; shift
  "$@" >"$work/e.out" 2>"$work/e.err" && { bad "accepted: $*"; return; }
  [ "$(wc -l <"$work/e.err")" -eq 1 ] && grep -q -- "$pat" "$work/e.err" && ok || { bad "error for '$*': $(cat "$work/e.err")"; }
}
expect_error "--from 1.2: must be a Mach number in (0, 1)" "$hopf" trace "$case" --level vcoarse --from 1.2 --to 0.8 --out "$work/e1"
expect_error "--from and --to are both" "$hopf" trace "$case" --level vcoarse --from 0.6 --to 0.6 --out "$work/e2"
expect_error "trace.from there is '(missing)'" "$hopf" trace "$case" --level vcoarse --from 0.5 --to 0.75 --out "$work/s" --restart
[ ! -e "$work/e1" ] && ok || bad "a refused trace wrote its output folder"
finish
