#!/usr/bin/env bash
# usage: headless_repeatable.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for run in a b; do
  "$bin/tarn-viewer" "$src/levels/terraces/level.json" --headless --size 256x144 --camera walk \
    --frames 4 --dt 0.5 --screenshot "$scratch/$run.png" >/dev/null
done
cmp "$scratch/a.png" "$scratch/b.png"
echo "two headless runs gave identical images"
