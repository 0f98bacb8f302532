#!/usr/bin/env bash
# The error contract (README "Exit codes"; blocks/error.hpp, io/run_guard.hpp):
#  - each class of failure has its exit code and one line on stderr: a solve that fails (1), an internal
#    fault (3), bad input (2: tests/test_bad_input.sh for every option); the Python module raises the
#    documented classes;
#  - one writer per output folder: a second run refuses (exit 2, one line naming the holder) and leaves the
#    first alone; a folder whose holder was killed with SIGKILL is taken over, with a line that says so;
#  - SIGTERM to the ranks of a 2-rank coarse sweep and trace at five moments each (in the first point, right
#    after a finished point, in mid-point): exit 143 within 5 s, the last line of hopf names what is kept
#    and the command that continues; the restarted boundary equals an uninterrupted one to 1e-12;
#    SIGINT to a single process: exit 130.
set -u
hopf=$1; root=$2; python=${3:-}; module=${4:-}; mpiexec=${MPIEXEC:-mpiexec}
source "$(dirname "$0")/harness.sh"
light=$root/cases/naca0012_light.toml

# --- the classes and their exit codes
sed 's/^max_steps = 300/max_steps = 3/' "$light" >"$work/hard.toml"
grep -qx 'max_steps = 3' "$work/hard.toml" || bad "could not make the 3-step case (the light case's max_steps line changed?)"
for cmd in point steady; do
  "$hopf" $cmd "$work/hard.toml" --level vcoarse --out "$work/hard_$cmd" >/dev/null 2>"$work/err"; rc=$?
  [ $rc -eq 1 ] && [ "$(grep -c . "$work/err")" -eq 1 ] && grep -q "max_steps reached" "$work/err" && ok \
    || { bad "hopf $cmd with a steady state that does not converge: exit $rc (a failed solve is 1)"; cat "$work/err"; }
done
HOPF_INJECT_THROW=0:3 "$hopf" steady "$light" --level vcoarse --out "$work/internal" >/dev/null 2>"$work/err"; rc=$?
[ $rc -eq 3 ] && grep -q "internal error: injected fault" "$work/err" && ok \
  || { bad "an internal fault: exit $rc (expected 3)"; cat "$work/err"; }
"$hopf" point "$light" --level vcoarse --mach nan --out "$work/input" >/dev/null 2>"$work/err"; rc=$?
[ $rc -eq 2 ] && [ ! -e "$work/input" ] && ok || { bad "bad input: exit $rc, or the output folder was made"; cat "$work/err"; }

if [ -n "$module" ]; then  # built with the Python module
  PYTHONPATH=$module "$python" - >"$work/py" 2>&1 <<PY && ok || { bad "the Python exceptions"; cat "$work/py"; }
import hopf
assert issubclass(hopf.InputError, hopf.Error) and issubclass(hopf.InputError, ValueError)
assert issubclass(hopf.SolveError, hopf.Error) and not issubclass(hopf.SolveError, ValueError)
assert issubclass(hopf.Interrupted, hopf.Error) and issubclass(hopf.InternalError, hopf.Error)
try:
    hopf.point("$light", level="vcoarse", mach=float("nan"))
    raise SystemExit("mach nan accepted")
except hopf.InputError as e:
    assert "flow.mach" in str(e), e
try:
    hopf.point("$work/hard.toml", level="vcoarse")
    raise SystemExit("a steady state that does not converge gave a point")
except hopf.SolveError as e:
    assert "max_steps reached" in str(e), e
print("python ok")
PY
fi

# --- one writer per folder
rows() { [ -f "$1/boundary.csv" ] && echo $(($(wc -l <"$1/boundary.csv") - 1)) || echo 0; }
wait_for() {  # wait_for TEST: up to 120 s
  local t=0
  while ! eval "$1" && [ $t -lt 1200 ]; do sleep 0.1; t=$((t + 1)); done
}
"$mpiexec" -n 2 "$hopf" sweep "$light" --level coarse --mach 0.5:0.7:0.025 --out "$work/busy" >"$work/busy.log" 2>&1 & first=$!
wait_for '[ -s "$work/busy/.hopf.lock" ]'
"$hopf" sweep "$light" --level coarse --mach 0.5:0.7:0.025 --out "$work/busy" --restart >/dev/null 2>"$work/err"; rc=$?
[ $rc -eq 2 ] && [ "$(grep -c . "$work/err")" -eq 1 ] && grep -q "is in use by another run (host .*, process [0-9]*: mpirun -n 2 .*hopf sweep" "$work/err" \
  && ok || { bad "a second run into a busy folder: exit $rc"; cat "$work/err"; }
"$hopf" sweep "$light" --level coarse --mach 0.5 --out "$work/busy" --overwrite >/dev/null 2>"$work/err"; rc=$?
[ $rc -eq 2 ] && grep -q "is in use by another run" "$work/err" && ok || { bad "--overwrite of a busy folder: exit $rc"; cat "$work/err"; }
wait $first; rc=$?
[ $rc -eq 0 ] && [ "$(rows "$work/busy")" -eq 9 ] && [ ! -e "$work/busy/.hopf.lock" ] && ok \
  || { bad "the first run, beside the refused ones: exit $rc, $(rows "$work/busy") points, or its lock file left"; tail -3 "$work/busy.log"; }
