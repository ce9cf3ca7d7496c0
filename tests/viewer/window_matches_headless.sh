#!/usr/bin/env bash
# Opens a real GLFW window under Xvfb, renders three fixed-step frames and compares its
# screenshot with the headless render of the same frames.
# usage: window_matches_headless.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
args=("$src/levels/twin-lakes" --size 320x180 --camera flyby --frames 3 --dt 0.5)
"$bin/tarn-viewer" "${args[@]}" --headless --screenshot "$scratch/headless.png" >/dev/null
xvfb-run -a -s "-screen 0 640x480x24" "$bin/tarn-viewer" "${args[@]}" \
  --screenshot "$scratch/window.png" >/dev/null
test -s "$scratch/window.png"
idiff -q -fail 0.03 -failpercent 0.5 "$scratch/headless.png" "$scratch/window.png" || {
  rc=$?
  ((rc <= 1)) || { echo "window and headless renders differ" >&2; exit 1; }
}
echo "window render matches headless render"
