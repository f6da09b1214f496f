#!/bin/bash
# Builds compare_versions: this checkout's headers against an older one's.
#   git worktree add /tmp/base <rev>
#   bash benchmark/compare_versions/build.sh /tmp/base /tmp/compare_versions
#   /tmp/compare_versions 100 10       # the 1M cube, 10 alternating runs
# Flags as CMake's Release build of the benchmarks (TBB, GMP, -O3).
set -euo pipefail
old=$1
out=${2:-compare_versions}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
tmp=$(mktemp -d)
flags="-DBOOST_ALL_NO_LIB -DCGAL_LINKED_WITH_TBB -DCGAL_USE_GMPXX=1 -DNOMINMAX -O3 -DNDEBUG -frounding-math -std=c++17
       -isystem /usr/include/eigen3 -I$repo/examples/Mesh_gradation"
c++ $flags -DOLD_VERSION -I"$old/include" -c "$here/calls.cpp" -o "$tmp/old.o" &
old_job=$!
c++ $flags -I"$repo/include" -c "$here/calls.cpp" -o "$tmp/new.o"
c++ $flags -I"$repo/include" -c "$here/main.cpp" -o "$tmp/main.o"
wait $old_job
c++ "$tmp/old.o" "$tmp/new.o" "$tmp/main.o" -o "$out" -ltbb -lgmpxx -lmpfr -lgmp
rm -rf "$tmp"
