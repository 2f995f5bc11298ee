#!/usr/bin/env bash
# The viewer in headless Chromium (web/tests/viewer.test.mjs): `fae view` with two weightings on a
# corpus stream, FAE's own picture of frame N by `fae decode`, then the browser checks.
# Usage: viewer_browser_test.sh FAE_EXE SOURCE_DIR CORPUS_DIR
set -euo pipefail
fae=$1 src=$2 corpus=$3
command -v node >/dev/null || { echo "no node: run .ci/install-deps"; exit 1; }
[[ -x /usr/bin/chromium || -n "${FAE_CHROMIUM:-}" ]] || { echo "no /usr/bin/chromium: run .ci/install-deps"; exit 1; }
[[ -d "$src/web/node_modules/playwright-core" ]] || { echo "no web/node_modules: run .ci/install-deps"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fap="$corpus/fap/xface-test.fap"
[[ -f "$fap" ]] || fap=builtin
frame=20
"$fae" --quiet view --fap "$fap" --weighting fae_bounds,raised_cosine -o "$out/view"
"$fae" --quiet decode --fap "$fap" --gltf none --no-mp4 --no-sheet --width 480 --height 480 \
  --frames $((frame + 1)) -o "$out/decode"
node "$src/web/tests/viewer.test.mjs" "$out/view" "$out/decode/frames/frame_$(printf %06d $frame).png" \
  $frame 480 480
