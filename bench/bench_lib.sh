# Shared by the shell benchmarks (sourced from the repository root): the hopf binary, MPI as root,
# a scratch folder removed at exit, and jget FILE KEY (the first numeric "KEY": value of a summary.json).
# $case is the shipped light case with both preconditioners pinned to BILU(0), the one behind the figures
# in bench/README.md unless a benchmark says otherwise (the default, auto, takes the multilevel cycle from
# 32768 cells: xfine and finer); $case_shipped is the file itself.
hopf=build/hopf
case_shipped=cases/naca0012_light.toml
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -x "$hopf" ] || { echo "$(basename "$0"): build first (bash cases/setup)" >&2; exit 2; }
case=$work/naca0012_light_bilu0.toml
sed -e '/^\[solver\]/a preconditioner = "bilu0"' -e '/^\[hopf\]/a preconditioner = "bilu0"' "$case_shipped" >"$case"
jget() { sed -n "s/^ *\"$2\": \([-0-9.eE+]*\),\{0,1\}$/\1/p" "$1" | head -1; }
join() { local IFS=,; echo "$*"; }
# slope XCOL YCOL: the least-squares slope of log(column YCOL) against log(column XCOL) over stdin's rows
# (a fitted exponent, "%.3f"; null below two rows)
slope() {
  awk -v xc="$1" -v yc="$2" '{ x = log($xc); y = log($yc); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
    END { if (n < 2) print "null"; else printf "%.3f", (n * sxy - sx * sy) / (n * sxx - sx * sx) }'
}
machine_json() { echo "{\"nproc\": $(nproc), \"cpu_model\": \"$(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1)\"}"; }
