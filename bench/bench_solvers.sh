#!/usr/bin/env bash
# Solver costs of the light case (issue 7), all from runs of the hopf command in this one script:
#  1. growth with the grid: steady solve and Hopf point at M = 0.5 on 2 ranks on the five levels
#     vcoarse .. xfine (xfine: twice fine's points each way), fitted exponents t ~ cells^p over
#     medium, fine, xfine; peak memory per rank of the steady run and of the point run; MPI share
#     and halo traffic per exchange;
#  2. per Mach number (0.5 .. 0.95) on the medium grid, on 1 and 2 ranks: steady solve, Hopf point
#     after it (from scratch: coupled problem, inverse power start, Newton), their ratio, and the
#     speed-up of each on 2 ranks;
#  3. the 10-Mach boundary (hopf sweep 0.5:0.95:0.05, continuation) on 1 and 2 ranks;
#  4. the steady solve of the paper's kind (modified-order Jacobian on the left, no Newton-Krylov)
#     beside ours, to put the Hopf/steady ratio in context.
# Prints tables and writes bench/results/solvers_LEVEL.json.
# Usage: bash bench/bench_solvers.sh [--quick]    (--quick: small grids, a check of the script itself)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
keep() { cp "$1" "/tmp/bench_solvers_failed.log" 2>/dev/null; echo "  (log kept in /tmp/bench_solvers_failed.log)" >&2; }
levels="vcoarse coarse medium fine xfine"
level=medium
machs="0.5 0.55 0.6 0.65 0.7 0.75 0.8 0.85 0.9 0.95"
sweep_list=0.5:0.95:0.05
if [ "${1:-}" = "--quick" ]; then
  levels="vcoarse coarse"; level=vcoarse; machs="0.5 0.7"; sweep_list=0.5,0.7
fi

point() {  # point RANKS LEVEL MACH DIR [case]: hopf point, quietly
  mpirun -n "$1" "$hopf" point "${5:-$case}" --level "$2" --mach "$3" --out "$4" --overwrite >"$4.log" 2>&1 \
    || { echo "bench_solvers: hopf point $2 M = $3 on $1 ranks failed:" >&2; grep "hopf point" "$4.log" >&2; keep "$4.log"; exit 1; }
}
json_rows=()

# the growth runs allow more Krylov iterations: BILU(0) weakens as the grid grows, and on xfine the
# default limits (200 steady, 400 Hopf) are reached before the tolerances
sed -e '/^\[solver\]/a max_linear_iterations = 1000' -e '/^\[hopf\]/a max_linear_iterations = 3000\nsequenced = false' "$case" >"$work/growth.toml"
echo "1. growth with the grid (light case, M = 0.5, 2 ranks, hopf.max_linear_iterations = 3000)"
printf "%-8s %7s %9s %9s %9s %8s %6s %9s %9s %7s %10s %9s\n" level cells steady_s hopf_s ratio power_s newton \
  rss_st_MiB rss_pt_MiB mpi_% halo_B/exch msgs/exch
