#!/usr/bin/env bash
# The Hopf system itself (issue 7): rank independence and the linear solver, light case, M = 0.5.
#  1. the Hopf point on the medium grid on 1, 2 and 3 ranks (3 oversubscribed on a 2-core machine:
#     a correctness point): Ubar, omega, Newton and Krylov iterations, time;
#  2. hopf export on the medium grid (2 ranks): the Hopf system as MatrixMarket files, its BILU(0) sizes
#     and the Krylov iterations to 1e-2, 1e-4, 1e-6 (b = system x ones), for other packages to compare;
#  3. the fine grid on 1 and 2 ranks: seconds per Newton Krylov iteration and the MPI figures per
#     iteration (collectives, halo exchanges, bytes): the inputs of the README's scaling projection.
# Prints a table and writes bench/results/system_medium.json.  Usage: bash bench/bench_system.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
run() {  # run RANKS COMMAND LEVEL DIR
  mpirun -n "$1" "$hopf" "$2" "$case" --level "$3" --mach 0.5 --out "$4" --overwrite >"$4.log" 2>&1 \
    || { echo "bench_system: hopf $2 $3 on $1 ranks failed" >&2; tail -3 "$4.log" >&2; exit 1; }
}

echo "1. Hopf point, medium grid, 1 / 2 / 3 ranks"
printf "%-6s %18s %18s %7s %8s %8s\n" ranks ubar omega newton krylov wall_s
ranks_rows=()
for np in 1 2 3; do
  run $np point medium "$work/p$np"
  f=$work/p$np/summary.json
  u=$(sed -n 's/^ *"ubar": \([-0-9.eE+]*\).*/\1/p' "$f"); w=$(sed -n 's/^ *"omega": \([-0-9.eE+]*\).*/\1/p' "$f")
  n=$(jget "$f" newton_iterations); k=$(jget "$f" linear_iterations_total); t=$(jget "$f" wall_s)
  printf "%-6d %18.12f %18.12f %7d %8d %8.2f\n" $np "$u" "$w" "$n" "$k" "$t"
  ranks_rows+=("{\"ranks\": $np, \"ubar\": $u, \"omega\": $w, \"newton_iterations\": $n, \"krylov_iterations\": $k, \"wall_s\": $t}")
  echo "$u" >>"$work/u.txt"
done
spread=$(awk 'NR == 1 { a = $1; lo = $1; hi = $1 } { if ($1 < lo) lo = $1; if ($1 > hi) hi = $1 } END { printf "%.2e", (hi - lo) / a }' "$work/u.txt")
echo "   Ubar spread over 1, 2, 3 ranks: $spread relative"

echo "2. hopf export, medium grid, 2 ranks: the Hopf system and its linear solver"
run 2 export medium "$work/ex"
f=$work/ex/summary.json
nh=$(jget "$f" unknowns_hopf); nnz=$(jget "$f" nnz_hopf); blocks=$(jget "$f" blocks_8x8); schur=$(jget "$f" schur_order)
its=$(grep -o '"iterations": [0-9]*' "$f" | awk '{ printf "%s%s", sep, $2; sep = ", " }')
res=$(grep -o '"true_residual": [-0-9.eE+]*' "$f" | awk '{ printf "%s%s", sep, $2; sep = ", " }')
echo "   Hopf system: $nh unknowns, $nnz entries; BILU(0): $blocks 8x8 blocks ($((blocks * 64)) entries, fill 1.0), Schur order $schur"
echo "   TFQMR iterations to 1e-2, 1e-4, 1e-6 (b = system x ones): $its; true residuals $res"

echo "3. fine grid: cost per Newton Krylov iteration and MPI traffic per iteration"
printf "%-6s %12s %10s %12s %12s %14s %9s\n" ranks s_per_iter krylov coll_per_it halo_per_it halo_B_per_exch mpi_share
fine_rows=()
for np in 1 2; do
  run $np point fine "$work/f$np"
  f=$work/f$np/summary.json
  hw=$(jget "$f" hopf_wall_s); k=$(jget "$f" linear_iterations_total)
  coll=$(jget "$f" mpi_collectives); hx=$(jget "$f" halo_exchanges); hb=$(jget "$f" halo_bytes_per_exchange_max_rank)
  share=$(jget "$f" mpi_share)
  # per Newton Krylov iteration; the counts cover the whole run (steady, power, Newton), so per iteration
  # they are upper bounds of the Newton iteration's own
  spi=$(awk -v a="$hw" -v b="$k" 'BEGIN { printf "%.3e", a / b }')
  printf "%-6d %12s %10d %12.1f %12.1f %14.0f %9.3f\n" $np "$spi" "$k" "$(awk -v a="$coll" -v b="$k" 'BEGIN { print a / b }')" \
    "$(awk -v a="$hx" -v b="$k" 'BEGIN { print a / b }')" "$hb" "$share"
  fine_rows+=("{\"ranks\": $np, \"newton_seconds\": $hw, \"newton_krylov_iterations\": $k, \"seconds_per_iteration\": $spi, \"mpi_collectives_run\": $coll, \"halo_exchanges_run\": $hx, \"halo_bytes_per_exchange\": $hb, \"mpi_share_run\": $share}")
done

mkdir -p bench/results
out=bench/results/system_medium.json
cat >"$out" <<EOF
{
  "benchmark": "system",
  "case": "$case_shipped (bilu0)",
  "machine": $(machine_json),
  "point_medium_by_ranks": [$(join "${ranks_rows[@]}")],
  "ubar_spread_relative": $spread,
  "export_medium_2ranks": $(sed 's/^/  /' "$work/ex/summary.json"),
  "fine_per_iteration": [$(join "${fine_rows[@]}")]
}
EOF
echo "wrote $out"
