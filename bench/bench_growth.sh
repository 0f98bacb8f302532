#!/usr/bin/env bash
# Growth with the grid at the solvers' own tolerances (issue 17's criteria), light case, 2 ranks, M = 0.5 and
# 0.8, medium / fine / xfine / xxfine (4096 to 262144 cells): hopf point with the multilevel cycle on every
# level (solver.preconditioner and hopf.preconditioner both multilevel; the default, auto, keeps BILU(0)
# below xfine) and the shipped defaults otherwise, so the point is sequenced from fine on.
# Per run, on the finest grid: the mean Krylov iterations of the steady Newton steps at the largest CFL
# (the polish's tighter solves, to 1e-6 and below, apart), those of the polish, the mean per Hopf Newton
# step; wall time of the steady solve and of the Hopf point (coarser grids and start included), their
# ratio; per Mach number the growth of those counts from medium to xxfine and the fitted exponents of wall
# time against cells.
# Prints a table and writes bench/results/growth.json.
# Usage: bash bench/bench_growth.sh [--quick]   (--quick: coarse and medium at M 0.5, a check of the
# script that leaves bench/results alone; the full run ~8 min on 2 cores, xxfine M 0.8 over 5 of them)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels="medium fine xfine xxfine"
machs="0.5 0.8"
out=bench/results/growth.json
if [ "${1:-}" = "--quick" ]; then levels="coarse medium"; machs="0.5"; out=$work/growth.json; fi
sed -e '/^\[solver\]/a preconditioner = "multilevel"' -e '/^\[hopf\]/a preconditioner = "multilevel"' "$case_shipped" >"$work/ml.toml"
# the finest grid's part of a log (from its last "steady state:" line): the steady steps at the largest CFL
# other than the polish's (achieved tolerance above 1e-5) as "mean n", the polish's iterations, the Newton
# steps' mean
counts() {
  sed -n '/^steady state:/h; /^steady state:/!H; ${x; p}' "$1" | awk '
    /^  step / { for (i = 1; i <= NF; ++i) { if ($i == "CFL") c = $(i + 1); if ($i == "krylov") { k = $(i + 1); t = $(i + 2) } }
                 gsub(/[()]/, "", t); n++; cfl[n] = c + 0; kr[n] = k; tol[n] = t + 0; if (c + 0 > top) top = c + 0 }
    /^  newton / { for (i = 1; i <= NF; ++i) if ($i == "krylov") { ns += $(i + 1); nn++ } }
    END { for (i = 1; i <= n; ++i) if (cfl[i] == top) { if (tol[i] > 1e-5) { s += kr[i]; m++ } else p += kr[i] }
          printf "%.1f %d %d %.1f %d\n", (m ? s / m : 0), m, p, (nn ? ns / nn : 0), nn }'
}
printf "%-5s %-7s %7s %9s %9s %7s %10s %7s %10s %7s %16s\n" mach level cells steady_s hopf_s ratio steady_kry polish \
  newton_kry steps ubar
rows=()
for M in $machs; do
  for L in $levels; do
    d=$work/${L}_$M
    mpirun -n 2 "$hopf" point "$work/ml.toml" --level "$L" --mach "$M" --out "$d" --overwrite >"$d.log" 2>&1 \
      || { echo "bench_growth: hopf point $L M = $M failed:" >&2; grep "hopf point" "$d.log" >&2; exit 1; }
    f=$d/summary.json
    cells=$(jget "$f" cells); st=$(jget "$f" steady_wall_s); hp=$(jget "$f" hopf_total_wall_s); ub=$(jget "$f" ubar)
    read -r sk sn pk nk nn <<<"$(counts "$d.log")"
    ratio=$(awk -v h="$hp" -v s="$st" 'BEGIN { printf "%.2f", h / s }')
    printf "%-5s %-7s %7d %9.2f %9.2f %7s %10s %7d %10s %7d %16.10f\n" "$M" "$L" "$cells" "$st" "$hp" "$ratio" "$sk" "$pk" "$nk" "$nn" "$ub"
    rows+=("{\"mach\": $M, \"level\": \"$L\", \"cells\": $cells, \"steady_s\": $st, \"hopf_s\": $hp, \"hopf_over_steady\": $ratio, \"steady_krylov_at_largest_cfl\": $sk, \"steady_steps_at_largest_cfl\": $sn, \"polish_krylov\": $pk, \"newton_krylov_per_step\": $nk, \"newton_steps\": $nn, \"ubar\": $ub}")
    echo "$M $cells $st $hp $sk $nk" >>"$work/runs.txt"
  done
done
# per Mach number: counts on the finest level over those on the first, and the least-squares slopes of log t
summary=()
for M in $machs; do
  g=$(awk -v m="$M" '$1 == m { if (!n) { s0 = $5; k0 = $6 } s1 = $5; k1 = $6; n++ } END { printf "%.2f %.2f", s1 / s0, k1 / k0 }' "$work/runs.txt")
  e=""
  for col in 3 4; do
    e="$e $(awk -v m="$M" '$1 == m' "$work/runs.txt" | slope 2 "$col")"
  done
  read -r gs gn <<<"$g"; read -r es eh <<<"$e"
  echo "   M = $M: Krylov iterations, finest over first level: steady ${gs}x, Hopf Newton step ${gn}x; wall time ~ cells^$es (steady), cells^$eh (Hopf point)"
  summary+=("{\"mach\": $M, \"steady_krylov_growth\": $gs, \"newton_krylov_growth\": $gn, \"steady_exponent\": $es, \"hopf_exponent\": $eh}")
done
mkdir -p "$(dirname "$out")"
cat >"$out" <<EOF
{"benchmark": "growth", "case": "$case_shipped", "preconditioner": "multilevel", "ranks": 2, "machine": $(machine_json),
 "runs": [$(join "${rows[@]}")],
 "summary": [$(join "${summary[@]}")]}
EOF
echo "wrote $out"
