#!/usr/bin/env bash
# Renders one golden case headless and compares it with its blessed image.
# usage: golden_image.sh check|bless BIN_DIR SOURCE_DIR OUT_DIR NAME LEVEL [viewer args...]
# check: on a mismatch keeps OUT_DIR/NAME.actual.png and OUT_DIR/NAME.diff.png (x8) and fails.
# bless: writes the render over tests/golden/images/NAME.png (look at it before committing).
set -euo pipefail
mode=$1 bin=$2 src=$3 out=$4 name=$5 level=$6
shift 6
golden=$src/tests/golden/images/$name.png
mkdir -p "$out"
actual=$out/$name.actual.png
# The cases draw the full terrain mesh (no LOD: --terrain-error-px 0), as every image was
# blessed before the terrain LOD; a case that names its own error bound (the *-lod cases)
# draws the LOD's patches.
terrain=(--terrain-error-px 0)
[[ " $* " == *" --terrain-error-px "* ]] && terrain=()
# Likewise the water grids: a vertex per simulation cell (--water-lod-px 0), unless a case
# names its own bound.
water=(--water-lod-px 0)
[[ " $* " == *" --water-lod-px "* ]] && water=()
"$bin/tarn-viewer" "$src/$level" --headless --size 320x180 "$@" "${terrain[@]}" "${water[@]}" \
  --screenshot "$actual" >/dev/null

if [[ $mode == bless ]]; then
  mkdir -p "$(dirname "$golden")"
  cp "$actual" "$golden"
  echo "blessed $golden"
  exit 0
fi
if [[ ! -f $golden ]]; then
  echo "no golden image $golden: render one with 'make bless' and look at it" >&2
  exit 1
fi
# llvmpipe is deterministic on one machine; the tolerance absorbs differences between CPUs
# (vector width) while still catching a shifted horizon, a missing lake or a wrong colour.
set +e
idiff -q -fail 0.03 -failpercent 0.5 -hardfail 0.6 -warn 0.004 -warnpercent 100 \
  -o "$out/$name.diff.png" -abs -scale 8 "$golden" "$actual"
rc=$?
set -e
if ((rc > 1)); then
  echo "golden $name differs: see $actual and $out/$name.diff.png; if the change is intended," \
    "look at the image, then run 'make bless'" >&2
  idiff -fail 0.03 -failpercent 0.5 -hardfail 0.6 "$golden" "$actual" | tail -6 >&2 || true
  exit 1
fi
rm -f "$out/$name.diff.png" "$actual"
echo "golden $name matches"
