#!/usr/bin/env bash
# The multilevel preconditioner against BILU(0) alone (issue 17), light case, 2 ranks, M = 0.5 and 0.8, on
# the medium, fine and xfine grids: hopf point (steady solve, inverse power start, Newton) with
# solver.preconditioner and hopf.preconditioner both bilu0, then both multilevel, in this one script.
# Per run: wall time of the steady solve and of the Hopf point (start included), Krylov iterations of the
# steady solve's last linear solve (at its largest CFL) and per Newton step, the inverse power's in all;
# per preconditioner the fitted exponent of wall time against cells; the two Ubar and omega compared.
# Prints a table and writes bench/results/multilevel.json.
# Usage: bash bench/bench_multilevel.sh [--quick]    (--quick: coarse and medium at M 0.5, a check of the script
# that leaves bench/results alone)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels="medium fine xfine"
machs="0.5 0.8"
out=bench/results/multilevel.json
if [ "${1:-}" = "--quick" ]; then levels="coarse medium"; machs="0.5"; out=$work/multilevel.json; fi

for pc in bilu0 multilevel; do  # the growth runs' Krylov limits as bench_solvers.sh's
  sed -e "/^\[solver\]/a max_linear_iterations = 1000\npreconditioner = \"$pc\"" \
      -e "/^\[hopf\]/a max_linear_iterations = 3000\npreconditioner = \"$pc\"\nsequenced = false" "$case_shipped" >"$work/$pc.toml"
done
printf "%-5s %-7s %-10s %7s %9s %9s %9s %11s %12s %10s %18s\n" mach level precond cells steady_s hopf_s power_s \
  steady_kry newton_kry power_kry ubar
rows=()
for M in $machs; do
  for L in $levels; do
    for pc in bilu0 multilevel; do
      d=$work/${pc}_${L}_$M
      mpirun -n 2 "$hopf" point "$work/$pc.toml" --level "$L" --mach "$M" --out "$d" --overwrite >"$d.log" 2>&1 \
        || { echo "bench_multilevel: hopf point $L M = $M ($pc) failed:" >&2; grep "hopf point" "$d.log" >&2; exit 1; }
      f=$d/summary.json
      cells=$(jget "$f" cells); st=$(jget "$f" steady_wall_s); hp=$(jget "$f" hopf_total_wall_s); pw=$(jget "$f" power_wall_s)
      ub=$(jget "$f" ubar); om=$(jget "$f" omega); nw=$(jget "$f" newton_iterations)
      sk=$(awk '/^  step / { for (i = 1; i <= NF; ++i) if ($i == "krylov") k = $(i + 1) } END { print k }' "$d.log")
      nk=$(awk '/^  newton / { for (i = 1; i <= NF; ++i) if ($i == "krylov") { s += $(i + 1); n++ } } END { printf "%.1f", s / n }' "$d.log")
      pk=$(sed -n 's/^inverse power.*steps, .*, \([0-9]*\) Krylov iterations).*/\1/p' "$d.log" | head -1)
      printf "%-5s %-7s %-10s %7d %9.2f %9.2f %9.2f %11d %12.1f %10s %18.12f\n" "$M" "$L" "$pc" "$cells" "$st" "$hp" "$pw" "$sk" "$nk" \
        "${pk:-?}" "$ub"
      rows+=("{\"mach\": $M, \"level\": \"$L\", \"preconditioner\": \"$pc\", \"cells\": $cells, \"steady_s\": $st, \"hopf_s\": $hp, \"power_s\": $pw, \"steady_last_krylov\": $sk, \"newton_krylov_per_step\": $nk, \"power_krylov\": ${pk:-null}, \"newton_iterations\": $nw, \"ubar\": $ub, \"omega\": $om}")
      echo "$M $pc $cells $st $hp $ub $om" >>"$work/runs.txt"
    done
  done
done
# per Mach number and preconditioner: the least-squares slope of log t against log cells
fits=()
for M in $machs; do
  for pc in bilu0 multilevel; do
    for col in 4 5; do
      p=$(awk -v m="$M" -v pc="$pc" '$1 == m && $2 == pc' "$work/runs.txt" | slope 3 "$col")
      what=$([ "$col" = 4 ] && echo steady || echo hopf)
      echo "   M = $M, $pc: $what wall time ~ cells^$p"
      fits+=("{\"mach\": $M, \"preconditioner\": \"$pc\", \"what\": \"$what\", \"exponent\": $p}")
    done
  done
done
# the two preconditioners' answers: largest relative difference of Ubar and of omega
diffs=$(awk '{ key = $1 " " $3 } $2 == "bilu0" { u[key] = $6; w[key] = $7 } $2 == "multilevel" { du = ($6 - u[key]) / u[key]; dw = ($7 - w[key]) / w[key];
              if (du < 0) du = -du; if (dw < 0) dw = -dw; if (du > mu) mu = du; if (dw > mw) mw = dw } END { printf "%.2e %.2e", mu, mw }' "$work/runs.txt")
echo "   largest relative difference between the preconditioners' answers: Ubar ${diffs% *}, omega ${diffs#* }"
mkdir -p "$(dirname "$out")"
cat >"$out" <<EOF
{"benchmark": "multilevel", "case": "$case_shipped", "ranks": 2, "machine": $(machine_json),
 "runs": [$(join "${rows[@]}")],
 "fits": [$(join "${fits[@]}")],
 "largest_relative_difference": {"ubar": ${diffs% *}, "omega": ${diffs#* }}}
EOF
echo "wrote $out"
