#!/usr/bin/env bash
# An installed d2k view finds its page and npm files: install the build into a scratch prefix,
# mark the installed page, and check that a view written by the installed d2k, run from
# elsewhere, copies every file from the install (the marked page among them).
# usage: view_install.sh D2K_BINARY SOURCE_DIR
set -euo pipefail
d2k=$1
src=$2
build=$(cd "$(dirname "$d2k")" && pwd)
if [[ ! -e $src/tools/js/node_modules/three ]]; then
  echo "view_install.sh: missing $src/tools/js/node_modules (npm ci in tools/js)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
js=$work/prefix/share/d2k/tools/js
for f in viewer/index.html viewer/viewer.mjs viewer/strip.mjs node_modules/mujoco-js/dist/mujoco_wasm.js \
         node_modules/three/build/three.module.js node_modules/three/build/three.core.js \
         node_modules/three/examples/jsm/controls/OrbitControls.js; do
  cmp -s "$js/$f" "$src/tools/js/$f" || { echo "FAILED: installed $f differs from tools/js/$f" >&2; exit 1; }
done
echo '<!-- installed copy -->' >> "$js/viewer/index.html"

cd "$work"
env -u D2K_DATA_DIR "$work/prefix/bin/d2k" view "$src/tasks/arm_path/robot.l" -o "$work/view" >/dev/null
grep -q 'installed copy' "$work/view/index.html" || { echo "FAILED: the view's page is not the installed one" >&2; exit 1; }
for f in index.html viewer.mjs strip.mjs mujoco_wasm.js three.module.js three.core.js OrbitControls.js model.xml design.l view.json; do
  [[ -s $work/view/$f ]] || { echo "FAILED: the view lacks $f" >&2; exit 1; }
done
# without the npm files the installed d2k says what is missing and where
rm "$js/node_modules/three/build/three.core.js"
if env -u D2K_DATA_DIR "$work/prefix/bin/d2k" view "$src/tasks/arm_path/robot.l" -o "$work/view2" 2>"$work/err"; then
  echo "FAILED: d2k view succeeded without three.core.js" >&2
  exit 1
fi
grep -q "missing $js/node_modules/three/build/three.core.js" "$work/err" || { cat "$work/err" >&2; exit 1; }
echo "ok: the installed d2k view copies its files from $js"
