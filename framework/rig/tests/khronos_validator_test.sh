#!/usr/bin/env bash
# The Khronos glTF-Validator (npm gltf-validator, installed in web/ by .ci/install-deps) on what
# FAE writes: the rig of the default head (.glb and .gltf), the default decode (the rig with the
# stream as its animation) of a corpus file, and the baked form. Any error or warning fails.
# Usage: khronos_validator_test.sh FAE_EXE SOURCE_DIR CORPUS_DIR
set -euo pipefail
fae=$1 src=$2 corpus=$3
validate="$src/web/tools/validate-gltf.mjs"
if ! command -v node >/dev/null; then echo "no node: run .ci/install-deps"; exit 1; fi
if [[ ! -d "$src/web/node_modules/gltf-validator" ]]; then
  echo "no $src/web/node_modules/gltf-validator: run .ci/install-deps (npm ci in web/)"; exit 1
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fap="$corpus/fap/xface-test.fap"
[[ -f "$fap" ]] || fap=builtin
"$fae" --quiet rig -o "$out/rig.glb"
"$fae" --quiet rig --model builtin:2000 -o "$out/json/rig.gltf"
"$fae" --quiet decode --fap "$fap" -o "$out/rig" --no-png --no-sheet --no-mp4 --frames 120
"$fae" --quiet decode --fap "$fap" -o "$out/baked" --gltf baked --no-png --no-sheet --no-mp4 --frames 40
node "$validate" "$out/rig.glb" "$out/json/rig.gltf" "$out/rig/animation.glb" "$out/baked/animation.glb"
