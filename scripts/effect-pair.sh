#!/usr/bin/env bash
# One effect's on/off pair for docs/water-rendering.md: renders a level view headless with every
# effect on and again with EFFECT off, and puts the two side by side (on left, off right) in
# OUT.png with OpenImageIO's oiiotool. Look at the image before committing it.
# usage: scripts/effect-pair.sh BIN_DIR EFFECT OUT.png LEVEL [tarn-viewer arguments...]
set -euo pipefail
bin=$1 effect=$2 out=$3 level=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/tarn-viewer" "$level" --headless --size 640x360 "$@" --screenshot "$work/on.png" >/dev/null
"$bin/tarn-viewer" "$level" --headless --size 640x360 "$@" --effects "all,-$effect" \
  --screenshot "$work/off.png" >/dev/null
oiiotool "$work/on.png" "$work/off.png" --mosaic:pad=8 2x1 -o "$out"
echo "wrote $out ($effect on | off)"
