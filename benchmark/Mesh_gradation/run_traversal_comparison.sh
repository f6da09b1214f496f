#!/bin/sh
# Copyright (c) 2026 The Mesh_gradation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Compares two builds of bench_traversal (an old and a new version of the
# headers) on the same cases, in alternating processes (old, new, new, old,
# ...: a drift of the machine's load hits both), and prints one table: per case
# the median of the processes' medians, old over new, and both versions'
# visits per edge, ns per visit, extra memory and result checksums.
#
# Usage: benchmark/run_traversal_comparison.sh OLD NEW [options]
#   OLD, NEW        a build folder (its benchmark/Mesh_gradation/bench_traversal) or the program itself
#   --processes P   processes per version and case (default 3)
#   --runs R        calls per process (default 1): each process prints the median of its R
#   --cases FILE    one case a line, as bench_traversal options (one mesh a line is best);
#                   blank lines and lines starting with # are skipped
#   --quick         small cases only (cube:40, delaunay:100000), to try the script
#   --cache DIR     where the Delaunay and Mesh_3 meshes are kept (default ./bench_traversal_cache);
#                   both versions then grade the same mesh
#   --raw FILE      also keep every process's output in FILE
# Run it from the repository's root (the Mesh_3 case reads data/elephant.off).
# One process runs at a time; each case line is run by P processes of each
# version in turn. On a shared machine compare the CPU columns: the wall times
# count the waiting for a core.

set -eu

usage() {
  sed -n '11,24p' "$0" >&2
  exit 2
}

program() {
  if [ -f "$1" ] && [ -x "$1" ]; then
    echo "$1"
  elif [ -x "$1/benchmark/Mesh_gradation/bench_traversal" ]; then
    echo "$1/benchmark/Mesh_gradation/bench_traversal"
  elif [ -x "$1/benchmark/bench_traversal" ]; then  # a build of an older checkout
    echo "$1/benchmark/bench_traversal"
  else
    echo "run_traversal_comparison.sh: no bench_traversal in $1 (build the target bench_traversal)" >&2
    exit 2
  fi
}

[ $# -ge 2 ] || usage
OLD=$(program "$1")
NEW=$(program "$2")
shift 2
PROCESSES=3
RUNS=1
CASES=
QUICK=0
CACHE=./bench_traversal_cache
RAW=
while [ $# -gt 0 ]; do
  case "$1" in
    --processes) PROCESSES=$2; shift 2 ;;
    --runs) RUNS=$2; shift 2 ;;
    --cases) CASES=$2; shift 2 ;;
    --quick) QUICK=1; shift ;;
    --cache) CACHE=$2; shift 2 ;;
    --raw) RAW=$2; shift 2 ;;
    *) usage ;;
  esac
done
mkdir -p "$CACHE"

# The cases of issue 31's table (the Mesh_3 elephant: about 1.3M vertices).
default_cases() {
  if [ "$QUICK" = 1 ]; then
    cat <<EOF
--mesh cube:40 --fields ex1rot,ellipsoids,shell --laws seed,physical --threads 1
--mesh delaunay:100000 --fields ex1rot,ellipsoids --laws seed --threads 1,1p,2
EOF
  else
    cat <<EOF
--mesh cube:40 --fields ex1rot,ellipsoids,shell --laws seed,physical --threads 1
--mesh cube:60 --fields ex1rot,ellipsoids,shell --laws seed,physical --threads 1
--mesh cube:100 --fields ex1rot,ellipsoids,shell --laws seed --threads 1
--mesh cube:100 --fields ex1rot,shell --laws physical --threads 1
--mesh cube:100 --fields ellipsoids --laws physical --threads 1
--mesh delaunay:100000 --fields ex1rot,ellipsoids --laws seed --threads 1,1p,2
--mesh delaunay:1000000 --fields ex1rot,ellipsoids --laws seed --threads 1,1p,2
--mesh mesh3:data/elephant.off:0.0022 --fields ex1rot --laws seed --threads 1
EOF
  fi
}

OUT=$(mktemp)
trap 'rm -f "$OUT" "$OUT.cases"' EXIT
if [ -n "$CASES" ]; then
  grep -v '^[[:space:]]*\(#\|$\)' "$CASES" > "$OUT.cases"
else
  default_cases > "$OUT.cases"
fi

