#!/usr/bin/env bash
# The grid convergence band of `hopf sweep --levels` against a finer grid (docs/validation.md s15, "Error bands
# from three grids"): the light case with the shock dissipation (k2 = 1, theta 0.02), medium, fine and xfine at
# M 0.5, 0.8, 0.85 (2 ranks), then `hopf point --level xxfine` at the same Mach numbers; per Mach number the
# levels' Ubar, the extrapolate, the observed and formal order, the band and whether the xxfine point lies in it.
# Prints a table and writes bench/results/levels.json (with the build it ran on). About 30 minutes on 2 cores.
# Usage: bash bench/study_levels.sh [--quick]   (--quick: vcoarse, coarse, medium against fine at M 0.5, 0.8)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels=medium,fine,xfine check=xxfine mach=0.5,0.8,0.85 out=bench/results/levels.json
[ "${1:-}" = "--quick" ] && levels=vcoarse,coarse,medium check=fine mach=0.5,0.8 out=$work/levels.json
sed -e '/^\[solver\]/a shock_dissipation = 1\nshock_sensor = 0.02' "$case_shipped" >"$work/sd1.toml"
# the build as it starts (the commit it was built from, by the checkout)
build="{\"commit\": \"$(git rev-parse HEAD 2>/dev/null || echo unknown)\", \"dirty\": $([ -z "$(git status --porcelain --untracked-files=no 2>/dev/null)" ] && echo false || echo true)}"
t0=$(date +%s)
mpirun -n 2 "$hopf" sweep "$work/sd1.toml" --levels "$levels" --mach "$mach" --out "$work/levels" >"$work/levels.log" 2>&1 \
  || { echo "study_levels: sweep --levels failed" >&2; tail -3 "$work/levels.log" >&2; exit 1; }
levels_s=$(($(date +%s) - t0))
rows=()
printf "%-6s %s | %11s %7s %6s %23s | %-7s %11s %s\n" mach "$(tr , ' ' <<<"$levels")" extrapolate p p_formal band "$check" Ubar "in band"
for M in $(tr , ' ' <<<"$mach"); do
  t1=$(date +%s)
  mpirun -n 2 "$hopf" point "$work/sd1.toml" --level "$check" --mach "$M" --out "$work/p$M" >"$work/p$M.log" 2>&1 \
    || { echo "study_levels: $check point at M $M failed" >&2; tail -3 "$work/p$M.log" >&2; exit 1; }
  point_s=$(($(date +%s) - t1))
  u=$(jget "$work/p$M/summary.json" ubar)
  # a column of the convergence.csv row of this Mach number, by name
  col() { awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) k = i; next } ($1 - m) * ($1 - m) < 1e-18 { print $k }' m="$M" "$work/levels/convergence.csv"; }
  ext=$(col ubar_extrapolated) p=$(col observed_order) pf=$(col formal_order) lo=$(col ubar_low) hi=$(col ubar_high) kind=$(col convergence)
  inside=$(awk -v u="$u" -v a="$lo" -v b="$hi" 'BEGIN { print (u >= a && u <= b) ? "true" : "false" }')
  vals=""
  for L in $(tr , ' ' <<<"$levels"); do vals="$vals $(col "ubar_$L")"; done
  printf "%-6s%s | %11.6f %7.2f %6s %11.6f-%11.6f | %-7s %11.6f %s\n" "$M" "$(printf ' %.6f' $vals)" "$ext" "$p" "$pf" "$lo" "$hi" "$check" "$u" "$inside"
  rows+=("{\"mach\": $M, \"ubar_levels\": [$(join $vals)], \"extrapolated\": $ext, \"observed_order\": $p, \"formal_order\": $pf, \"low\": $lo, \"high\": $hi, \"convergence\": \"$kind\", \"check_ubar\": $u, \"check_in_band\": $inside, \"check_wall_s\": $point_s}")
done
mkdir -p "$(dirname "$out")"
echo "{\"benchmark\": \"levels\", \"levels\": \"$levels\", \"check_level\": \"$check\", \"ranks\": 2, \"levels_wall_s\": $levels_s, \"build\": $build, \"machine\": $(machine_json), \"points\": [$(join "${rows[@]}")]}" >"$out"
echo "wrote $out"
