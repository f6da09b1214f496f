#!/usr/bin/env bash
# The figures of benchmark/README.md's distributed table: bench_distributed for
# 1, 2 and 4 processes on the 8M-vertex cube (sizes, a point feature), the 1M
# cube (rotated ellipsoids) and, if its cache exists, the Mesh_3 elephant.
#
# Usage: run_distributed_benchmark.sh BENCH_DISTRIBUTED [ELEPHANT_EDGES_FILE] [REPEATS]
set -euo pipefail
bench=$1
elephant=${2:-}
repeats=${3:-3}
# Open MPI: more processes than cores, as root, without ssh (one machine).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent=false
run() { for p in 1 2 4; do mpiexec --oversubscribe -n "$p" "$bench" "$@" --repeats "$repeats"; done; }
run --cube 200 --field sizes
run --cube 200 --field feature
run --cube 100 --field ellipsoids
if [ -n "$elephant" ] && [ -f "$elephant" ]; then
  run --edges "$elephant" --field sizes
  run --edges "$elephant" --field ellipsoids
fi
