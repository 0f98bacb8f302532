#!/usr/bin/env bash
# Sweep checkpoint/restart on the coarse grid: a sweep killed with SIGKILL after some points and
# restarted with --restart gives the same boundary as an uninterrupted run: Ubar to 1e-10 relative, on
# the same number of ranks (bitwise, in fact) and on a different one (two uninterrupted coarse sweeps on
# 1 and 2 ranks differ by 1.4e-13 at most, M = 0.5 to 0.95: the steady state's binary128 polish, README);
# a kill during a checkpoint write leaves the previous checkpoint readable and the restart still ends
# with the same boundary.
set -u
hopf=$1; root=$2; mpiexec=${MPIEXEC:-mpiexec}
source "$(dirname "$0")/harness.sh"
case=$root/cases/naca0012_light.toml
list=0.5,0.55,0.6,0.65,0.7
sweep=("$hopf" sweep "$case" --level coarse --mach "$list")
run() { "${sweep[@]}" "$@" >>"$work/log" 2>&1; }
# (a sweep to be killed is started as "${sweep[@]}" ... &, never through a shell function: $! would be
# the function's subshell, and SIGKILL to it would leave the sweep running)

# mach,ubar of each line of two boundary.csv files agree to TOL relative (default 1e-10)
same_boundary() {
  awk -F, -v tol="${3:-1e-10}" 'NR == FNR { if (FNR > 1) u[$1] = $2; next }
           FNR > 1 { n++; if (!($1 in u)) { print "missing M = " $1; bad = 1; next }
                     d = $2 - u[$1]; if (d < 0) d = -d; if (d > tol * u[$1]) { print "M = " $1 ": " $2 " vs " u[$1]; bad = 1 }
                     if (d / u[$1] > m) m = d / u[$1] }
           END { printf "  largest relative Ubar difference %.2e (tolerance %s)\n", m, tol
                 if (n != length(u)) { print n " points vs " length(u); bad = 1 }; exit bad }' "$1" "$2"
}

