#!/usr/bin/env bash
# hopf sweep --levels on vcoarse and coarse: each level's boundary is the plain sweep's on that level (the
# finer level starts from the coarser one's point, and Newton converges to the same Hopf point: Ubar to
# 1e-7 relative); convergence.csv holds the two-level band as its formulas say (the extrapolate
# f1 + (f1 - f2) / 3 and the GCI |f1 - f2|); a restart reuses every level's checkpoint; bad --levels
# are refused with one line, exit 2, before the output folder is touched.
set -u
hopf=$1; root=$2
source "$(dirname "$0")/harness.sh"
case=$root/cases/naca0012_light.toml
list=0.5,0.6

"$hopf" sweep "$case" --levels vcoarse,coarse --mach $list --out "$work/lv" >"$work/lv.log" 2>&1 || { bad "sweep --levels failed"; tail -5 "$work/lv.log"; }
"$hopf" sweep "$case" --level coarse --mach $list --out "$work/plain" >"$work/plain.log" 2>&1 || bad "plain coarse sweep failed"
for f in convergence.csv convergence.png summary.json vcoarse/boundary.csv coarse/boundary.csv coarse/checkpoint.h5; do
  [ -s "$work/lv/$f" ] && ok || bad "no $f"
done
grep -q "from the coarser level's point" "$work/lv.log" && ok || bad "the coarse level did not say it starts from the vcoarse points"
awk -F, 'NR == FNR { if (FNR > 1) u[$1] = $2; next }
         FNR > 1 { n++; d = $2 - u[$1]; if (d < 0) d = -d; if (!($1 in u) || d > 1e-7 * u[$1]) { print "M = " $1 ": " $2 " vs " u[$1]; bad = 1 } }
         END { exit bad || n != 2 }' "$work/plain/boundary.csv" "$work/lv/coarse/boundary.csv" \
  && ok || bad "the coarse level's boundary is not the plain coarse sweep's"
# columns: mach, ubar_vcoarse, ubar_coarse, ubar_extrapolated, observed_order, gci, gci_relative, low, high, convergence, max_mach, formal_order (2: M 0.5 and 0.6 are shock-free)
awk -F, 'FNR > 1 { n++; e = $3 + ($3 - $2) / 3; g = $3 - $2; if (g < 0) g = -g
                   if ($4 - e > 1e-12 || e - $4 > 1e-12 || $6 - g > 1e-12 || g - $6 > 1e-12 || $10 != "two_levels" || $7 <= 0 || $12 != 2 || !($11 > 0.5 && $11 < 1)) { print; bad = 1 }
                   if (!($8 <= $4 && $4 <= $9)) { print "extrapolate outside its band: " $0; bad = 1 } }
         END { exit bad || n != 2 }' "$work/lv/convergence.csv" && ok || bad "convergence.csv does not hold the two-level band"

cp "$work/lv/convergence.csv" "$work/before.csv"
"$hopf" sweep "$case" --levels vcoarse,coarse --mach $list --out "$work/lv" --restart >"$work/re.log" 2>&1 || bad "restart failed"
[ "$(grep -c "restart after the 2 points of its checkpoint" "$work/re.log")" -eq 2 ] && ok || bad "the restart did not read both levels' checkpoints"
grep -q "converged  Ubar" "$work/re.log" && bad "the restart solved points again" || ok
cmp -s "$work/before.csv" "$work/lv/convergence.csv" && ok || bad "the restart changed convergence.csv"

refused() {  # refused WHAT PATTERN ARGS...: exit 2, one line matching PATTERN, the folder untouched
  local what=$1 pat=$2; shift 2
  "$hopf" sweep "$case" --mach $list --out "$work/lv" --overwrite "$@" >"$work/bad.log" 2>&1; local rc=$?
  [ $rc -eq 2 ] && grep -q -- "$pat" "$work/bad.log" && ok || { bad "$what: rc $rc"; cat "$work/bad.log"; }
  cmp -s "$work/before.csv" "$work/lv/convergence.csv" && ok || bad "$what: the output folder was touched"
}
refused "one level" "give two or more levels" --levels coarse
refused "a level skipped" "each the next finer one" --levels coarse,fine
refused "finest first" "each the next finer one" --levels coarse,vcoarse
refused "an unknown level" "unknown grid level 'medum'" --levels coarse,medum
refused "--level beside" "--level with --levels" --levels vcoarse,coarse --level fine
finish
