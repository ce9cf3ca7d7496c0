#!/usr/bin/env bash
# tarn-viewer --check-asset FILE: one summary line with the triangle count, bounds and
# materials and exit 0 for good glTF/GLB files; exit 1 and exactly one line
# `error: FILE: reason` on stderr for malformed ones, truncated GLBs included.
# usage: viewer_check_asset.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1/tarn-viewer
data=$2/tests/data
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

# good FILE PATTERN: exit 0, one stdout line matching PATTERN
good() {
  local out rc
  out=$(timeout 60 "$bin" --check-asset "$1" 2>"$scratch/err")
  rc=$?
  if [[ $rc -ne 0 || $(wc -l <<<"$out") -ne 1 || ! $out =~ $2 || -s $scratch/err ]]; then
    echo "FAIL $1: rc $rc, stdout '$out', stderr '$(cat "$scratch/err")'"; failures=$((failures + 1))
  else
    echo "ok   $out"
  fi
}

# bad FILE: exit 1, nothing on stdout, one stderr line `error: FILE: ...`
bad() {
  local out rc
  out=$(timeout 60 "$bin" --check-asset "$1" 2>"$scratch/err")
  rc=$?
  if [[ $rc -ne 1 || -n $out || $(wc -l <"$scratch/err") -ne 1 ]] ||
    ! grep -Fq "error: $1: " "$scratch/err"; then
    echo "FAIL $1: rc $rc, stdout '$out', stderr '$(cat "$scratch/err")'"; failures=$((failures + 1))
  else
    echo "ok   $(cat "$scratch/err")"
  fi
}

good "$data/gltf/box01.glb" \
  '^.*box01.glb: triangles 12, .*bounds \(-0.5, -0.5, -0.5\) \.\. \(0.5, 0.5, 0.5\) m, materials 1: '
good "$data/gltf/Cube/Cube.gltf" '^.*: triangles 12, .*bounds \(-1, -1, -1\) \.\. \(1, 1, 1\) m, materials 1: "Cube" .* texture [0-9]+x[0-9]+$'
good "$data/gltf-extra/CubeImageUriSpaces.gltf" 'triangles 12, .* texture 2x2$'
good "$data/gltf-extra/zero-sized-bin-chunk-issue-440.glb" 'triangles 1, '

for f in "$data"/gltf-malformed/*.gltf; do bad "$f"; done
bad "$scratch/missing.glb"
# A GLB cut short at a few lengths, and one whose BIN chunk is empty.
size=$(stat -c %s "$data/gltf/box01.glb")
for length in 0 7 12 19 20 100 $((size / 2)) $((size - 1)); do
  head -c "$length" "$data/gltf/box01.glb" >"$scratch/cut-$length.glb"
  bad "$scratch/cut-$length.glb"
done
# The issue-440 GLB with its BIN chunk emptied: the chunk header says 0 bytes, the data is cut
# and the file length fixed (plain coreutils, no scripting language needed).
le32() { printf "$(printf '\\x%02x\\x%02x\\x%02x\\x%02x' $(($1 & 255)) $(($1 >> 8 & 255)) \
  $(($1 >> 16 & 255)) $(($1 >> 24 & 255)))"; }
src_glb=$data/gltf-extra/zero-sized-bin-chunk-issue-440.glb
json_length=$(od -An -t u4 -j 12 -N 4 "$src_glb" | tr -d ' ')
bin_header=$((20 + json_length))
{ head -c "$bin_header" "$src_glb"; le32 0; printf 'BIN\0'; } >"$scratch/zero-bin.glb"
le32 $((bin_header + 8)) | dd of="$scratch/zero-bin.glb" bs=1 seek=8 conv=notrunc status=none
bad "$scratch/zero-bin.glb"
"$bin" --check-asset >/dev/null 2>&1
if [[ $? -ne 1 ]]; then
  echo "FAIL --check-asset without FILE is not refused"; failures=$((failures + 1))
fi

# A level whose props' assets are broken or missing still renders, each such prop left out
# with a warning; a good asset beside them is drawn.
level=$scratch/level
cp -r "$2/tests/cli/fixture" "$level"
mkdir -p "$level/props"
cp "$data/gltf/box01.glb" "$level/props/box.glb"
head -c 100 "$data/gltf/box01.glb" >"$level/props/broken.glb"
props='"props": [{"asset": "props/box.glb", "position": [8, 2, 8], "floating": true},
  {"asset": "props/broken.glb", "position": [8, 2, 8]}, {"asset": "props/missing.glb", "position": [8, 2, 8]}],'
sed -i "0,/{/s|{|{$(tr -d '\n' <<<"$props")|" "$level/level.json"
timeout 120 "$bin" "$level" --headless --size 64x36 --frames 3 --screenshot "$scratch/props.png" \
  >/dev/null 2>"$scratch/err"
rc=$?
if [[ $rc -ne 0 ]] || ! grep -q "broken.glb: truncated GLB.*left out" "$scratch/err" ||
  ! grep -q "missing.glb.*left out" "$scratch/err" || [[ ! -s $scratch/props.png ]]; then
  echo "FAIL level with broken props: rc $rc, stderr:"; cat "$scratch/err"; failures=$((failures + 1))
else
  echo "ok   level with a broken and a missing prop asset renders, warnings:"; cat "$scratch/err"
fi

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all --check-asset checks passed"
