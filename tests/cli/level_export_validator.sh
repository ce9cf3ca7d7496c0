#!/usr/bin/env bash
# The Khronos glTF validator over `tarn-level export` of every sample level (Twin Lakes,
# Terraces, the pool test level) as .glb, and of Twin Lakes as .gltf with embedded and with
# separate buffers: 0 errors each; its warnings are listed. Uses the validator that
# scripts/install-deps.sh installs into build-gltf-validator/ (or TARN_GLTF_VALIDATOR_DIR);
# skipped (exit 77) when it is not there.
# usage: level_export_validator.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1 src=$2
validator_dir=${TARN_GLTF_VALIDATOR_DIR:-$src/build-gltf-validator}
if ! command -v node >/dev/null || [[ ! -d $validator_dir/node_modules/gltf-validator ]]; then
  echo "skipped: no node or no gltf-validator in $validator_dir"
  exit 77
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
files=()
for level in levels/twin-lakes levels/terraces tests/golden/levels/pool; do
  out=$scratch/$(basename "$level").glb
  "$bin/tarn-level" export "$src/$level" "$out" || { echo "FAIL: export of $level"; exit 1; }
  files+=("$out")
done
"$bin/tarn-level" export "$src/levels/twin-lakes" "$scratch/embedded.gltf" >/dev/null &&
  "$bin/tarn-level" export "$src/levels/twin-lakes" "$scratch/separate.gltf" --buffers separate >/dev/null ||
  { echo "FAIL: .gltf export"; exit 1; }
files+=("$scratch/embedded.gltf" "$scratch/separate.gltf")
timeout 300 node "$src/tests/cli/gltf_validate.mjs" "$validator_dir" "${files[@]}"
