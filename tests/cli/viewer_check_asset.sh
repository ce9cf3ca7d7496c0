#!/usr/bin/env bash
# tarn-viewer --check-asset FILE: one summary line with the triangle count, bounds and
# materials and exit 0 for good glTF/GLB files; exit 1 and exactly one line
# `error: FILE: reason` on stderr for malformed ones, truncated GLBs included, and for hostile
# ones (issue 14): a FIFO or folder named as the asset or as a buffer, symbolic links, URIs
# leading outside the asset's folder, out-of-spec values. Each runs under a timeout, so a
# loader that blocks on a FIFO fails the check instead of hanging it.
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

# bad_because FILE REASON: as bad, and the error line ends with REASON
bad_because() {
  bad "$1"
  if ! grep -Fq -- "$2" "$scratch/err"; then
    echo "FAIL $1: the error does not say '$2'"; failures=$((failures + 1))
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
# Hostile files. The folder holds a copy of the Cube, each variant a sed edit of its JSON.
props=$scratch/hostile/props
mkdir -p "$props"
cp "$data"/gltf/Cube/* "$props/"
cp "$data/gltf/Cube/Cube.bin" "$scratch/hostile/outside.bin"
variant() { sed "$2" "$props/Cube.gltf" >"$props/$1"; }
mkfifo "$props/pipe.glb" "$props/pipe.bin"
bad_because "$props/pipe.glb" "is a FIFO (named pipe), not a file"
mkdir "$props/folder.glb" "$props/folder.bin"
bad_because "$props/folder.glb" "is a folder, not a file"
bad_because "$props/" "is a folder, not a file"
ln -s "$data/gltf/box01.glb" "$props/link.glb"
bad_because "$props/link.glb" "is a symbolic link (not followed)"
variant fifo-buffer.gltf 's|"Cube.bin"|"pipe.bin"|'
bad_because "$props/fifo-buffer.gltf" 'buffers[0].uri "pipe.bin": is a FIFO'
variant folder-buffer.gltf 's|"Cube.bin"|"folder.bin"|'
bad_because "$props/folder-buffer.gltf" 'buffers[0].uri "folder.bin": is a folder, not a file'
variant parent-buffer.gltf 's|"Cube.bin"|"../outside.bin"|'
bad_because "$props/parent-buffer.gltf" 'buffers[0].uri "../outside.bin": contains ".."'
variant percent-buffer.gltf 's|"Cube.bin"|"%2e%2e/outside.bin"|'
bad_because "$props/percent-buffer.gltf" 'buffers[0].uri "%2e%2e/outside.bin": contains ".."'
variant absolute-image.gltf "s|\"Cube_BaseColor.png\"|\"$props/Cube_BaseColor.png\"|"
bad_because "$props/absolute-image.gltf" 'images[0].uri'
variant negative-stride.gltf '0,/"buffer" : 0,/s|"buffer" : 0,|"buffer" : 0, "byteStride" : -12,|'
bad_because "$props/negative-stride.gltf" 'bufferViews[0].byteStride: -12 is outside 4..252'
variant int-component.gltf '0,/"componentType" : 5126/s|"componentType" : 5126|"componentType" : 5124|'
bad_because "$props/int-component.gltf" 'componentType: 5124 is not a glTF 2.0 component type'
# The unedited copy still loads.
good "$props/Cube.gltf" 'triangles 12, '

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
