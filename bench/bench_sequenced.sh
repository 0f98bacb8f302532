#!/usr/bin/env bash
# Grid-sequenced starts (hopf.sequenced, issue 17): the Hopf point with its usual start (steady solve
# from the free stream, inverse power, Newton) against the sequenced one (the point on the grid with
# half the cells each way first, then the steady state and the mode prolonged: no inverse power), light
# case, 2 ranks, M = 0.5 and 0.8, medium and fine (and xfine with --xfine). Ubar, omega of the two must
# agree to 1e-10. Prints a table and writes bench/results/sequenced.json.
# Usage: bash bench/bench_sequenced.sh [--xfine | --quick]    (--quick: coarse only, a check of the script)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels="medium fine"
[ "${1:-}" = "--xfine" ] && levels="medium fine xfine"
[ "${1:-}" = "--quick" ] && levels="coarse"
# the xfine solves need more Krylov iterations than the defaults (bench_solvers.sh)
sed -e '/^\[solver\]/a max_linear_iterations = 1000' -e '/^\[hopf\]/a max_linear_iterations = 3000\nsequenced = false' "$case" >"$work/plain.toml"
sed -e 's/^sequenced = false/sequenced = true/' "$work/plain.toml" >"$work/seq.toml"  # (plain: the usual start, not auto's)
echo "Hopf point, usual start against grid sequencing (light case, 2 ranks; times in s, wall_s the whole command)"
printf "%-7s %5s %7s | %8s %8s %8s | %8s %8s %8s %8s | %7s %9s\n" level mach cells wall power hopf_tot wall coarse \
  hopf_tot steady wall_ratio d_ubar
rows=()
for L in $levels; do
  for M in 0.5 0.8; do
    for v in plain seq; do
      mpirun -n 2 "$hopf" point "$work/$v.toml" --level "$L" --mach "$M" --out "$work/${v}_${L}_$M" --overwrite \
        >"$work/${v}_${L}_$M.log" 2>&1 || { echo "bench_sequenced: $v point $L M = $M failed" >&2; tail -3 "$work/${v}_${L}_$M.log" >&2; exit 1; }
    done
    a=$work/plain_${L}_$M/summary.json b=$work/seq_${L}_$M/summary.json
    cells=$(jget "$a" cells)
    wa=$(jget "$a" wall_s) pa=$(jget "$a" power_wall_s) ha=$(jget "$a" hopf_total_wall_s) sa=$(jget "$a" steady_wall_s)
    wb=$(jget "$b" wall_s) cb=$(jget "$b" coarse_wall_s) hb=$(jget "$b" hopf_total_wall_s) sb=$(jget "$b" steady_wall_s)
    ua=$(jget "$a" ubar) ub=$(jget "$b" ubar) oa=$(jget "$a" omega) ob=$(jget "$b" omega)
    du=$(awk -v a="$ua" -v b="$ub" 'BEGIN { d = (b - a) / a; if (d < 0) d = -d; printf "%.1e", d }')
    dw=$(awk -v a="$oa" -v b="$ob" 'BEGIN { d = (b - a) / a; if (d < 0) d = -d; printf "%.1e", d }')
    awk -v u="$du" -v w="$dw" 'BEGIN { exit !(u < 1e-10 && w < 1e-10) }' \
      || { echo "bench_sequenced: $L M = $M: Ubar differs by $du, omega by $dw" >&2; exit 1; }
    printf "%-7s %5s %7d | %8.2f %8.2f %8.2f | %8.2f %8.2f %8.2f %8.2f | %7.2f %9s\n" "$L" "$M" "$cells" "$wa" "$pa" "$ha" \
      "$wb" "$cb" "$hb" "$sb" "$(awk -v a="$wb" -v b="$wa" 'BEGIN { print a / b }')" "$du"
    rows+=("{\"level\": \"$L\", \"mach\": $M, \"cells\": $cells, \"plain\": {\"wall_s\": $wa, \"power_s\": $pa, \"hopf_total_s\": $ha, \"steady_s\": $sa, \"ubar\": $ua, \"omega\": $oa}, \"sequenced\": {\"wall_s\": $wb, \"coarse_s\": $cb, \"hopf_total_s\": $hb, \"steady_s\": $sb, \"ubar\": $ub, \"omega\": $ob}, \"ubar_relative_difference\": $du, \"omega_relative_difference\": $dw}")
  done
done
echo "   (sequenced hopf_tot includes the coarser grid's model and point; power: the usual start's inverse power)"
out=bench/results/sequenced.json
[ "${1:-}" = "--quick" ] && out=$work/sequenced.json
printf '{"benchmark": "sequenced", "ranks": 2, "machine": %s, "runs": [%s]}\n' "$(machine_json)" "$(join "${rows[@]}")" >"$out"
echo "wrote $out"
