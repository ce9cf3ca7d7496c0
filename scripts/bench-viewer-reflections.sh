#!/usr/bin/env bash
# The viewer's frame time on both sample levels at 1280x720 along their camera paths: with
# reflections off, with every visible reflection captured every frame (the engines' way, the
# baseline) and with the graded scheduler at its level's budget and at 2 captures per frame.
# Prints a Markdown table for docs/benchmarks.md. usage: scripts/bench-viewer-reflections.sh [FRAMES]
set -euo pipefail
frames=${1:-40}
viewer=build/bin/tarn-viewer
no_reflection=refraction,fresnel,fog,specular,detail_normals,displacement
ms() { "$viewer" "$@" --headless --size 1280x720 --frames "$frames" --dt 0.0333 | sed -n 's/.*, \([0-9.]*\) ms per frame.*/\1/p'; }
echo "| level, camera | reflections off | every-frame | graded, level's budget | graded, 2 per frame |"
echo "| --- | ---: | ---: | ---: | ---: |"
for spec in "levels/twin-lakes flyby" "levels/terraces walk"; do
  read -r level camera <<<"$spec"
  off=$(ms "$level" --camera "$camera" --effects "$no_reflection")
  every=$(ms "$level" --camera "$camera" --policy every-frame --captures 64)
  graded=$(ms "$level" --camera "$camera" --policy graded)
  graded2=$(ms "$level" --camera "$camera" --policy graded --captures 2)
  echo "| $(basename "$level"), $camera | $off | $every | $graded | $graded2 |"
done