growth=()
for L in $levels; do
  mpirun -n 2 "$hopf" steady "$work/growth.toml" --level "$L" --mach 0.5 --alpha 0 --out "$work/s_$L" --overwrite >"$work/s_$L.log" 2>&1 \
    || { echo "bench_solvers: steady $L failed" >&2; tail -3 "$work/s_$L.log" >&2; exit 1; }
  point 2 "$L" 0.5 "$work/p_$L" "$work/growth.toml"
  f=$work/p_$L/summary.json
  cells=$(jget "$f" cells); st=$(jget "$f" steady_wall_s); hp=$(jget "$f" hopf_total_wall_s)
  pw=$(jget "$f" power_wall_s); nw=$(jget "$f" newton_iterations)
  rss_s=$(jget "$work/s_$L/summary.json" peak_rss_mib_max_rank); rss_p=$(jget "$f" peak_rss_mib_max_rank)
  share=$(jget "$f" mpi_share); hb=$(jget "$f" halo_bytes_per_exchange_max_rank); hm=$(jget "$f" halo_messages_per_exchange_max_rank)
  printf "%-8s %7d %9.2f %9.2f %9.2f %8.2f %6d %9.1f %9.1f %7.1f %10.0f %9.1f\n" "$L" "$cells" "$st" "$hp" \
    "$(awk -v a="$hp" -v b="$st" 'BEGIN { print a / b }')" "$pw" "$nw" "$rss_s" "$rss_p" \
    "$(awk -v s="$share" 'BEGIN { print 100 * s }')" "$hb" "$hm"
  growth+=("{\"level\": \"$L\", \"cells\": $cells, \"steady_s\": $st, \"hopf_s\": $hp, \"power_s\": $pw, \"newton_iterations\": $nw, \"peak_rss_mib_steady\": $rss_s, \"peak_rss_mib_point\": $rss_p, \"mpi_share_point\": $share, \"halo_bytes_per_exchange\": $hb, \"halo_messages_per_exchange\": $hm}")
  echo "$cells $st $hp" >>"$work/growth.txt"
done
# least-squares slope of log t against log cells over the levels with at least 4096 cells
fit() { awk '$1 >= 4096' "$work/growth.txt" | slope 1 "$1"; }
p_steady=$(fit 2); p_hopf=$(fit 3)
echo "   fitted exponent t ~ cells^p (levels with >= 4096 cells): steady p = $p_steady, Hopf point p = $p_hopf"

echo "2. per Mach number, $level grid: steady solve and Hopf point after it, 1 and 2 ranks"
printf "%-6s %9s %9s %7s %9s %9s %7s %9s %9s %6s\n" mach st_1r hopf_1r ratio st_2r hopf_2r ratio sp_st sp_hopf newton
per_mach=()
for M in $machs; do
  point 1 "$level" "$M" "$work/m1_$M"; point 2 "$level" "$M" "$work/m2_$M"
  s1=$(jget "$work/m1_$M/summary.json" steady_wall_s); h1=$(jget "$work/m1_$M/summary.json" hopf_total_wall_s)
  s2=$(jget "$work/m2_$M/summary.json" steady_wall_s); h2=$(jget "$work/m2_$M/summary.json" hopf_total_wall_s)
  n2=$(jget "$work/m2_$M/summary.json" newton_iterations); u2=$(jget "$work/m2_$M/summary.json" ubar)
  u1=$(jget "$work/m1_$M/summary.json" ubar)
  printf "%-6s %9.2f %9.2f %7.2f %9.2f %9.2f %7.2f %9.2f %9.2f %6d\n" "$M" "$s1" "$h1" "$(awk -v a="$h1" -v b="$s1" 'BEGIN { print a / b }')" \
    "$s2" "$h2" "$(awk -v a="$h2" -v b="$s2" 'BEGIN { print a / b }')" "$(awk -v a="$s1" -v b="$s2" 'BEGIN { print a / b }')" \
    "$(awk -v a="$h1" -v b="$h2" 'BEGIN { print a / b }')" "$n2"
  per_mach+=("{\"mach\": $M, \"steady_s_1rank\": $s1, \"hopf_s_1rank\": $h1, \"steady_s_2ranks\": $s2, \"hopf_s_2ranks\": $h2, \"newton_iterations\": $n2, \"ubar_1rank\": $u1, \"ubar_2ranks\": $u2}")
  echo "$s1 $h1 $s2 $h2" >>"$work/mach.txt"
done
read -r sum_s1 sum_h1 sum_s2 sum_h2 < <(awk '{ a += $1; b += $2; c += $3; d += $4 } END { print a, b, c, d }' "$work/mach.txt")
echo "   all Mach numbers: Hopf / steady = $(awk -v a="$sum_h1" -v b="$sum_s1" 'BEGIN { printf "%.2f", a / b }') (1 rank), $(awk -v a="$sum_h2" -v b="$sum_s2" 'BEGIN { printf "%.2f", a / b }') (2 ranks); 2-rank speed-up: steady $(awk -v a="$sum_s1" -v b="$sum_s2" 'BEGIN { printf "%.2f", a / b }'), Hopf point $(awk -v a="$sum_h1" -v b="$sum_h2" 'BEGIN { printf "%.2f", a / b }')"

