#!/usr/bin/env bash
# The README's water and terrain screenshots (tarn-viewer section), every effect on, rendered
# headless from the sample levels' cameras: the terrain's layers on Twin Lakes' rocky shore, the
# jetty's shore with its foam band, the pool just after a drop (its splash foaming, caustics on
# the shallow shelf) and the view from under Twin Lakes' lower lake on the dive camera. Look at
# every image before committing it.
# usage: scripts/readme-water-shots.sh BIN_DIR [OUT_DIR (default docs/images)]
set -euo pipefail
bin=$1 out=${2:-docs/images}
viewer=$bin/tarn-viewer
"$viewer" levels/twin-lakes --headless --size 1280x720 --camera rocks --frames 30 \
  --screenshot "$out/terrain-materials.png"
"$viewer" levels/twin-lakes --headless --size 1280x720 --camera jetty --frames 30 \
  --screenshot "$out/shore-foam.png"
"$viewer" tests/golden/levels/pool --headless --size 640x360 --camera fixed --frames 30 \
  --drop 28,38 --screenshot "$out/water-pool-caustics.png"
# 2.5 s into the dive: the eye is under the lower lake's surface from about 1.7 s on.
"$viewer" levels/twin-lakes --headless --size 960x540 --camera dive --frames 150 \
  --screenshot "$out/water-underwater.png"