echo "old: $OLD"
echo "new: $NEW"
echo "$PROCESSES processes per version and case, $RUNS calls each; cache $CACHE"
while IFS= read -r CASE; do
  p=1
  while [ "$p" -le "$PROCESSES" ]; do
    # Old first in odd rounds, new first in even ones.
    if [ $((p % 2)) = 1 ]; then ORDER="old new"; else ORDER="new old"; fi
    for side in $ORDER; do
      if [ "$side" = old ]; then BIN=$OLD; else BIN=$NEW; fi
      echo "$(date -u +%H:%M:%S) $side $p/$PROCESSES: $CASE" >&2
      # shellcheck disable=SC2086 # the case is a list of options
      "$BIN" $CASE --runs "$RUNS" --cache "$CACHE" --no-header > "$OUT.one" 2>&1 || \
        echo "  (exit status $?: a run did not converge, runs differ, or an error; see the rows)" >&2
      [ -z "$RAW" ] || { echo "## $side $p: $CASE"; cat "$OUT.one"; } >> "$RAW"
      grep '^| ' "$OUT.one" | sed "s/^/$side /" >> "$OUT"
    done
    p=$((p + 1))
  done
done < "$OUT.cases"
rm -f "$OUT.one"

# Rows: "side | mesh | vertices | edges | field | law | threads | median s (min-max) | CPU s
#        | visits/edge | ns/visit (CPU) | modified | converged | B/vertex | B/edge | checksum |"
awk -F'|' '
function trim(s) { gsub(/^ +| +$/, "", s); return s }
function median(list,    n, a, i, j, t) {
  n = split(list, a, " ")
  for(i = 2; i <= n; ++i) for(j = i; j > 1 && a[j - 1] + 0 > a[j] + 0; --j) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
  return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
}
{
  split($1, s, " "); side = s[1]
  key = trim($2) SUBSEP trim($5) SUBSEP trim($6) SUBSEP trim($7)
  if(!(key in seen)) { seen[key] = 1; order[++count] = key }
  split(trim($8), t, " ")
  wall[side, key] = wall[side, key] " " t[1]
  cpu[side, key] = cpu[side, key] " " trim($9)
  visits[side, key] = trim($10); ns[side, key] = ns[side, key] " " trim($11); bytes[side, key] = trim($14)
  if(trim($13) != "yes") bad[side, key] = 1
  sum = trim($16)
  if((side, key) in hash && hash[side, key] != sum) differ[side, key] = 1
  hash[side, key] = sum
  # The parallel call (threads 1p, 2, ...) gives one result whatever the threads; the
  # sequential one (threads 1) may give another.
  group = trim($2) SUBSEP trim($5) SUBSEP trim($6)
  if(trim($7) != "1") {
    if((side, group) in ghash && ghash[side, group] != sum) gdiffer[side, group] = 1
    ghash[side, group] = sum
  }
}
END {
  print "Medians over the processes of each process median; CPU: processor time of all threads."
  print ""
  print "| mesh | field | law | threads | wall s old / new | old/new | CPU s old / new | **old/new (CPU)** | visits/edge old / new | ns/visit (CPU) old / new | extra B/vertex old / new | checksum old / new |"
  print "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for(i = 1; i <= count; ++i) {
    key = order[i]; split(key, k, SUBSEP)
    group = k[1] SUBSEP k[2] SUBSEP k[3]
    wo = (("old", key) in wall) ? median(wall["old", key]) : 0
    wn = (("new", key) in wall) ? median(wall["new", key]) : 0
    co = (("old", key) in cpu) ? median(cpu["old", key]) : 0
    cn = (("new", key) in cpu) ? median(cpu["new", key]) : 0
    no = (("old", key) in ns) ? median(ns["old", key]) : 0
    nn = (("new", key) in ns) ? median(ns["new", key]) : 0
    note = ""
    if(("old", key) in differ) note = note " old processes differ;"
    if(("new", key) in differ) note = note " new processes differ;"
    if(k[4] != "1" && ("old", group) in gdiffer) note = note " old parallel differs across threads;"
    if(k[4] != "1" && ("new", group) in gdiffer) note = note " new parallel differs across threads;"
    if(("old", key) in bad || ("new", key) in bad) note = note " NOT CONVERGED;"
    printf "| %s | %s | %s | %s | %.4g / %.4g | %.2f | %.4g / %.4g | **%.2f** | %s / %s | %.0f / %.0f | %s / %s | %s / %s%s |\n",
      k[1], k[2], k[3], k[4], wo, wn, (wn > 0 ? wo / wn : 0), co, cn, (cn > 0 ? co / cn : 0),
      visits["old", key], visits["new", key], no, nn, bytes["old", key], bytes["new", key],
      substr(hash["old", key], 1, 8), substr(hash["new", key], 1, 8), note
  }
}' "$OUT"
