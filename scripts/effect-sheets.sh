#!/usr/bin/env bash
# One contact sheet per water effect of issue 16's B part: the same view with the effect on
# (left) and off (right), rendered headless at 640x360 and put side by side with labels, into
# docs/images/water-effect-NAME.png (look at each before committing).
# usage: scripts/effect-sheets.sh   (after make build, from the source tree)
set -euo pipefail
viewer=build/bin/tarn-viewer
out=docs/images
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# name | effects with it off (every effect but it) | level and viewer arguments
sheets=(
  "tone_balance|all,-tone_balance|tests/golden/levels/pool --camera fixed --frames 30 --drop 28,38"
  "underwater|all,-underwater|levels/twin-lakes --camera dive --frames 6 --dt 0.5"
)
for sheet in "${sheets[@]}"; do
  IFS='|' read -r name off args <<<"$sheet"
  read -ra viewer_args <<<"$args"
  "$viewer" "${viewer_args[@]}" --headless --size 640x360 --screenshot "$scratch/on.png" >/dev/null
  "$viewer" "${viewer_args[@]}" --headless --size 640x360 --effects "$off" \
    --screenshot "$scratch/off.png" >/dev/null
  montage -label "$name on" "$scratch/on.png" -label "$name off" "$scratch/off.png" \
    -tile 2x1 -geometry +4+4 -font DejaVu-Sans -pointsize 18 "$out/water-effect-$name.png"
  echo "wrote $out/water-effect-$name.png"
done
