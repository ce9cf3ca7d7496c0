#!/usr/bin/env bash
# Every glTF/GLB in tests/data and the sample levels' props that `tarn-viewer --check-asset`
# accepts must be valid to the Khronos glTF validator (no errors). scripts/install-deps.sh
# installs the validator (the version tests/tools/gltf-validator pins) into build-gltf-validator/
# where this looks by default (build-* is ignored by git); TARN_GLTF_VALIDATOR_DIR may name
# another folder holding its node_modules. Skipped (exit 77) when it is not there.
# usage: gltf_validator.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1/tarn-viewer
source_dir=$2
validator_dir=${TARN_GLTF_VALIDATOR_DIR:-$source_dir/build-gltf-validator}
if ! command -v node >/dev/null || [[ ! -d $validator_dir/node_modules/gltf-validator ]]; then
  echo "skipped: no node or no gltf-validator in $validator_dir"
  exit 77
fi
accepted=()
while IFS= read -r -d '' file; do
  if timeout 60 "$bin" --check-asset "$file" >/dev/null 2>&1; then
    accepted+=("$file")
  else
    echo "refused by the loader (not validated): $file"
  fi
done < <(find "$source_dir/tests/data" "$source_dir"/levels/*/props -type f \
  \( -name '*.gltf' -o -name '*.glb' \) -print0 | sort -z)
if [[ ${#accepted[@]} -eq 0 ]]; then
  echo "FAIL: the loader accepted no file"
  exit 1
fi
timeout 300 node "$source_dir/tests/cli/gltf_validate.mjs" "$validator_dir" "${accepted[@]}"
