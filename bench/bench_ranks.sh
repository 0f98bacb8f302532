#!/usr/bin/env bash
# Krylov iterations against the rank count (issue 17): the Hopf Newton system at the converged point, light
# case, medium and fine, M = 0.5 and 0.8, solved on 1, 2, 4, 8 and 16 ranks (oversubscribed on a small
# machine: the counts are what this measures, never the times) with BILU(0) and with the multilevel cycle.
# hopf export solves the same system (b = system x ones, from x = 0) to 1e-2 / 1e-4 / 1e-6 with the case's
# TFQMR and with full GMRES; GMRES's counts fall monotonically with the preconditioner's quality, TFQMR's stop
# on a residual bound and scatter by +-20% from one system to the next. Both preconditioners drop the
# couplings between ranks from their ILU(0) factors, so the counts grow with the ranks.
# Prints a table and the growth from 1 to 4 ranks; writes bench/results/ranks.json.
# Usage: bash bench/bench_ranks.sh [--quick]    (--quick: coarse, M 0.5, 1 and 4 ranks, a check of the
# script that leaves bench/results alone; the full run ~8 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels="medium fine"
machs="0.5 0.8"
ranks="1 2 4 8 16"
out=bench/results/ranks.json
if [ "${1:-}" = "--quick" ]; then levels="coarse"; machs="0.5"; ranks="1 4"; out=$work/ranks.json; fi
for pc in bilu0 multilevel; do
  sed -e "/^\[hopf\]/a preconditioner = \"$pc\"" "$case_shipped" >"$work/$pc.toml"
done
its() {  # the iterations of the summary's array $2 (krylov or gmres_full), as "a, b, c"
  awk -v key="\"$2\": [" 'index($0, key) { on = 1; next } on && /^  \]/ { on = 0 }
       on && /"iterations"/ { gsub(/[^0-9]/, ""); s = s (s == "" ? "" : ", ") $0 } END { print s }' "$1"
}
printf "%-5s %-7s %-10s %5s %16s %16s %18s\n" mach level precond ranks tfqmr gmres_full ubar
rows=()
for M in $machs; do
  for L in $levels; do
    for pc in bilu0 multilevel; do
      for n in $ranks; do
        d=$work/${pc}_${L}_${M}_$n
        mpirun -n "$n" "$hopf" export "$work/$pc.toml" --level "$L" --mach "$M" --out "$d" --overwrite >"$d.log" 2>&1 \
          || { echo "bench_ranks: hopf export $L M = $M ($pc, $n ranks) failed:" >&2; tail -3 "$d.log" >&2; exit 1; }
        f=$d/summary.json
        grep -q '"hopf_converged": true' "$f" || { echo "bench_ranks: the Hopf point did not converge ($L M = $M, $pc, $n ranks)" >&2; exit 1; }
        tf=$(its "$f" krylov); gm=$(its "$f" gmres_full); ub=$(jget "$f" ubar)
        printf "%-5s %-7s %-10s %5d %16s %16s %18.12f\n" "$M" "$L" "$pc" "$n" "$tf" "$gm" "$ub"
        rows+=("{\"mach\": $M, \"level\": \"$L\", \"preconditioner\": \"$pc\", \"ranks\": $n, \"tfqmr\": [$tf], \"gmres_full\": [$gm], \"ubar\": $ub}")
        echo "$M $L $pc $n ${tf//, / } ${gm//, / } $ub" >>"$work/runs.txt"
      done
    done
  done
done
# growth from 1 to 4 ranks (the issue's criterion), per case and tolerance; the spread of Ubar over the ranks
growth=$(awk '$4 == 1 { for (k = 5; k <= 10; ++k) one[$1 " " $2 " " $3, k] = $k }
              $4 == 4 { key = $1 " " $2 " " $3; printf "%s%s", (n++ ? ";" : ""), key;
                        for (k = 5; k <= 10; ++k) printf " %.3f", $k / one[key, k] }' "$work/runs.txt")
if [ -n "$growth" ]; then
  echo "   iterations on 4 ranks over 1 rank (TFQMR to 1e-2 / 1e-4 / 1e-6, then full GMRES):"
  echo "$growth" | tr ';' '\n' | sed 's/^/     /'
fi
spread=$(awk '{ key = $1 " " $2; if (!(key in lo) || $11 < lo[key]) lo[key] = $11; if (!(key in hi) || $11 > hi[key]) hi[key] = $11 }
              END { for (k in lo) { d = (hi[k] - lo[k]) / lo[k]; if (d > m) m = d } printf "%.2e", m }' "$work/runs.txt")
echo "   largest relative spread of Ubar over preconditioners and rank counts: $spread"
growth_json=$(echo "$growth" | tr ';' '\n' | awk 'NF { printf "%s{\"mach\": %s, \"level\": \"%s\", \"preconditioner\": \"%s\", \"tfqmr\": [%s, %s, %s], \"gmres_full\": [%s, %s, %s]}",
              (n++ ? ", " : ""), $1, $2, $3, $4, $5, $6, $7, $8, $9 }')
mkdir -p bench/results
cat >"$out" <<EOF
{"benchmark": "ranks", "case": "$case_shipped", "system": "Hopf Newton system at the converged point, b = system x ones, from x = 0",
 "tolerances": [1e-2, 1e-4, 1e-6], "machine": $(machine_json),
 "runs": [$(join "${rows[@]}")],
 "growth_1_to_4_ranks": [$growth_json],
 "ubar_relative_spread": $spread}
EOF
python3 -m json.tool "$out" >/dev/null || { echo "bench_ranks: $out is not valid JSON" >&2; exit 1; }
echo "wrote $out"
