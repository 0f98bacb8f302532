#!/usr/bin/env bash
# Sweep checkpoint/restart on the coarse grid: a sweep killed with SIGKILL after some points and
# restarted with --restart gives the same boundary as an uninterrupted run: Ubar to 1e-10 relative on
# the same number of ranks, to 1e-8 on a different one (measured: up to 2e-9); a kill during a checkpoint write leaves the previous
# checkpoint readable and the restart still ends with the same boundary.
set -u
hopf=$1; root=$2; mpiexec=${MPIEXEC:-mpiexec}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fails=0; passes=0
ok() { passes=$((passes + 1)); }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }
case=$root/cases/naca0012_light.toml
list=0.5,0.55,0.6,0.65,0.7
run() { "$hopf" sweep "$case" --level coarse --mach "$list" "$@" >>"$work/log" 2>&1; }

# mach,ubar of each line of two boundary.csv files agree to TOL relative (default 1e-10)
same_boundary() {
  awk -F, -v tol="${3:-1e-10}" 'NR == FNR { if (FNR > 1) u[$1] = $2; next }
           FNR > 1 { n++; if (!($1 in u)) { print "missing M = " $1; bad = 1; next }
                     d = $2 - u[$1]; if (d < 0) d = -d; if (d > tol * u[$1]) { print "M = " $1 ": " $2 " vs " u[$1]; bad = 1 } }
           END { if (n != length(u)) { print n " points vs " length(u); bad = 1 }; exit bad }' "$1" "$2"
}

# kill_after N DIR [extra args]: start a sweep, SIGKILL it once boundary.csv holds N points
kill_after() {
  local n=$1 dir=$2; shift 2
  run --out "$dir" "$@" &
  local pid=$! t=0
  while [ $t -lt 600 ]; do
    if [ -f "$dir/boundary.csv" ] && [ "$(($(wc -l <"$dir/boundary.csv") - 1))" -ge "$n" ]; then break; fi
    sleep 0.1; t=$((t + 1))
  done
  kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
}

run --out "$work/full" || bad "uninterrupted sweep failed"
[ "$(($(wc -l <"$work/full/boundary.csv") - 1))" -eq 5 ] && ok || bad "uninterrupted sweep: not 5 points"

# 1. killed after 2 points, restarted on the same rank count
kill_after 2 "$work/k1"
[ -f "$work/k1/checkpoint.h5" ] && ok || bad "no checkpoint after the kill"
run --out "$work/k1" --restart || bad "restart 1 failed"
same_boundary "$work/full/boundary.csv" "$work/k1/boundary.csv" && ok || bad "restart on 1 rank differs"
grep -q "restart after M = " "$work/log" && ok || bad "restart did not resume after the last point"

# 2. killed after 3 points, restarted on 2 ranks
kill_after 3 "$work/k2"
"$mpiexec" -n 2 "$hopf" sweep "$case" --level coarse --mach "$list" --out "$work/k2" --restart >>"$work/log" 2>&1 \
  || bad "restart on 2 ranks failed"
# on another rank count the steady state's round-off floor differs: measured up to 2e-9 relative
same_boundary "$work/full/boundary.csv" "$work/k2/boundary.csv" 1e-8 && ok || bad "restart on 2 ranks differs"

# 3. killed in the middle of the 3rd checkpoint write: the 2-point checkpoint survives
HOPF_KILL_DURING_CHECKPOINT=3 run --out "$work/k3"
[ -f "$work/k3/checkpoint.h5.tmp" ] && ok || bad "the kill did not happen during a checkpoint write"
"$hopf" sweep "$case" --level coarse --mach "$list" --out "$work/k3" --restart >"$work/k3.log" 2>&1 \
  || { bad "restart after a kill during the write failed"; tail -3 "$work/k3.log"; }
grep -q "(2 points in the checkpoint)" "$work/k3.log" && ok || bad "the previous (2-point) checkpoint was not the one read"
same_boundary "$work/full/boundary.csv" "$work/k3/boundary.csv" && ok || bad "restart after a torn write differs"

# 4. a checkpoint made with other settings is refused, and a corrupt one named
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 100\n[hopf]\nubar_start = 4.9\nomega_start = 0.21\n' >"$work/heavy.toml"
"$hopf" sweep "$work/heavy.toml" --level coarse --mach 0.75 --out "$work/full" --restart >"$work/o" 2>"$work/e"
[ $? -ne 0 ] && grep -q "other settings: structure" "$work/e" && ok || { bad "a checkpoint of another case was accepted"; cat "$work/e"; }
head -c 3000 "$work/full/checkpoint.h5" >"$work/cut.h5"; mkdir -p "$work/cut"; cp "$work/cut.h5" "$work/cut/checkpoint.h5"
"$hopf" sweep "$case" --level coarse --mach 0.75 --out "$work/cut" --restart >"$work/o" 2>"$work/e"
[ $? -ne 0 ] && grep -q "checkpoint" "$work/e" && [ "$(grep -c . "$work/e")" -eq 1 ] && ok || { bad "a truncated checkpoint was not reported in one line"; cat "$work/e"; }
echo "$passes passed, $fails failed"
[ $fails -eq 0 ]
