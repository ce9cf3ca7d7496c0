#!/usr/bin/env bash
# The Fill tool's fill to spill and the level drag in a real window under Xvfb, driven through
# X input with xdotool. The level is made here: a 64 m square hollow shaped as an upside-down
# pyramid (ground |x - 0.5| + |z - 0.5| of the 0-20 m range), so water poured anywhere on it
# stands until it reaches the middle of an edge at 10 m: a fill that reaches the terrain's edge,
# which must ask first (Enter fills). Then: Ctrl+S and the saved level must hold one new surface
# at 10 m; Select tool, Alt+drag down, Ctrl+S: its level_m and mask must have changed; Ctrl+Z,
# Ctrl+S: both back as after the fill. Every step polls the title or the saved files.
# usage: editor_fill_and_level_drag.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

level=$scratch/level
mkdir -p "$level"
oiiotool --pattern fill:left=0:right=1 65x65 1 --subc 0.5 --abs \
  --pattern fill:top=0:bottom=1 65x65 1 --subc 0.5 --abs --add -d uint16 -o "$level/terrain.png"
oiiotool --pattern constant:color=0 65x65 1 -d uint16 -o "$level/water.png"
python3 - "$src/levels/twin-lakes/level.json" "$level/level.json" <<'PY'
import json, sys
level = json.load(open(sys.argv[1]))
level["name"] = "Hollow"
level["terrain"].update({"heightmap": "terrain.png", "size_m": [64.0, 64.0], "height_m": [0.0, 20.0]})
level["water"].update({"mask": "water.png", "surfaces": []})
for key in ("cameras", "props"):
    level.pop(key, None)
json.dump(level, open(sys.argv[2], "w"), indent=2)
PY
# The saved level's surfaces as "id level_m" lines.
surfaces() {
  python3 -c 'import json,sys
for s in json.load(open(sys.argv[1]))["water"]["surfaces"]: print(s["id"], s["level_m"])' \
    "$level/level.json"
}
same_image() { idiff -q "$1" "$2" >/dev/null 2>&1; }
save_and_wait() {
  xdotool key --window "$window" ctrl+s
  until_title '^tarn-editor — level$' "$1"
}

start_editor "$level" --size 960x540 --autosave 0
until_title '^tarn-editor — level$' "the level did not open"
frame_wait
# The viewport spans x 240-740, y 19-515 at this size; the framed terrain fills its middle.
cx=490 cy=260

xdotool key --window "$window" g  # the Fill tool
xdotool mousemove --window "$window" "$cx" "$cy"
frame_wait
xdotool mousemove --window "$window" $((cx + 4)) "$cy"
frame_wait
xdotool click --window "$window" 1
# The fill reaches the terrain's edge: nothing changes until the question is answered.
sleep 2
[[ $(title) == 'tarn-editor — level' ]] || fail "the fill to the edge did not ask first"
xdotool key --window "$window" Return
until_title '\*$' "Enter in the edge question did not fill"
save_and_wait "Ctrl+S after the fill did not save"
read -r id level_m < <(surfaces)
[[ $(surfaces | wc -l) -eq 1 ]] || fail "expected one surface after the fill: $(surfaces)"
python3 -c "import sys; sys.exit(abs(float(sys.argv[1]) - 10.0) > 0.01)" "$level_m" ||
  fail "the new surface is at $level_m m, not the spill level 10 m"
cp "$(level_mask "$level")" "$scratch/filled-water.png"

# Select tool, Alt+left drag downwards: the level goes down, the water shrinks.
xdotool key --window "$window" s
frame_wait
xdotool mousemove --window "$window" "$cx" "$cy" keydown alt
sleep 0.3
xdotool mousedown 1
frame_wait
for dy in 10 20 30 40 50 60; do xdotool mousemove --window "$window" "$cx" $((cy + dy)); sleep 0.1; done
frame_wait
xdotool mouseup 1
sleep 0.3
xdotool keyup alt
until_title '\*$' "the level drag did not make the level dirty"
save_and_wait "Ctrl+S after the level drag did not save"
read -r id dragged_m < <(surfaces)
python3 -c "import sys; sys.exit(not float(sys.argv[1]) < 9.5)" "$dragged_m" ||
  fail "after dragging down the level is $dragged_m m (it was 10 m)"
same_image "$scratch/filled-water.png" "$(level_mask "$level")" &&
  fail "the level drag did not change the mask"

# One undo takes the whole drag back.
xdotool key --window "$window" ctrl+z
until_title '\*$' "Ctrl+Z did not undo the level drag"
save_and_wait "Ctrl+S after the undo did not save"
read -r id undone_m < <(surfaces)
python3 -c "import sys; sys.exit(abs(float(sys.argv[1]) - 10.0) > 0.01)" "$undone_m" ||
  fail "after one Ctrl+Z the level is $undone_m m, not 10 m"
same_image "$scratch/filled-water.png" "$(level_mask "$level")" ||
  fail "after one Ctrl+Z the mask differs from the filled one"

quit_and_expect_exit "after the fill and the drag"
echo "fill to spill asked at the edge and made a surface at $level_m m; the level drag took it" \
  "to $dragged_m m and changed the mask; one Ctrl+Z put both back; Ctrl+Q exited 0"
