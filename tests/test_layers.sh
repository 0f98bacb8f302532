#!/usr/bin/env bash
# The include check (src/check_layers.cmake, run at every build): the tree passes; a copy with one
# include pointing up the layers (physics including the flutter library) fails, naming the file.
set -u
cmake=$1; root=$2
source "$(dirname "$0")/harness.sh"
"$cmake" -DROOT="$root" -P "$root/src/check_layers.cmake" >"$work/log" 2>&1 && ok || { bad "the tree fails the check"; cat "$work/log"; }
mkdir -p "$work/tree"
cp -r "$root/src" "$root/blocks" "$root/mpi" "$root/io" "$root/cases" "$work/tree/"
printf '#include "src/flutter/model.hpp"\n' >>"$work/tree/src/discretisation/euler.hpp"
if "$cmake" -DROOT="$work/tree" -P "$root/src/check_layers.cmake" >"$work/log" 2>&1; then bad "a wrong-way include passed"
else grep -q 'src/discretisation/euler.hpp: #include "src/flutter/model.hpp"' "$work/log" && ok || { bad "the error does not name it"; cat "$work/log"; }; fi
finish
