#!/usr/bin/env bash
# bench_evaluate's ratio in instructions instead of wall time, for a kinematic task: one
# callgrind run of evaluations and bare loops, then evaluation / bare loop - 1 from their inclusive
# instruction counts. Instruction counts do not depend on the machine's load or clock, so this
# ratio is the one to compare across runs on a shared machine (the wall clock also pays for
# latency: docs/evaluation-tests.md).
#   tools/bench_instructions.sh [task (default arm_path)] [evaluations (default 4)]
# needs valgrind (apt-get install valgrind) and build/tools/bench_evaluate
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
task=${1:-arm_path} n=${2:-4}
out=$(mktemp /tmp/d2k_callgrind.XXXXXX)
trap 'rm -f "$out"' EXIT
line=$(valgrind --tool=callgrind --callgrind-out-file="$out" "$root/build/tools/bench_evaluate" "$n" 1 "$task" 2>/dev/null | grep "^$task " || true)
# (a dynamic task's bare loops are of two kinds, which one callgrind total cannot tell apart)
if [[ $line != *" kinematic "* ]]; then
  echo "bench_instructions: $task is not a kinematic task of bench_evaluate" >&2
  exit 2
fi
# bench_evaluate runs one warm-up evaluation, then n evaluations and n bare loops (the
# warm-up also records a trace, so the ratio errs high)
callgrind_annotate --inclusive=yes "$out" 2>/dev/null | awk -v n="$n" -v task="$task" '
  /d2k::evaluate\(/ && !eval { gsub(",", "", $1); eval = $1 / (n + 1) }
  /bare_loop\(/ && !bare { gsub(",", "", $1); bare = $1 }
  END {
    if (!eval || !bare) { print "bench_instructions: no counts found" > "/dev/stderr"; exit 1 }
    bare /= n
    printf "%-14s %12.1f M per evaluation %12.1f M per bare loop %8.0f%%\n", task, eval / 1e6, bare / 1e6, 100 * (eval / bare - 1)
  }'
