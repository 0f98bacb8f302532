#!/usr/bin/env bash
# The transonic dip's discretisation noise (issue 47): the light-case boundary every 0.0025 in Mach over
# M 0.78-0.88 (41 points, `hopf sweep`, 2 ranks, the shipped case otherwise), with the paper's scheme
# (solver.shock_dissipation = 0), with the shock dissipation (k2 = 1, theta = 0.02: sd1) and with it and Osher's contact
# and sonic switches blended as well (contact_band = sonic_band = 0.05: smooth), on medium and fine (and xfine
# with --xfine). Per run: the roughness (RMS and largest normalised second difference of Ubar over the
# interior points, as ../shared/tools/roughness.py; also over M 0.78-0.85 alone, below the boundary's
# physical peak near M 0.855), the wall time, and each level's largest difference from the next finer
# level. Prints a table and writes bench/results/transonic.json (with the build it ran on).
# Usage: bash bench/bench_transonic.sh [--xfine | --quick]   (--quick: coarse, 5 points, a check of the script)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels="medium fine" mach=0.78:0.88:0.0025 out=bench/results/transonic.json
[ "${1:-}" = "--xfine" ] && levels="medium fine xfine"
[ "${1:-}" = "--quick" ] && levels="coarse" mach=0.80:0.81:0.0025 out=$work/transonic.json
sed -e '/^\[solver\]/a shock_dissipation = 0' "$case_shipped" >"$work/paper.toml"
sed -e '/^\[solver\]/a shock_dissipation = 1\nshock_sensor = 0.02' "$case_shipped" >"$work/sd1.toml"
sed -e '/^\[solver\]/a shock_dissipation = 1\nshock_sensor = 0.02\ncontact_band = 0.05\nsonic_band = 0.05' "$case_shipped" >"$work/smooth.toml"
# roughness FILE [MACH_MAX]: "rms largest points" of the converged points' Ubar up to MACH_MAX
roughness() {
  awk -F, -v mmax="${2:-9}" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["converged"] == 1 && $c["mach"] <= mmax + 1e-9 { n++; m[n] = $c["mach"]; u[n] = $c["ubar"] }
    END { for (i = 2; i < n; i++) { d = (u[i] - (u[i - 1] + u[i + 1]) / 2) / u[i]; s += d * d; if (d < 0) d = -d; if (d > w) w = d }
          printf "%.4f %.4f %d", 100 * sqrt(s / (n - 2)), 100 * w, n }' "$1"
}
# largest relative difference of Ubar between two boundaries at their common converged Mach numbers
maxdiff() {
  awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; f++; next }
    $c["converged"] == 1 { k = sprintf("%.5f", $c["mach"]); if (f == 1) a[k] = $c["ubar"]; else if (k in a) {
      d = ($c["ubar"] - a[k]) / $c["ubar"]; if (d < 0) d = -d; if (d > w) w = d } }
    END { printf "%.4f", 100 * w }' "$1" "$2"
}
echo "Transonic dip, light case, M $mach, 2 ranks: roughness of Ubar in % (rms / largest), all points and M <= 0.85"
printf "%-6s %-7s %6s | %8s %8s | %8s %8s | %9s | %s\n" scheme level points rms largest rms_085 lrg_085 wall_s \
  "max |diff| to next finer level, %"
rows=()
for s in paper sd1 smooth; do
  prev=""
  for L in $levels; do
    d=$work/${s}_$L
    t0=$(date +%s.%N)
    mpirun -n 2 "$hopf" sweep "$work/$s.toml" --level "$L" --mach "$mach" --out "$d" --overwrite >"$d.log" 2>&1 \
      || { echo "bench_transonic: $s sweep on $L failed" >&2; tail -3 "$d.log" >&2; exit 1; }
    wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    read -r rms lrg n <<<"$(roughness "$d/boundary.csv")"
    read -r rms5 lrg5 n5 <<<"$(roughness "$d/boundary.csv" 0.85)"
    diff=null
    [ -n "$prev" ] && diff=$(maxdiff "$prev/boundary.csv" "$d/boundary.csv")
    printf "%-6s %-7s %6d | %8s %8s | %8s %8s | %9s | %s\n" "$s" "$L" "$n" "$rms" "$lrg" "$rms5" "$lrg5" "$wall" \
      "$([ "$diff" = null ] && echo - || echo "$diff (to $L from the coarser)")"
    ubars=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } { printf "%s[%s, %s, %s]", (NR > 2 ? ", " : ""), $c["mach"], $c["ubar"], $c["converged"] }' "$d/boundary.csv")
    rows+=("{\"scheme\": \"$s\", \"level\": \"$L\", \"points\": $n, \"roughness_rms_pct\": $rms, \"roughness_largest_pct\": $lrg, \"roughness_rms_to_085_pct\": $rms5, \"roughness_largest_to_085_pct\": $lrg5, \"wall_s\": $wall, \"max_diff_from_coarser_level_pct\": $diff, \"mach_ubar_converged\": [$ubars]}")
    prev=$d
  done
done
build="{\"commit\": \"$(git rev-parse HEAD 2>/dev/null || echo unknown)\", \"dirty\": $([ -z "$(git status --porcelain --untracked-files=no 2>/dev/null)" ] && echo false || echo true)}"
mkdir -p "$(dirname "$out")"
echo "{\"benchmark\": \"transonic\", \"mach\": \"$mach\", \"ranks\": 2, \"build\": $build, \"machine\": $(machine_json), \"runs\": [$(join "${rows[@]}")]}" >"$out"
echo "wrote $out"
