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
# Every effect name but EFFECT, from the viewer's own list (its refusal of an unknown one names
# them all on one line).
all=$("$bin/tarn-viewer" "$level" --effects '?' 2>&1 | sed -n 's/.*comma list of \([a-z_, ]*\).*/\1/p' | tr -d ' ' || true)
if [[ -z $all ]]; then
  echo "error: $bin/tarn-viewer: --help: no effect list found" >&2
  exit 1
fi
without=$(tr ',' '\n' <<<"$all" | grep -vx "$effect" | paste -sd, -)
"$bin/tarn-viewer" "$level" --headless --size 640x360 "$@" --screenshot "$work/on.png" >/dev/null
"$bin/tarn-viewer" "$level" --headless --size 640x360 "$@" --effects "$without" \
  --screenshot "$work/off.png" >/dev/null
oiiotool "$work/on.png" "$work/off.png" --mosaic:pad=8 2x1 -o "$out"
echo "wrote $out ($effect on | off)"
