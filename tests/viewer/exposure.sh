#!/usr/bin/env bash
# The scene renders in HDR and is tone-mapped at the end: a lower exposure gives a darker
# picture, a higher one a brighter, and the sun glint no longer clips at exposure 0.25.
# usage: exposure.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mean() { convert "$1" -colorspace Gray -format "%[fx:mean]" info:; }
for e in 0.25 1 4; do
  "$bin/tarn-viewer" "$src/levels/terraces" --headless --size 160x90 --exposure "$e" \
    --screenshot "$scratch/e$e.png" >/dev/null
done
dark=$(mean "$scratch/e0.25.png") normal=$(mean "$scratch/e1.png") bright=$(mean "$scratch/e4.png")
echo "mean grey at exposure 0.25 / 1 / 4: $dark / $normal / $bright"
awk -v a="$dark" -v b="$normal" -v c="$bright" 'BEGIN { exit !(a < b - 0.05 && b < c - 0.05) }'
