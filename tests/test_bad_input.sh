#!/usr/bin/env bash
# Every kind of bad input of issue 8, through `hopf sweep` (the command that reads the most): each gives a
# non-zero exit, exactly one line on stderr naming the file / key / value, and leaves the results of an
# earlier sweep in the output folder byte for byte unchanged, even with --overwrite or --restart.
# Then the faults of a running job on 2 ranks: an error on one rank only ends the whole job promptly.
set -u
hopf=$1; root=$2
source "$(dirname "$0")/harness.sh"
light=$root/cases/naca0012_light.toml
res=$work/res

# An earlier, finished sweep: its files must survive every bad run below.
"$hopf" sweep "$light" --level vcoarse --mach 0.5,0.55 --out "$res" >"$work/log" 2>&1 \
  || { bad "the reference sweep failed"; tail -3 "$work/log"; }
for f in boundary.csv boundary.png summary.json checkpoint.h5; do [ -s "$res/$f" ] || bad "reference sweep lacks $f"; done
snapshot() { (cd "$res" && find . -type f | sort | xargs sha256sum); }
before=$(snapshot)

# expect NAME PATTERN ARGS...: hopf sweep ARGS fails with one stderr line matching PATTERN (fixed string)
expect() {
  local name=$1 pattern=$2; shift 2
  "$hopf" sweep "$@" >"$work/out" 2>"$work/err"; local rc=$?
  local lines; lines=$(grep -c . "$work/err")
  if [ $rc -eq 0 ]; then bad "$name: exit 0"; return; fi
  if [ $rc -ne 2 ]; then bad "$name: exit $rc (bad input is exit 2)"; cat "$work/err"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines stderr lines:"; cat "$work/err"; return; fi
  if ! grep -qF -- "$pattern" "$work/err"; then bad "$name: stderr lacks '$pattern':"; cat "$work/err"; return; fi
  local now; now=$(snapshot)
  [ "$now" = "$before" ] || { bad "$name: the earlier results changed"; return; }
  ok
}
# case FILE CONTENT: a case file in the work folder
mk() { printf "$2" >"$work/$1"; }
base='[flow]\nmach = 0.5\n[structure]\nmu_s = 10\n'

# --- the case file
mk malformed.toml '[flow\nmach = 0.5\n'
mk unknown.toml "${base}speed = 3\n"
mk type.toml '[flow]\nmach = "fast"\n[structure]\nmu_s = 10\n'
mk missing.toml '[flow]\nmach = 0.5\n'
mk mu.toml '[flow]\nmach = 0.5\n[structure]\nmu_s = -10\n'
mk ra0.toml "${base}r_alpha = 0\n"
mk raneg.toml "${base}r_alpha = -0.5\n"
mk mach0.toml "${base}[sweep]\nmach = [0.0, 0.5]\n"
mk mach1.toml "${base}[sweep]\nmach = [0.5, 1.0]\n"
mk machempty.toml "${base}[sweep]\nmach = []\n"
mk machdown.toml "${base}[sweep]\nmach = [0.6, 0.5]\n"
mk level.toml "${base}[mesh]\nlevel = \"ultra\"\n"
mk nan.toml '[flow]\nmach = nan\n[structure]\nmu_s = 10\n'
for o in "--overwrite" "--restart"; do
  expect "malformed TOML $o" "case file '$work/malformed.toml': line 1, column 6: malformed TOML" "$work/malformed.toml" --out "$res" $o
  expect "unknown key $o" "structure.speed: unknown key" "$work/unknown.toml" --out "$res" $o
