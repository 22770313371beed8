#!/usr/bin/env bash
# The pm at the tutorial's scale: tasks/arm_path/pm_long.p (popSize 100, initPopSize 1000,
# 60,000 evaluations). Prints the wall time, evaluations per second, and the resident memory
# every SAMPLE seconds, so that growth per evaluation would show.
#   tools/bench_long_run.sh [BUDGET] [THREADS] [SAMPLE]     (defaults: 60000, 2, 30)
# needs build/d2k (bash tools/setup.sh); D2K_BIN and D2K_PM name another binary or pm file
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
budget=${1:-60000} threads=${2:-2} sample=${3:-30}
out=$(mktemp -d /tmp/d2k_long_run.XXXXXX)
start=$(date +%s.%N)
"${D2K_BIN:-$root/build/d2k}" synth "${D2K_PM:-$root/tasks/arm_path/pm_long.p}" --budget "$budget" --threads "$threads" --out "$out/run" --quiet \
  >"$out/summary.txt" &
pid=$!
echo "seconds  evaluations  VmRSS_MB  VmHWM_MB   (load: $(cut -d' ' -f1-3 /proc/loadavg))"
while kill -0 "$pid" 2>/dev/null; do
  sleep "$sample"
  status=/proc/$pid/status
  [[ -r $status ]] || break
  rss=$(awk '/VmRSS/ {print int($2/1024)}' "$status" 2>/dev/null || echo -)
  hwm=$(awk '/VmHWM/ {print int($2/1024)}' "$status" 2>/dev/null || echo -)
  evals=$(($(wc -l <"$out/run/evaluations.csv") - 1))
  printf '%7.0f  %11d  %8s  %8s\n' "$(awk -v a="$(date +%s.%N)" -v b="$start" 'BEGIN {print a - b}')" "$evals" "$rss" "$hwm"
done
wait "$pid"
end=$(date +%s.%N)
cat "$out/summary.txt" | head -3
evals=$(($(wc -l <"$out/run/evaluations.csv") - 1))
echo "$evals evaluations in $(awk -v a="$end" -v b="$start" 'BEGIN {printf "%.0f", a - b}') s on $threads threads (load at the end: $(cut -d' ' -f1-3 /proc/loadavg)); run folder $out/run"
