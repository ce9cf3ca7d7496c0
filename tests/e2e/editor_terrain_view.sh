#!/usr/bin/env bash
# The terrain view (C) in a real window under Xvfb: the viewport with it on must differ from the
# viewport with it off (contour lines and slope shading drawn over Terraces), and pressing C
# again must give the first image back. Only the viewport is compared: the status bar's frame
# time changes every frame.
# usage: editor_terrain_view.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/terraces" "$scratch/level"
start_editor "$scratch/level" --size 960x540 --autosave 0
until_title '^tarn-editor — level$' "the level did not open"
# The cursor rests on the status bar: no brush ring in the viewport, no tooltip over it.
xdotool mousemove --window "$window" 600 530
sleep 2
# The viewport spans x 240-740, y 19-515 at this size (editor_fill_and_level_drag.sh).
shot() {
  import -window "$window" "$scratch/$1-window.png"
  convert "$scratch/$1-window.png" -crop 480x470+250+30 +repage "$scratch/$1.png"
}
# Pixels that differ by more than 2 %.
differing() { compare -metric AE -fuzz 2% "$scratch/$1.png" "$scratch/$2.png" null: 2>&1 || true; }
failure_details() { echo "differing pixels: off/on $(differing off on), off/off-again $(differing off off-again)"; }

# The title shows the level before its first view is drawn: wait until the viewport is still.
shot off
for _ in $(seq 20); do
  sleep 1
  shot off-again
  (($(differing off off-again) < 50)) && break
  mv "$scratch/off-again.png" "$scratch/off.png"
done
xdotool key --window "$window" c
sleep 2
shot on
xdotool key --window "$window" c
sleep 2
shot off-again

on_pixels=$(differing off on)
again_pixels=$(differing off off-again)
# Contours and slope shading cover a good part of Terraces' slopes: thousands of pixels.
((on_pixels > 5000)) || fail "the terrain view changed only $on_pixels pixels of the viewport"
((again_pixels < 50)) || fail "C again left $again_pixels pixels changed"
quit_and_expect_exit "after the terrain view"
echo "terrain view: $on_pixels pixels changed when on, $again_pixels after turning it off"
