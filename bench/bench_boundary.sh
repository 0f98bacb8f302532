#!/usr/bin/env bash
# The light-case flutter boundary (the case file's Mach list, the shipped defaults) on the medium and
# fine grids, 2 ranks, one after the other (issue 17: fine under 5 minutes, every point converged, beside
# medium): wall time, points solved and converged, steady and Hopf seconds summed over the points, Newton
# steps. With --compare B2: the same sweeps with a second binary B2 (a baseline build) after each, and
# their boundaries' largest relative Ubar and omega differences. Prints a table and writes
# bench/results/boundary.json.
# Usage: bash bench/bench_boundary.sh [--quick] [--compare PATH_TO_OTHER_HOPF]   (--quick: coarse only)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
levels="medium fine"
other=""
while [ $# -gt 0 ]; do
  case $1 in
    --quick) levels="coarse" ;;
    --compare) other=$2; shift ;;
    *) echo "bench_boundary: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bins=("$hopf")
[ -n "$other" ] && bins+=("$other")
# sums over summary.json's points: KEY (numeric) and how many points have "converged": true
sum_points() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sum(p[sys.argv[2]] for p in d['points']))" "$1" "$2"; }
count_converged() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(sum(1 for p in d['points'] if p['converged']), len(d['points']))" "$1"; }
largest_difference() {  # boundary.csv A B COLUMN: the largest relative difference of COLUMN over matching Mach numbers
  python3 -c "
import csv, sys
a = {r['mach']: float(r[sys.argv[3]]) for r in csv.DictReader(open(sys.argv[1]))}
b = {r['mach']: float(r[sys.argv[3]]) for r in csv.DictReader(open(sys.argv[2]))}
assert a.keys() == b.keys(), 'the two boundaries have other Mach numbers'
print('%.1e' % max(abs(a[m] - b[m]) / abs(a[m]) for m in a))" "$1" "$2" "$3"
}
echo "Light-case boundary, shipped defaults, 2 ranks (times in s)"
printf "%-7s %-6s %8s %7s %9s %9s %7s\n" level binary wall points steady_s hopf_s newton
rows=()
for L in $levels; do
  results=()
  for k in "${!bins[@]}"; do
    b=${bins[$k]} tag=$([ "$k" -eq 0 ] && echo this || echo other)
    out=$work/${tag}_$L
    start=$(date +%s.%N)
    mpirun -n 2 "$b" sweep "$case_shipped" --level "$L" --out "$out" --overwrite >"$out.log" 2>&1 \
      || { echo "bench_boundary: the $L sweep ($b) failed" >&2; tail -3 "$out.log" >&2; exit 1; }
    wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    read -r conv n < <(count_converged "$out/summary.json")
    st=$(sum_points "$out/summary.json" steady_wall_s) hp=$(sum_points "$out/summary.json" hopf_wall_s)
    nw=$(sum_points "$out/summary.json" newton_iterations)
    printf "%-7s %-6s %8.1f %3d/%-3d %9.1f %9.1f %7d\n" "$L" "$tag" "$wall" "$conv" "$n" "$st" "$hp" "$nw"
    [ "$conv" -eq "$n" ] || echo "bench_boundary: $L ($tag): $((n - conv)) points not converged" >&2
    results+=("\"$tag\": {\"wall_s\": $wall, \"points\": $n, \"converged\": $conv, \"steady_s\": $st, \"hopf_s\": $hp, \"newton_steps\": $nw}")
  done
  diff=""
  if [ -n "$other" ]; then
    du=$(largest_difference "$work/this_$L/boundary.csv" "$work/other_$L/boundary.csv" ubar)
    dw=$(largest_difference "$work/this_$L/boundary.csv" "$work/other_$L/boundary.csv" omega)
    echo "  $L: boundaries differ by $du (Ubar), $dw (omega) at most"
    diff=", \"ubar_relative_difference\": $du, \"omega_relative_difference\": $dw"
  fi
  rows+=("{\"level\": \"$L\", $(join "${results[@]}")$diff}")
done
mkdir -p bench/results
echo "{\"benchmark\": \"boundary\", \"ranks\": 2, \"machine\": $(machine_json), \"levels\": [$(join "${rows[@]}")]}" \
  >bench/results/boundary.json
echo "wrote bench/results/boundary.json"
