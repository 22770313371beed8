#!/usr/bin/env bash
# Collects the seed corpus of every fuzz target into OUT/<target>/ (default build-fuzz/seeds):
# the repository's test data and tasks for each reader, the regression inputs of
# tests/data/fuzz_regressions and tests/data/fuzz_task, and every fenced example of the Darwin2K
# tutorial (for every target: the fuzzer keeps only what reaches new code).
# Usage: tools/fuzz/make_corpus.sh [OUT]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/build-fuzz/seeds}
tutorial=${D2K_TUTORIAL:-$root/../shared/reference/darwin2k-tutorial.txt}
targets=(pfile component_db configuration population path_file polyhedra_file module_db robot task checkpoint pm_settings)

# copies the files matching the globs (relative to the repo) into OUT/target, each named by
# its path so that seeds from different folders do not collide
add() {
  local target=$1
  shift
  mkdir -p "$out/$target"
  local pattern f
  for pattern in "$@"; do
    for f in $root/$pattern; do
      [[ -f $f && $f != *.expect ]] || continue  # .expect: a regression's message
      local rel=${f#"$root"/}
      cp "$f" "$out/$target/${rel//\//_}"
    done
  done
}

rm -rf "$out"
shopt -s globstar nullglob
add pfile 'tests/data/pfile/**/*.p' 'tests/data/synth_pm/**/*.p' 'tasks/**/*.p' 'tests/data/fuzz_task/*.p'
add component_db 'components/*.db' 'tests/data/componentdb/**/*.db'
add configuration 'tests/data/config/**/*.l' 'tests/data/synth/**/*.l' 'tasks/**/*.l'
add population 'tests/data/config/**/*.l' 'tasks/**/*.l'
add path_file 'tests/data/path/**/*.txt' 'tests/data/fuzz_task/*.path' 'tasks/**/*.path'
add polyhedra_file 'tests/data/polyhedra/**/*.txt' 'tests/data/fuzz_task/*.poly' 'tasks/**/*.poly'
add module_db 'tests/data/synth/**/*.l' 'tasks/**/*.l'
add robot 'tests/data/config/**/*.l' 'tests/data/synth/**/*.l' 'tasks/**/*.l'
add task 'tests/data/fuzz_task/*.p' 'tests/data/pfile/pathEval.p' 'tasks/**/*.p'
add checkpoint 'tests/data/checkpoint/*.json'
add pm_settings 'tests/data/synth_pm/**/*.p' 'tasks/**/pm.p' 'tests/data/*/pm.p'
for t in "${targets[@]}"; do
  add "$t" "tests/data/fuzz_regressions/$t/*"
done

# the tutorial's examples: each ``` block a seed
if [[ -f $tutorial ]]; then
  tmp=$(mktemp -d)
  awk -v dir="$tmp" '
    /^```/ { if (inside) { close(file); inside = 0 } else { n++; file = sprintf("%s/tutorial_%03d", dir, n); inside = 1; printf "" > file } next }
    inside { print > file }' "$tutorial"
  for t in "${targets[@]}"; do cp "$tmp"/tutorial_* "$out/$t/" 2>/dev/null || true; done
  rm -rf "$tmp"
else
  echo "make_corpus.sh: no tutorial at $tutorial (set D2K_TUTORIAL); seeding from the repository only" >&2
fi

for t in "${targets[@]}"; do
  printf '%-15s %4d seeds\n' "$t" "$(find "$out/$t" -type f | wc -l)"
done
