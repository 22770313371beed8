#!/usr/bin/env bash
# d2k synth over MPI ranks on this machine (docs/scale-out.md): evaluations per second of one
# run with 1, 2 and 3 ranks x 1 and 2 threads, the pm's serial share per evaluation (one
# process, one thread: wall clock not spent in evaluations) and the message sizes
# (bench_mpi_messages on that run). The last lines are the speed-ups over 1 rank x 1 thread,
# all from this one run of the script. Every run has the same seed, so it does the same work,
# and its files are checked to be the one-process run's.
#   tools/bench_mpi.sh [BUDGET] [PM.p]     (defaults: 800, tasks/arm_path/pm.p)
# needs build/d2k built with MPI and build/tools/bench_mpi_messages; D2K_BIN names another d2k
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
budget=${1:-800} pm=${2:-$root/tasks/arm_path/pm.p}
d2k=${D2K_BIN:-$root/build/d2k}
out=$(mktemp -d /tmp/d2k_bench_mpi.XXXXXX)
if [[ $(id -u) -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMPI_MCA_btl_vader_single_copy_mechanism=none
# idle OpenMP threads sleep rather than spin: ranks x threads may exceed the cores here
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
"$d2k" --version
echo "$(nproc) cores, OMP_WAIT_POLICY=$OMP_WAIT_POLICY; load at the start: $(cut -d' ' -f1-3 /proc/loadavg); budget $budget; $pm"

# evaluations per second of run folder $1, from its summary.json
rate() { awk -F'[:,]' '/"evaluations"/ {n = $2} /"seconds"/ {s = $2} END {printf "%.1f", n / s}' "$1/summary.json"; }

declare -A rates
for ranks in 1 2 3; do
  for threads in 1 2; do
    name=${ranks}x$threads
    cmd=("$d2k" synth "$pm" --budget "$budget" --seed 1 --threads "$threads" --quiet --out "$out/$name")
    if ((ranks == 1)); then "${cmd[@]}" >/dev/null
    else mpirun --oversubscribe --bind-to none -n "$ranks" "${cmd[@]}" >/dev/null 2>"$out/$name.log"; fi
    rates[$name]=$(rate "$out/$name")
    cmp -s "$out/1x1/evaluations.csv" "$out/$name/evaluations.csv" || echo "$name: evaluations.csv differs from 1x1's!"
    printf '%d rank(s) x %d thread(s): %8s evaluations/s\n' "$ranks" "$threads" "${rates[$name]}"
  done
done

# the pm's serial share: one process, one thread, wall clock minus the evaluations' own
awk -F, 'NR > 1 {e += $2} END {printf "%.6f\n", e}' "$out/1x1/evaluation_seconds.csv" >"$out/eval_seconds"
awk -F'[:,]' -v e="$(cat "$out/eval_seconds")" '/"evaluations"/ {n = $2} /"seconds"/ {s = $2}
  END {printf "pm serial share (1 rank x 1 thread): %.1f%% of the wall clock, %.2f ms per evaluation (an evaluation: %.2f ms)\n",
       100 * (s - e) / s, 1000 * (s - e) / n, 1000 * e / n}' "$out/1x1/summary.json"
"$(dirname "$d2k")/tools/bench_mpi_messages" "$out/1x1" | tail -2
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg); runs in $out"
for name in 1x2 2x1 2x2 3x1 3x2; do
  awk -v a="${rates[$name]}" -v b="${rates[1x1]}" -v n="$name" 'BEGIN {printf "speed-up %s over 1x1: %.2f\n", n, a / b}'
done
