#!/usr/bin/env bash
# A --drop on a lake makes a ripple the renderer shows: the frame differs from the same run
# without it, near the drop only, and a drop on dry land only warns.
# usage: drop_ripple.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
args=("$src/levels/twin-lakes" --headless --size 320x180 --camera flyby --frames 16 --dt 0.05)
"$bin/tarn-viewer" "${args[@]}" --screenshot "$scratch/calm.png" >/dev/null
"$bin/tarn-viewer" "${args[@]}" --drop 395,380 --screenshot "$scratch/drop.png" >/dev/null 2>"$scratch/err"
if [[ -s "$scratch/err" ]]; then echo "unexpected stderr: $(cat "$scratch/err")" >&2; exit 1; fi
changed=$(compare -metric AE -fuzz 2% "$scratch/calm.png" "$scratch/drop.png" null: 2>&1 || true)
echo "pixels changed by the ripple: $changed"
((changed > 20)) || { echo "the drop did not show in the frame" >&2; exit 1; }
((changed < 320 * 180 / 4)) || { echo "the drop changed most of the frame" >&2; exit 1; }
"$bin/tarn-viewer" "${args[@]}" --drop 5,5 --screenshot "$scratch/dry.png" >/dev/null 2>"$scratch/err"
grep -q '^warning: --drop 5,5 is not on free water' "$scratch/err"
cmp "$scratch/calm.png" "$scratch/dry.png"
echo "a drop shows as a local ripple; a drop on land only warns"