# kill_after N DIR [extra args]: start a sweep, SIGKILL it once boundary.csv holds N points
kill_after() {
  local n=$1 dir=$2; shift 2
  "${sweep[@]}" --out "$dir" "$@" >>"$work/log" 2>&1 &
  local pid=$! t=0
  while [ $t -lt 600 ]; do
    if [ -f "$dir/boundary.csv" ] && [ "$(($(wc -l <"$dir/boundary.csv") - 1))" -ge "$n" ]; then break; fi
    sleep 0.1; t=$((t + 1))
  done
  kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
  [ "$(($(wc -l <"$dir/boundary.csv") - 1))" -lt 5 ] && ok || bad "the sweep in $dir was not killed before it finished"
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
same_boundary "$work/full/boundary.csv" "$work/k2/boundary.csv" && ok || bad "restart on 2 ranks differs"

# 3. killed in the middle of the 3rd checkpoint write: the 2-point checkpoint survives
HOPF_KILL_DURING_CHECKPOINT=3 "${sweep[@]}" --out "$work/k3" >>"$work/log" 2>&1
[ -f "$work/k3/checkpoint.h5.tmp" ] && ok || bad "the kill did not happen during a checkpoint write"
"$hopf" sweep "$case" --level coarse --mach "$list" --out "$work/k3" --restart >"$work/k3.log" 2>&1 \
  || { bad "restart after a kill during the write failed"; tail -3 "$work/k3.log"; }
grep -q "(2 points in the checkpoint)" "$work/k3.log" && ok || bad "the previous (2-point) checkpoint was not the one read"
same_boundary "$work/full/boundary.csv" "$work/k3/boundary.csv" && ok || bad "restart after a torn write differs"

# 5. one sweep killed again and again at different moments, each time restarted with --restart: in the
#    first steady solve (nothing finished yet), during the 2nd checkpoint write of a run, at a time in
#    the middle of a point, right after a finished point; no finished point is ever lost and the final
#    boundary is the uninterrupted one
d=$work/k5; rows() { [ -f "$d/boundary.csv" ] && echo $(($(wc -l <"$d/boundary.csv") - 1)) || echo 0; }
resumed() {  # resumed WHAT N: the checkpoint the restart read held the N points finished before it
  local n; n=$(sed -n 's/.*(\([0-9]*\) points in the checkpoint).*/\1/p' "$work/k5.log" | tail -1)
  grep -q "holds no checkpoint yet" "$work/k5.log" && [ -z "$n" ] && n=0
  [ -n "$n" ] && [ "$n" -ge "$2" ] && ok || bad "restart $1 read ${n:-no} points, $2 were finished"
}
"${sweep[@]}" --out "$d" >"$work/k5.log" 2>&1 & pid=$!; sleep 0.4; kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
[ -f "$d/checkpoint.h5" ] && bad "killed at 0.4 s, yet a point was finished (too fast a machine for this test?)" || ok
n=$(rows); HOPF_KILL_DURING_CHECKPOINT=2 "${sweep[@]}" --out "$d" --restart >"$work/k5.log" 2>&1
resumed "after the kill in the first solve" "$n"
[ -f "$d/checkpoint.h5.tmp" ] && ok || bad "the 2nd checkpoint write of the restart was not interrupted"
# (the kill in mid-point waits for the restart's first line, then 0.3 s more: a fixed delay from the
#  start failed on a slow machine, where start-up alone took longer)
n=$(rows); "${sweep[@]}" --out "$d" --restart >"$work/k5.log" 2>&1 & pid=$!
t=0; while [ $t -lt 600 ] && ! grep -q "restart after M = " "$work/k5.log" 2>/dev/null; do sleep 0.1; t=$((t + 1)); done
sleep 0.3; kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
resumed "after the kill during the write" "$n"
n=$(rows); "${sweep[@]}" --out "$d" --restart >"$work/k5.log" 2>&1 & pid=$!  # killed as soon as one more point is finished
t=0; while [ $t -lt 6000 ] && [ "$(rows)" -le "$n" ]; do sleep 0.01; t=$((t + 1)); done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
resumed "after the timed kill" "$n"
n=$(rows); "${sweep[@]}" --out "$d" --restart >"$work/k5.log" 2>&1 || bad "the last restart failed"
resumed "after the kill right after a point" "$n"
same_boundary "$work/full/boundary.csv" "$d/boundary.csv" && ok || bad "the boundary after four kills differs"

# 4. a checkpoint made with other settings is refused, and a corrupt one named
printf '[flow]\nmach = 0.5\n[structure]\nmu_s = 100\n[hopf]\nubar_start = 4.9\nomega_start = 0.21\n' >"$work/heavy.toml"
"$hopf" sweep "$work/heavy.toml" --level coarse --mach 0.75 --out "$work/full" --restart >"$work/o" 2>"$work/e"
[ $? -ne 0 ] && grep -q "other settings: structure" "$work/e" && ok || { bad "a checkpoint of another case was accepted"; cat "$work/e"; }
# the incidence is a match key: the zero-incidence checkpoint is refused at 1 deg
"$hopf" sweep "$case" --level coarse --mach "$list" --alpha 1 --out "$work/full" --restart >"$work/o" 2>"$work/e"
[ $? -ne 0 ] && grep -q "other settings: flow.alpha_deg" "$work/e" && ok || { bad "a zero-incidence checkpoint was accepted at 1 deg"; cat "$work/e"; }
head -c 3000 "$work/full/checkpoint.h5" >"$work/cut.h5"; mkdir -p "$work/cut"; cp "$work/cut.h5" "$work/cut/checkpoint.h5"
"$hopf" sweep "$case" --level coarse --mach 0.75 --out "$work/cut" --restart >"$work/o" 2>"$work/e"
[ $? -ne 0 ] && grep -q "checkpoint" "$work/e" && [ "$(grep -c . "$work/e")" -eq 1 ] && ok || { bad "a truncated checkpoint was not reported in one line"; cat "$work/e"; }
# 5. at mean incidence (1 deg, the deflected equilibrium per point): a restart after two points gives the
# uninterrupted boundary, with the equilibrium's columns
inc=("$hopf" sweep "$case" --level vcoarse --alpha 1 --mach 0.5,0.55,0.6)
"${inc[@]}" --out "$work/incfull" >"$work/inc.log" 2>&1 || bad "the sweep at incidence failed"
"$hopf" sweep "$case" --level vcoarse --alpha 1 --mach 0.5,0.55 --out "$work/inc" >>"$work/inc.log" 2>&1
"${inc[@]}" --out "$work/inc" --restart >>"$work/inc.log" 2>&1 || bad "the restart at incidence failed"
same_boundary "$work/incfull/boundary.csv" "$work/inc/boundary.csv" && ok || bad "the restarted boundary at incidence differs"
head -1 "$work/inc/boundary.csv" | grep -q "equilibrium_alpha_deg,equilibrium_h" && [ "$(grep -c ',1,' "$work/inc/boundary.csv")" -eq 3 ] \
  && ok || { bad "boundary.csv at incidence"; cat "$work/inc/boundary.csv"; }
# 6. step halving: on coarse M 0.9 jumps (51% from M 0.88) and is retried at 0.89, 0.895, 0.8975; the
# converged M 0.9 point is solved once and, after each intermediate point, taken as it is where it no
# longer jumps; here it still does at the smallest step, so it is solved again from M 0.8975 (once: a
# point kept from before may lie on another branch, medium heavy M 0.83), then kept and flagged. Its Ubar
# is the one the same points solved as a list without halving give at M 0.9 (solved from M 0.8975), to 1e-8
sed 's/^max_ubar_jump = .*/max_ubar_jump = 10.0/' "$case" >"$work/nojump.toml"
"$hopf" sweep "$case" --level coarse --mach 0.85,0.88,0.9 --out "$work/halve" >"$work/halve.log" 2>&1 || bad "the halving sweep failed"
"$hopf" sweep "$work/nojump.toml" --level coarse --mach 0.85,0.88,0.89,0.895,0.8975,0.9 --out "$work/list" >"$work/list.log" 2>&1 \
  || bad "the listed sweep failed"
[ "$(grep -c "retrying at M" "$work/halve.log")" -eq 3 ] && [ "$(grep -c "the point solved before the intermediate ones" "$work/halve.log")" -eq 3 ] \
  && [ "$(grep -c "^sweep M = 0.9000: solved again from M = 0.8975's point" "$work/halve.log")" -eq 1 ] \
  && [ "$(grep -c "^sweep M = 0.9000: converged" "$work/halve.log")" -eq 1 ] && ok || { bad "the halving sweep's retries"; grep "sweep M" "$work/halve.log"; }
same_boundary "$work/list/boundary.csv" "$work/halve/boundary.csv" 1e-8 && ok || bad "the halving sweep differs from the listed points"
finish
