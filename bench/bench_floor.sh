#!/usr/bin/env bash
# The floor under the Newton systems' Krylov iterations (issue 17): the iterations with the EXACT inverse of
# the paper's modified-order preconditioning matrix (Abar for A, the matrix BILU(0) and the multilevel cycle
# approximate), on the medium, fine and xfine grids, light case, M = 0.5 and 0.8. No approximation of Abar
# can do better, so the growth of these counts with the grid bounds what any preconditioner of Abar reaches.
# hopf export (2 ranks) writes the Jacobians and the Hopf system at the converged point; bench/floor.py
# factors them (SciPy's sparse LU) and counts full right-preconditioned GMRES iterations to 1e-2 / 1e-4 / 1e-6;
# beside them the multilevel cycle's own full GMRES iterations on the same system (hopf.preconditioner =
# multilevel in the exports: b = system x ones), the solver against the floor.
# Prints a table and writes bench/results/floor.json. Needs SciPy (apt-get install -y python3-scipy).
# Usage: bash bench/bench_floor.sh [--quick]    (--quick: coarse and medium at M 0.5, a check of the script that
# leaves bench/results alone; the full run ~13 min)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/bench_lib.sh
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" -c "import scipy" 2>/dev/null || { echo "bench_floor: needs SciPy: apt-get install -y python3-scipy" >&2; exit 2; }
levels="medium fine xfine"
machs="0.5 0.8"
out=bench/results/floor.json
if [ "${1:-}" = "--quick" ]; then levels="coarse medium"; machs="0.5"; out=$work/floor.json; fi
sed -e '/^\[hopf\]/a preconditioner = "multilevel"' "$case_shipped" >"$work/multilevel.toml"
dirs=()
for M in $machs; do
  for L in $levels; do
    d=$work/export_${L}_$M
    mpirun -n 2 "$hopf" export "$work/multilevel.toml" --level "$L" --mach "$M" --out "$d" --overwrite >"$d.log" 2>&1 \
      || { echo "bench_floor: hopf export $L M = $M failed:" >&2; tail -3 "$d.log" >&2; exit 1; }
    dirs+=("$d")
  done
done
mkdir -p bench/results
"$py" bench/floor.py "$out" "${dirs[@]}"
