#!/usr/bin/env bash
# The report and the viewer as a person sees them: a tiny synthesis run, its d2k report, and
# d2k view of the arm_path robot, opened in headless Chromium by tools/js/browser_test.mjs.
# Screenshots go to <build dir>/artifacts (or $D2K_ARTIFACTS).
# usage: browser.sh D2K_BINARY SOURCE_DIR
set -euo pipefail
d2k=$1
src=$2
artifacts=${D2K_ARTIFACTS:-$(cd "$(dirname "$d2k")" && pwd)/artifacts}
for need in /usr/bin/chromium "$src/tools/js/node_modules/playwright-core" "$src/tools/js/node_modules/three"; do
  if [[ ! -e $need ]]; then
    echo "browser.sh: missing $need (tools/setup.sh installs chromium and runs npm ci in tools/js)" >&2
    exit 1
  fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export D2K_BINARY=$d2k  # browser_test.mjs reads a pose the viewer saves back with d2k check and d2k view

"$d2k" synth "$src/tests/data/synth_run/pm.p" --out "$work/run" --seed 7 --threads 2 --quiet >/dev/null
"$d2k" report "$work/run" -o "$work/run/report.html"
"$d2k" view "$src/tasks/arm_path/robot.l" --task "$src/tasks/arm_path/eval.p" -o "$work/view"
# 3 metrics and their histograms, the group and feasible share plots, 3 metric pairs and the
# module usage
node "$src/tools/js/browser_test.mjs" --report "$work/run/report.html" --view "$work/view" \
  --artifacts "$artifacts" --plots 12
