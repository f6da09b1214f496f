#!/bin/sh
# Builds the libFuzzer targets of test/fuzz with clang++ (-fsanitize=fuzzer,address,undefined -O1)
# and runs each for a bounded time. Exits non-zero if a target crashes, reports a sanitizer
# error or an invariant violation (the targets abort), or fails to build.
#
#   test/fuzz/run_fuzzers.sh [seconds per target, default 60] [build dir, default /tmp/mesh_gradation_fuzz]
#
# FUZZ_RUNS=N: N inputs per target with a fixed seed instead of a time limit, so that a run is
# the same on every machine (what CI uses: a time-limited run reaches new inputs, and may find a
# new bug, by chance).
#
# Needs clang++ and libFuzzer (Debian 12: apt-get install clang libclang-rt-14-dev), Eigen 3, CGAL, Boost,
# GMP and MPFR headers/libraries. CXX overrides the compiler.
set -eu
seconds=${1:-60}
build=${2:-/tmp/mesh_gradation_fuzz}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cxx=${CXX:-clang++}
mkdir -p "$build"
flags="-std=c++17 -g1 -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -DCGAL_NDEBUG"
includes="-I$root/include -I/usr/include/eigen3"
status=0
for target in fuzz_edge_law fuzz_medit_readers; do
  echo "== building $target"
  $cxx $flags $includes "$here/$target.cpp" -o "$build/$target" -lgmp -lmpfr
done
for target in fuzz_edge_law fuzz_medit_readers; do
  # The Medit target's declared-count inputs (fuzz_medit_readers.cpp) must
  # read with no allocation of 16 MB or more.
  case $target in
    fuzz_edge_law) corpus=corpus_edge_law; malloc_limit=1024 ;;
    fuzz_medit_readers) corpus=corpus_medit; malloc_limit=16 ;;
  esac
  # Work on a copy: new inputs found by this run do not land in the source tree.
  work="$build/$corpus"
  mkdir -p "$work" "$build/artifacts"
  cp "$here/$corpus"/* "$work"/
  if [ -n "${FUZZ_RUNS:-}" ]; then
    limit="-runs=$FUZZ_RUNS -seed=1"
    echo "== running $target on $FUZZ_RUNS inputs (seed 1)"
  else
    limit="-max_total_time=$seconds"
    echo "== running $target for $seconds s"
  fi
  if ! (cd "$build" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "./$target" $limit -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=$malloc_limit \
        -max_len=4096 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" "$work" \
        > "$build/$target.log" 2>&1); then
    echo "** $target FAILED; last lines of $build/$target.log:"
    tail -n 40 "$build/$target.log"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|^#[0-9]+ *DONE" "$build/$target.log" || true
done
exit $status
