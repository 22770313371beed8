#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (in build-fuzz/, or $D2K_FUZZ_BUILD_DIR) and runs
# each for SECONDS, up to $D2K_FUZZ_JOBS (default: the number of cores) at once. Prints per
# target the executions, the inputs that reached new code and the coverage, and whether it
# found a crash, a hang (> 5 s on one input) or memory exhaustion (> 2048 MB); exits 1 if any
# target did. Findings are kept in build-fuzz/findings/<target>/, the growing corpus in
# build-fuzz/corpus/<target>/ (reused by later runs), the logs in build-fuzz/logs/.
# $D2K_FUZZ_CMAKE_ARGS: more cmake options for the build, after the script's own (so they win);
# .ci/run passes -DD2K_SANITIZE=ON -DD2K_BUILD_TESTS=ON to build the sanitized test suite in the
# same tree.
# Usage: tools/fuzz/run.sh SECONDS [TARGET...]   (targets: pfile component_db configuration
#        population path_file polyhedra_file module_db robot task checkpoint pm_settings;
#        default all)
set -uo pipefail
all=(pfile component_db configuration population path_file polyhedra_file module_db robot task checkpoint pm_settings)
if [[ $# -lt 1 || ! $1 =~ ^[0-9]+$ || $1 -lt 1 ]]; then
  echo "usage: $0 SECONDS [TARGET...]   (targets: ${all[*]})" >&2
  exit 2
fi
seconds=$1
shift
targets=()
for t in "${@:-${all[@]}}"; do
  t=${t#fuzz_}
  if [[ " ${all[*]} " != *" $t "* ]]; then
    echo "$0: unknown target \`$t\` (targets: ${all[*]})" >&2
    exit 2
  fi
  targets+=("$t")
done

command -v clang++ >/dev/null || { echo "$0: needs clang++ and libFuzzer (tools/setup.sh installs them)" >&2; exit 1; }
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${D2K_FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${D2K_FUZZ_JOBS:-$(nproc)}
# longest input per format: a few times the largest real file of that kind
declare -A max_len=([pfile]=8192 [component_db]=32768 [configuration]=8192 [population]=16384
  [path_file]=4096 [polyhedra_file]=8192 [module_db]=8192 [robot]=8192 [task]=8192
  [checkpoint]=16384 [pm_settings]=8192)

start=$SECONDS
# -O1 without NDEBUG: asserts stay on; line tables (not full debug info, which doubles the
# build time) keep stack traces readable
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DD2K_FUZZ=ON -DD2K_BUILD_TESTS=OFF ${D2K_FUZZ_CMAKE_ARGS:-} >"$build/cmake.log" 2>&1 || { cat "$build/cmake.log" >&2; exit 1; }
cmake --build "$build" -j"$jobs" --target "${targets[@]/#/fuzz_}" >"$build/build.log" 2>&1 ||
  { tail -50 "$build/build.log" >&2; echo "$0: build failed (log: $build/build.log)" >&2; exit 1; }
built=$((SECONDS - start))
bash "$root/tools/fuzz/make_corpus.sh" "$build/seeds" >/dev/null

mkdir -p "$build/logs"
run_one() {
  local t=$1
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  "$build/tools/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
    -max_len="${max_len[$t]}" -print_final_stats=1 -artifact_prefix="$build/findings/$t/" \
    "$build/corpus/$t" "$build/seeds/$t" >"$build/logs/$t.log" 2>&1
  echo $? >"$build/logs/$t.rc"
}
running=0
for t in "${targets[@]}"; do
  if ((running >= jobs)); then
    wait -n
    ((running--))
  fi
  rm -f "$build/logs/$t.rc"
  run_one "$t" &
  ((running++))
done
wait

failed=0
printf '%-15s %12s %9s %15s  %s\n' target executions new_units coverage result
for t in "${targets[@]}"; do
  log=$build/logs/$t.log
  rc=$(cat "$build/logs/$t.rc" 2>/dev/null || echo 1)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  added=$(sed -n 's/^stat::new_units_added: *//p' "$log" | tail -1)
  cov0=$(sed -n 's/.*INITED cov: \([0-9]*\).*/\1/p' "$log" | head -1)
  cov1=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' "$log" | tail -1)
  result=ok
  if [[ $rc != 0 ]]; then
    failed=1
    if grep -q 'ERROR: libFuzzer: timeout' "$log"; then result=HANG
    elif grep -q 'ERROR: libFuzzer: out-of-memory\|malloc limit' "$log"; then result=OOM
    elif grep -q 'ERROR: LeakSanitizer' "$log"; then result=LEAK
    else result=CRASH
    fi
    result+=" ($(sed -n 's/.*Test unit written to //p' "$log" | tail -1); log $log)"
  fi
  printf '%-15s %12s %9s %15s  %s\n' "$t" "${execs:-?}" "${added:-?}" "${cov0:-?} -> ${cov1:-?}" "$result"
done
echo "build ${built} s, total $((SECONDS - start)) s"
exit $failed