"$hopf" sweep "$light" --level coarse --mach 0.5:0.7:0.025 --out "$work/dead" >/dev/null 2>&1 & pid=$!
wait_for '[ -s "$work/dead/.hopf.lock" ]'
kill -9 $pid; wait $pid 2>/dev/null
[ -e "$work/dead/.hopf.lock" ] && ok || bad "kill -9 removed the lock file (the takeover below tests nothing)"
"$hopf" sweep "$light" --level coarse --mach 0.5:0.7:0.025 --out "$work/dead" --restart >/dev/null 2>"$work/err"; rc=$?
[ $rc -eq 0 ] && grep -q "taking it over from a run that ended without releasing it (host .*, process $pid: " "$work/err" && ok \
  || { bad "a folder of a killed run was not taken over: exit $rc"; cat "$work/err"; }

# --- SIGTERM and SIGINT
# interrupt DIR N DELAY CMD...: start CMD on 2 ranks, wait until DIR/boundary.csv has N points, then DELAY s,
# SIGTERM to the ranks (as a batch system sends it); checks exit 143 within 5 s and the note; sets $again
# to the command it names
interrupt() {
  local dir=$1 n=$2 delay=$3; shift 3
  "$mpiexec" -n 2 "$@" >"$work/int.log" 2>&1 & local pid=$!
  wait_for "[ \$(rows '$dir') -ge $n ] || ! kill -0 $pid 2>/dev/null"
  sleep "$delay"
  local t0; t0=$(date +%s%N)
  pkill -TERM -P $pid; wait $pid; local rc=$?
  local took=$(( ($(date +%s%N) - t0) / 1000000 ))
  local note; note=$(grep "^hopf" "$work/int.log" | tail -1)
  again=$(sed -n 's/.*\(continue with\|run it again\): //p' <<<"$note")
  [ $rc -eq 143 ] && [ $took -lt 5000 ] && ok || { bad "SIGTERM after $n points (+$delay s): exit $rc in $took ms"; tail -3 "$work/int.log"; }
  case $note in
    "hopf: interrupted by SIGTERM; $dir/checkpoint.h5 keeps "*" continue with: mpirun -n 2 "*" --restart") ok ;;
    "hopf: interrupted by SIGTERM; nothing was written; run it again: "*|"hopf: interrupted by SIGTERM; $dir holds nothing complete"*) ok ;;
    *) bad "SIGTERM after $n points: the last line '$note'" ;;
  esac
  [ ! -e "$dir/.hopf.lock" ] && ok || bad "SIGTERM after $n points: the lock file is left"
}
# same CSV1 CSV2: the same Mach numbers, Ubar and omega to 1e-12 relative
same() {
  awk -F, 'NR == FNR { if (FNR > 1) { u[$1] = $2; w[$1] = $3 }; next }
           FNR > 1 { n++; if (!($1 in u)) { bad = 1; next }
                     for (k = 2; k <= 3; k++) { ref = k == 2 ? u[$1] : w[$1]; d = $k - ref; if (d < 0) d = -d
                                                if (d > 1e-12 * (ref < 0 ? -ref : ref)) bad = 1 } }
           END { exit bad || n != length(u) }' "$1" "$2"
}
run_again() { local cmd=${again#mpirun -n 2 }; eval "\"$mpiexec\" -n 2 $cmd" >>"$work/again.log" 2>&1; }

for kind in sweep trace; do
  if [ $kind = sweep ]; then cmd=("$hopf" sweep "$light" --level coarse --mach 0.5:0.7:0.025)
  else cmd=("$hopf" trace "$light" --level coarse --from 0.5 --to 0.7); fi
  "$mpiexec" -n 2 "${cmd[@]}" --out "$work/${kind}_full" >"$work/full.log" 2>&1 || { bad "uninterrupted $kind failed"; tail -3 "$work/full.log"; }
  d=$work/${kind}_int
  interrupt "$d" 0 0.5 "${cmd[@]}" --out "$d"                    # in the first point: nothing kept
  run() { interrupt "$d" "$1" "$2" "${cmd[@]}" --out "$d" --restart; }
  for moment in "1 0" "2 0.3" "4 0" "5 0.2"; do run $moment; done  # right after a point, in mid-point
  run_again || { bad "$kind: the command the last note named failed"; tail -3 "$work/again.log"; }
  same "$work/${kind}_full/boundary.csv" "$d/boundary.csv" && ok || bad "$kind: interrupted 5 times and restarted, the boundary differs"
done

"$hopf" sweep "$light" --level coarse --mach 0.5:0.7:0.025 --out "$work/sigint" >"$work/int.log" 2>&1 & pid=$!
wait_for "[ \$(rows '$work/sigint') -ge 2 ]"
sig=$(grep -E "^Sig(Blk|Ign|Cgt)" /proc/$pid/status 2>/dev/null | tr '\n' ' ')
kill -INT $pid; wait $pid; rc=$?
[ $rc -eq 130 ] || echo "  the process's signal masks before the SIGINT: $sig"
[ $rc -eq 130 ] && tail -1 "$work/int.log" | grep -q "^hopf: interrupted by SIGINT; .*checkpoint.h5 keeps .* continue with: .*--restart$" && ok \
  || { bad "SIGINT: exit $rc"; tail -2 "$work/int.log"; }
finish
