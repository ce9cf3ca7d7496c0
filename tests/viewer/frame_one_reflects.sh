#!/usr/bin/env bash
# Reflections show from the first frame: `tarn-viewer --headless` at its default --frames 1
# (what `make run` renders without a display, and what the overview goldens are) draws the
# reflection captures into the water, so its water differs from the same render with the
# capture pass off (--captures 0: every surface falls back to the sky). Only the water can
# differ between the two; a first capture blended in from the sky (w = 0) leaves them equal.
# The overviews look down steeply (Fresnel: mostly refraction, and the capture mostly sky), so
# few of their pixels change; the level camera views look across their water.
# usage: frame_one_reflects.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# name, least pixels that must change (of 320x180), level, viewer arguments
cases=(
  "twin-lakes-overview 16 twin-lakes"
  "terraces-overview 16 terraces"
  "twin-lakes-harbour 2000 twin-lakes --camera harbour"
  "terraces-walk 500 terraces --camera walk"
)
for line in "${cases[@]}"; do
  read -r name least level args <<<"$line"
  read -ra extra <<<"${args:-}"
  run=("$bin/tarn-viewer" "$src/levels/$level" --headless --size 320x180 "${extra[@]}")
  "${run[@]}" --screenshot "$scratch/$name.png" >/dev/null
  "${run[@]}" --captures 0 --screenshot "$scratch/$name-sky.png" >/dev/null
  changed=$(compare -metric AE "$scratch/$name.png" "$scratch/$name-sky.png" null: 2>&1 || true)
  echo "$name, frame 1: pixels the reflection captures changed: $changed"
  ((changed >= least)) || {
    echo "$name: frame 1 shows no reflection: $changed pixels differ from the render without" \
      "captures, want at least $least" >&2
    exit 1
  }
done
echo "frame 1 shows reflections on both sample levels"
