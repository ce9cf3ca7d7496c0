#!/usr/bin/env bash
# `make run`: the editor on a level in a window, or (no display) the viewer rendering it headless
# to a PNG.
set -euo pipefail
cd "$(dirname "$0")/.."
level=${1:-levels/twin-lakes}
if [[ -n ${DISPLAY:-} || -n ${WAYLAND_DISPLAY:-} ]]; then
  exec build/bin/tarn-editor "$level"
fi
out=build/screenshots/$(basename "$level").png
mkdir -p "$(dirname "$out")"
echo "no display (DISPLAY is not set): rendering $level headless instead"
build/bin/tarn-viewer "$level" --headless --size 1280x720 --screenshot "$out" >/dev/null
echo "screenshot: $out"
