#!/usr/bin/env bash
# Frame selected in a real window under Xvfb, driven through X input with xdotool. The level is
# made here: 65 x 65 samples 1 m apart with two surfaces painted into its mask, Pond (id 1,
# samples x 44..56, z 8..16, at 6 m) and Marsh (id 2, samples x 4..30, z 30..60, at 7 m). The
# editor opens with the whole terrain framed and Pond selected. F must move the camera onto
# Pond's painted water (its target at the painted samples' centre, x 50 z 12, close enough that
# a 7.2 m-radius sphere fills the view); R frames the whole terrain again; a double-click on
# Marsh in the surface list must frame Marsh (x 17 z 45). The camera is read from the line the
# editor prints on stdout for each framing ("framed surface ID NAME: camera target (x, y, z) m,
# distance D m; ...").
# usage: editor_frame_selected.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

level=$scratch/level
mkdir -p "$level"
oiiotool --pattern fill:left=0.1:right=0.3 65x65 1 -d uint16 -o "$level/terrain.png"
python3 - "$scratch/water.pgm" <<'PY'
import struct, sys
w = h = 65
ids = [[0] * w for _ in range(h)]
for j in range(8, 17):
    for i in range(44, 57): ids[j][i] = 1
for j in range(30, 61):
    for i in range(4, 31): ids[j][i] = 2
with open(sys.argv[1], "wb") as out:
    out.write(b"P5 %d %d 65535\n" % (w, h))
    for row in ids: out.write(struct.pack(">%dH" % w, *row))
PY
oiiotool "$scratch/water.pgm" -d uint16 -o "$level/water.png"
python3 - "$src/levels/twin-lakes/level.json" "$level/level.json" <<'PY'
import json, sys
level = json.load(open(sys.argv[1]))
level["name"] = "Two ponds"
level["terrain"].update({"heightmap": "terrain.png", "size_m": [64.0, 64.0], "height_m": [0.0, 20.0]})
template = level["water"]["surfaces"][0]
surfaces = []
for sid, name, level_m in ((1, "Pond", 6.0), (2, "Marsh", 7.0)):
    s = dict(template)
    s.update({"id": sid, "name": name, "level_m": level_m})
    surfaces.append(s)
level["water"].update({"mask": "water.png", "surfaces": surfaces})
for key in ("cameras", "props"):
    level.pop(key, None)
json.dump(level, open(sys.argv[2], "w"), indent=2)
PY

# The last "framed surface ID" line's target x, z and distance, as "x z distance".
framed() {
  sed -n "s/^framed surface $1 [^:]*: camera target (\([-0-9.]*\), [-0-9.]*, \([-0-9.]*\)) m, distance \([0-9.]*\) m.*/\1 \2 \3/p" \
    "$scratch/stdout" | tail -n 1
}
until_framed() {  # until_framed ID WHAT
  for _ in $(seq 100); do
    [[ -n $(framed "$1") ]] && return 0
    sleep 0.1
  done
  fail "$2"
}
near() { python3 -c "import sys; sys.exit(abs(float(sys.argv[1]) - float(sys.argv[2])) > float(sys.argv[3]))" "$@"; }

start_editor "$level" --size 960x540 --autosave 0
until_title '^tarn-editor — level$' "the level did not open"
frame_wait
frame_wait

# The viewport spans x 240-740 at this size: the key goes to the viewport, not a text field.
xdotool mousemove --window "$window" 490 260
frame_wait
xdotool key --window "$window" f
until_framed 1 "F did not frame the selected surface (no 'framed surface 1' line on stdout)"
read -r x z distance < <(framed 1)
near "$x" 50 0.05 && near "$z" 12 0.05 ||
  fail "F framed Pond with the camera's target at x $x z $z, not its painted water's centre (50, 12)"
# The whole 64 m terrain is framed from about 100 m; Pond's 7.2 m radius from under 25 m.
python3 -c "import sys; sys.exit(not 10 < float(sys.argv[1]) < 25)" "$distance" ||
  fail "F framed Pond from $distance m, not close enough to fill the view with it"

# R frames the terrain again; a double-click on Marsh's row in the surface list frames Marsh.
xdotool key --window "$window" r
frame_wait
# The surface list's rows, in the left panel at this size (below the Mask tint and Terrain view
# rows): Pond's at y 219, Marsh's at 237.
xdotool mousemove --window "$window" 100 237
frame_wait
xdotool click --window "$window" --repeat 2 --delay 100 1
until_framed 2 "a double-click on Marsh in the surface list did not frame it"
read -r x z distance < <(framed 2)
near "$x" 17 0.05 && near "$z" 45 0.05 ||
  fail "the double-click framed Marsh at x $x z $z, not its painted water's centre (17, 45)"

quit_and_expect_exit "after framing"
echo "F framed Pond (target $(framed 1)); a double-click in the list framed Marsh" \
  "(target $(framed 2)); Ctrl+Q exited 0"