done
expect "wrong type" "flow.mach: expected a number, got a string" "$work/type.toml" --out "$res" --overwrite
expect "missing key" "structure.mu_s: required key is missing" "$work/missing.toml" --out "$res" --overwrite
expect "negative mass ratio" "structure.mu_s = -10" "$work/mu.toml" --out "$res" --overwrite
expect "r_alpha = 0" "structure.r_alpha = 0" "$work/ra0.toml" --out "$res" --overwrite
expect "r_alpha < 0" "structure.r_alpha = -0.5" "$work/raneg.toml" --out "$res" --overwrite
expect "sweep Mach 0 (case file)" "Mach list: 0 is outside (0, 1)" "$work/mach0.toml" --out "$res" --overwrite
expect "sweep Mach 1 (case file)" "Mach list: 1 is outside (0, 1)" "$work/mach1.toml" --out "$res" --overwrite
expect "empty Mach list (case file)" "Mach list is empty" "$work/machempty.toml" --out "$res" --overwrite
expect "decreasing Mach list (case file)" "must increase, but 0.5 follows 0.6" "$work/machdown.toml" --out "$res" --overwrite
expect "unknown level (case file)" "unknown grid level 'ultra'" "$work/level.toml" --out "$res" --overwrite
expect "Mach nan" "flow.mach = nan" "$work/nan.toml" --out "$res" --overwrite
expect "no case file" "no such file" "$work/none.toml" --out "$res" --overwrite
# --- the command line
expect "sweep Mach 0" "Mach list: 0 is outside (0, 1)" "$light" --mach 0,0.5 --out "$res" --overwrite
expect "sweep Mach -0.1" "Mach list: -0.1 is outside (0, 1)" "$light" --mach=-0.1,0.5 --out "$res" --overwrite
expect "sweep Mach 1" "Mach list: 1 is outside (0, 1)" "$light" --mach 0.9,1.0 --out "$res" --overwrite
expect "sweep Mach range past 1" "Mach list: " "$light" --mach 0.8:1.2:0.1 --out "$res" --overwrite
expect "empty Mach list" "Mach list is empty" "$light" --mach "" --out "$res" --overwrite
expect "decreasing Mach list" "must increase, but 0.5 follows 0.6" "$light" --mach 0.6,0.5 --out "$res" --overwrite
expect "Mach list not numbers" "'abc' is not a number" "$light" --mach 0.5,abc --out "$res" --overwrite
expect "unknown level" "unknown grid level 'ultra'" "$light" --level ultra --out "$res" --overwrite

# --- the grid file
"$hopf" mesh "$light" --level vcoarse --out "$work/mesh" >/dev/null 2>&1 || bad "mesh run failed"
grid=$work/mesh/grid.xyz
head -c 2000 "$grid" >"$work/trunc.xyz"
# a folded cell: the x of block 2's point 30 (on its second grid line) moved 10 chords downstream
awk 'NR <= 4 { print; next } { for (k = 1; k <= NF; ++k) { ++n; if (n == 90 + 30) $k = $k + 10; } print }' "$grid" >"$work/folded.xyz"
for g in trunc folded missing; do mk "$g.toml" "${base}[mesh]\nplot3d = \"$g.xyz\"\nlevel = \"vcoarse\"\n"; done
expect "missing Plot3D" "Plot3D file '$work/missing.xyz': cannot open it" "$work/missing.toml" --out "$res" --overwrite
expect "truncated Plot3D" "Plot3D file '$work/trunc.xyz': truncated or malformed" "$work/trunc.toml" --out "$res" --overwrite
expect "folded cell" "without folded cells" "$work/folded.toml" --out "$res" --overwrite

# --- the checkpoint (--restart in the reference folder)
heavy=$root/cases/naca0012_heavy.toml
expect "checkpoint of another case" "other settings: structure" "$heavy" --level vcoarse --mach 0.5,0.6 --out "$res" --restart
expect "checkpoint of another grid" "other settings: mesh.level" "$light" --level coarse --mach 0.5,0.6 --out "$res" --restart
sed 's/^\[flow\]/[flow]\nfarfield_vortex = true/' "$light" >"$work/vortex.toml"
expect "checkpoint without the far-field vortex" "other settings: flow.farfield_vortex there is 'false', here 'true'" \
  "$work/vortex.toml" --level vcoarse --mach 0.5,0.6 --out "$res" --restart
mkdir -p "$work/ck"
corrupt() {  # corrupt NAME: a copy of the reference checkpoint, broken as NAME says, in $work/ck
  cp "$res/checkpoint.h5" "$work/ck/checkpoint.h5"; chmod u+w "$work/ck/checkpoint.h5"
  local size; size=$(stat -c %s "$work/ck/checkpoint.h5")
  case $1 in
    truncated) truncate -s $((size / 2)) "$work/ck/checkpoint.h5" ;;
    header)    printf 'garbage!' | dd of="$work/ck/checkpoint.h5" bs=1 seek=0 conv=notrunc 2>/dev/null ;;
    zeros)     dd if=/dev/zero of="$work/ck/checkpoint.h5" bs=1 count=64 seek=$((size * 2 / 3)) conv=notrunc 2>/dev/null ;;
    empty)     : >"$work/ck/checkpoint.h5" ;;
  esac
  ck_before=$(sha256sum "$work/ck/checkpoint.h5")
}
for kind in truncated header zeros empty; do
  corrupt $kind
  "$hopf" sweep "$light" --level vcoarse --mach 0.5,0.55,0.6 --out "$work/ck" --restart >"$work/out" 2>"$work/err"; rc=$?
  if [ $rc -ne 0 ] && [ $rc -le 2 ] && [ "$(grep -c . "$work/err")" -eq 1 ] && grep -qF "checkpoint '$work/ck/checkpoint.h5'" "$work/err" \
     && [ "$(sha256sum "$work/ck/checkpoint.h5")" = "$ck_before" ]; then ok
  else bad "$kind checkpoint: exit $rc, or not one line naming it, or the file changed:"; cat "$work/err"; fi