echo "3. the 10-Mach boundary (hopf sweep $sweep_list, $level grid)"
sweeps=()
for np in 1 2; do
  mpirun -n $np "$hopf" sweep "$case" --level "$level" --mach "$sweep_list" --out "$work/sw$np" --overwrite >"$work/sw$np.log" 2>&1 \
    || { echo "bench_solvers: sweep on $np ranks failed" >&2; tail -3 "$work/sw$np.log" >&2; exit 1; }
  f=$work/sw$np/summary.json
  wall=$(sed -n 's/^  "wall_s": \([-0-9.eE+]*\).*/\1/p' "$f" | tail -1)
  npts=$(grep -c '"mach":' "$f"); nconv=$(grep -c '"converged": true' "$f")
  sst=$(grep -o '"steady_wall_s": [-0-9.eE+]*' "$f" | awk '{ s += $2 } END { print s }')
  shp=$(grep -o '"hopf_wall_s": [-0-9.eE+]*' "$f" | awk '{ s += $2 } END { print s }')
  printf "   %d rank(s): %d of %d points converged, %.1f s wall (%.1f CPU s), steady %.1f s, Hopf %.1f s (Hopf / steady %.2f)\n" \
    $np "$nconv" "$npts" "$wall" "$(awk -v w="$wall" -v n=$np 'BEGIN { print w * n }')" "$sst" "$shp" "$(awk -v a="$shp" -v b="$sst" 'BEGIN { print a / b }')"
  sweeps+=("{\"ranks\": $np, \"points\": $npts, \"converged\": $nconv, \"wall_s\": $wall, \"cpu_s\": $(awk -v w="$wall" -v n=$np 'BEGIN { print w * n }'), \"steady_s\": $sst, \"hopf_s\": $shp}")
done

echo "4. the steady solve of the paper's kind (Abar on the left, no Newton-Krylov), $level grid, M = 0.5, 2 ranks"
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n[hopf]\nubar_start = 1.6311\nomega_start = 0.75\n[solver]\nnewton_krylov = false\nmax_steps = 2000\n' >"$work/paper.toml"
point 2 "$level" 0.5 "$work/pp" "$work/paper.toml"
ps=$(jget "$work/pp/summary.json" steady_wall_s); ph=$(jget "$work/pp/summary.json" hopf_total_wall_s)
os=$(jget "$work/m2_0.5/summary.json" steady_wall_s 2>/dev/null || echo 0)
echo "   steady: ours $os s, the paper's kind $ps s; Hopf point $ph s: Hopf / steady = $(awk -v a="$ph" -v b="$ps" 'BEGIN { printf "%.2f", a / b }') against the paper's kind"

mkdir -p bench/results
out=bench/results/solvers_$level.json
[ "${1:-}" = "--quick" ] && out=$work/solvers_quick.json
cat >"$out" <<EOF
{
  "benchmark": "solvers",
  "case": "$case_shipped (bilu0)",
  "machine": $(machine_json),
  "growth_2ranks_mach05": [$(join "${growth[@]}")],
  "growth_exponent": {"steady": $p_steady, "hopf_point": $p_hopf, "fitted_over": "levels with >= 4096 cells"},
  "per_mach_level": "$level",
  "per_mach": [$(join "${per_mach[@]}")],
  "sweep_list": "$sweep_list",
  "sweeps": [$(join "${sweeps[@]}")],
  "paper_like_steady_2ranks_mach05": {"steady_s": $ps, "hopf_s": $ph, "ours_steady_s": $os}
}
EOF
echo "wrote $out"
