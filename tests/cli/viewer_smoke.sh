#!/usr/bin/env bash
# --help works, and a headless render with no --camera and no display writes a PNG of the
# requested size; --sequence writes the frames it names. usage: viewer_smoke.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$bin/tarn-viewer" --help >"$scratch/help" 2>"$scratch/help.err"
grep -q '^usage: tarn-viewer LEVEL' "$scratch/help" && grep -q -- '--headless' "$scratch/help"
[[ ! -s "$scratch/help.err" ]]
env -u DISPLAY -u WAYLAND_DISPLAY "$bin/tarn-viewer" "$src/tests/cli/fixture" --headless \
  --size 200x100 --screenshot "$scratch/x.png" | grep -q "wrote $scratch/x.png"
oiiotool --info "$scratch/x.png" | grep -q '200 x  100, 3 channel, uint8 png'
# --sequence writes every K-th frame under its number; its last one is the --screenshot.
env -u DISPLAY -u WAYLAND_DISPLAY "$bin/tarn-viewer" "$src/tests/cli/fixture" --headless \
  --size 64x32 --frames 5 --sequence "$scratch/seq" --sequence-every 2 \
  --screenshot "$scratch/last.png" >/dev/null
[[ "$(cd "$scratch/seq" && echo *)" == "frame-00000.png frame-00002.png frame-00004.png" ]]
oiiotool --info "$scratch/seq/frame-00002.png" | grep -q '64 x   32, 3 channel, uint8 png'
cmp -s "$scratch/seq/frame-00004.png" "$scratch/last.png"
# Without a display, the window mode says so in one line instead of crashing.
set +e
env -u DISPLAY -u WAYLAND_DISPLAY "$bin/tarn-viewer" "$src/tests/cli/fixture" 2>"$scratch/err"
rc=$?
set -e
[[ $rc -eq 1 ]] && grep -q '^error: display: no display' "$scratch/err"
echo "help, headless render, sequence and no-display refusal behave"