done

# --- every numeric option of every command: non-finite or out of range gives exit 2 and one line naming it
expect_option() {  # COMMAND OPTION VALUE [ARGS...]
  local cmd=$1 opt=$2 value=$3; shift 3
  "$hopf" "$cmd" "$light" --level vcoarse "$opt=$value" "$@" --out "$work/opt" >"$work/out" 2>"$work/err"; local rc=$?
  if [ $rc -ne 2 ] || [ "$(grep -c . "$work/err")" -ne 1 ] || ! grep -qF -- "$opt" "$work/err" || ! grep -qiF -- "$value" "$work/err" \
     || [ -e "$work/opt" ]; then
    bad "hopf $cmd $opt=$value: exit $rc, or not one line naming the option and the value, or output written:"; cat "$work/err"
  else ok; fi
}
# (each value once per option and command: every start of hopf costs an MPI initialisation)
for cmd in steady point spectrum export march; do
  extra=(); [ $cmd = spectrum ] && extra=(--ubar 1.6); [ $cmd = march ] && extra=(--ubar 1.6)
  for v in nan inf 5; do expect_option $cmd --mach $v "${extra[@]}"; done
done
for v in nan -inf 30; do expect_option steady --alpha $v; done
for cmd in spectrum export march; do for v in nan -1; do expect_option $cmd --ubar $v; done; done
for v in inf 0; do expect_option spectrum --shift $v --ubar 1.6; done
for v in nan 0; do expect_option spectrum --count $v --ubar 1.6; done
for v in nan -inf 0; do expect_option march --dt $v --ubar 1.6; done
for v in nan 1 2.5; do expect_option march --cycles $v --ubar 1.6; done
for v in nan -1; do expect_option march --omega $v --ubar 1.6; done
for v in nan 0.5; do expect_option march --margin $v --check "$res/boundary.csv"; done
for v in inf 0.5,nan 0.5:inf:0.1; do expect_option sweep --mach $v; done

# --- the output folder
: >"$work/plainfile"
expect "output folder under a file" "output folder '$work/plainfile/out': cannot create it" "$light" --level vcoarse --mach 0.5 --out "$work/plainfile/out"
expect "output folder is a file" "output folder '$work/plainfile': cannot create it" "$light" --level vcoarse --mach 0.5 --out "$work/plainfile"
expect "results there, no --overwrite" "already holds results (summary.json)" "$light" --level vcoarse --mach 0.5,0.55 --out "$res"

# --- faults of a running job on 2 ranks
if [ -n "${MPIEXEC:-}" ]; then
  # an exception on rank 1 only, in its 8th residual: rank 0 is left in a collective; the job still ends
  # within seconds, exit non-zero, with rank 1's message
  start=$(date +%s)
  HOPF_INJECT_THROW=1:8 timeout 120 "$MPIEXEC" -n 2 -x HOPF_INJECT_THROW "$hopf" steady "$light" --level coarse \
    --out "$work/throw" >"$work/log" 2>&1; rc=$?
  took=$(( $(date +%s) - start ))
  [ $rc -ne 0 ] && [ $rc -ne 124 ] && ok || { bad "fault on rank 1: exit $rc"; tail -3 "$work/log"; }
  [ $took -lt 30 ] && ok || bad "fault on rank 1: the job took $took s to end"
  grep -q "rank 1 of 2: internal error: injected fault" "$work/log" && ok || { bad "fault on rank 1: no message naming it"; tail -3 "$work/log"; }
  # the checkpoint cannot be written (rank 0 only writes it): every rank stops, one message, no hang
  mkdir -p "$work/nock/checkpoint.h5.tmp/x"
  timeout 120 "$MPIEXEC" -n 2 "$hopf" sweep "$light" --level vcoarse --mach 0.5,0.55 --out "$work/nock" >"$work/log" 2>&1; rc=$?
  [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "checkpoint '.*checkpoint.h5.tmp': cannot create it" "$work/log" && ok \
    || { bad "unwritable checkpoint on 2 ranks: exit $rc"; tail -3 "$work/log"; }
fi
finish
