#!/usr/bin/env bash
# The screenshots of docs/editor-walkthrough.md's "Read the terrain, fill a hollow, paint a
# stream" part, taken from the real editor in a 1280x720 window under a private Xvfb through
# xdotool (look at each before committing it). The level is made here: a 128 m square sloping
# east, with a round hollow in the middle whose rim has a notch on its east side (the spill
# point) and a channel running from the notch to the east edge.
# usage: scripts/editor-walkthrough-shots.sh BIN_DIR OUT_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) out=$(mkdir -p "$2" && cd "$2" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
scratch=$(mktemp -d)
editor_pid='' xvfb_pid=''
cleanup() {
  [[ -n $editor_pid ]] && kill "$editor_pid" 2>/dev/null || true
  [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT
source "$src/scripts/lib/private_xvfb.sh"
start_private_xvfb "$scratch" 1280x800x24
export XDG_CONFIG_HOME=$scratch/config XDG_STATE_HOME=$scratch/state

level=$scratch/hollow
mkdir -p "$level"
python3 - "$level/terrain.pgm" <<'PY'
import math, sys
n, size, top = 129, 128.0, 20.0
rows = []
for j in range(n):
    row = []
    for i in range(n):
        x, z = i * size / (n - 1), j * size / (n - 1)
        r = math.hypot(x - 64.0, z - 64.0)
        if r < 30.0:
            h = 6.0 + 8.0 * (r / 30.0) ** 2           # the hollow, its floor 6 m, its rim 14 m
        else:
            h = 14.0 - 0.12 * (r - 30.0)               # falling away outside the rim
        h -= 0.03 * (x - 64.0)                         # the whole square slopes east
        notch = math.exp(-((z - 64.0) / 5.0) ** 2) * math.exp(-((r - 30.0) / 6.0) ** 2)
        if x > 64.0:
            h -= 3.5 * notch                           # the pass out of the hollow
        if x > 94.0:
            h -= 1.5 * math.exp(-((z - 64.0) / 3.0) ** 2)  # the channel down to the edge
        row.append(round(max(0.0, min(top, h)) / top * 65535))
    rows.append(" ".join(map(str, row)))
open(sys.argv[1], "w").write("P2\n%d %d\n65535\n%s\n" % (n, n, "\n".join(rows)))
PY
oiiotool "$level/terrain.pgm" -d uint16 -o "$level/terrain.png"
rm "$level/terrain.pgm"
oiiotool --pattern constant:color=0 129x129 1 -d uint16 -o "$level/water.png"
python3 - "$src/levels/twin-lakes/level.json" "$level/level.json" <<'PY'
import json, sys
level = json.load(open(sys.argv[1]))
level["name"] = "Hollow"
level["terrain"].update({"heightmap": "terrain.png", "size_m": [128.0, 128.0], "height_m": [0.0, 20.0]})
level["water"].update({"mask": "water.png", "surfaces": []})
for key in ("cameras", "props"):
    level.pop(key, None)
json.dump(level, open(sys.argv[2], "w"), indent=2)
PY

"$bin/tarn-editor" "$level" --size 1280x720 --autosave 0 >"$scratch/stdout" 2>&1 &
editor_pid=$!
window=$(timeout 30 xdotool search --sync --pid "$editor_pid" --name 'tarn-editor')
for _ in $(seq 100); do
  [[ $(xdotool getwindowname "$window") == 'tarn-editor — hollow' ]] && break
  sleep 0.2
done
sleep 4  # the first view
shot() { sleep "${2:-2}"; import -window "$window" "$out/$1.png"; echo "$out/$1.png"; }
# The viewport spans x 320-986, y 19-695 in a 1280x720 window; the framed terrain's middle,
# the hollow, lies at its centre.
cx=653 cy=357
park() { xdotool mousemove --window "$window" 640 708; }  # on the status bar: no brush, no tooltip

# 1. The terrain view: contours every 1 m (the default for 0-20 m), slope shading.
park
xdotool key --window "$window" c
shot editor-contours 3
xdotool key --window "$window" c

# 2. Fill to spill: the preview while hovering the hollow, then the click.
xdotool key --window "$window" f
xdotool mousemove --window "$window" "$cx" "$cy"
sleep 1
xdotool mousemove --window "$window" $((cx + 3)) "$cy"
shot editor-fill-brim-preview 3
xdotool click --window "$window" 1
sleep 3
park
shot editor-fill-brim-filled 3

# 3. A stream painted with the Flow tool across the new pond, west to east towards the notch,
# seen closer (the wheel zooms).
xdotool mousemove --window "$window" "$cx" "$cy"
for _ in 1 2 3 4 5; do xdotool click --window "$window" 4; sleep 0.3; done
sleep 2
xdotool key --window "$window" v
xdotool key --window "$window" bracketright bracketright
xdotool mousemove --window "$window" $((cx - 150)) $((cy + 10))
sleep 0.5
xdotool mousedown --window "$window" 1
for dx in $(seq -140 10 150); do
  xdotool mousemove --window "$window" $((cx + dx)) $((cy + 10))
  sleep 0.08
done
xdotool mouseup --window "$window" 1
sleep 2
park
xdotool key --window "$window" m space  # the water as the game shows it, flowing
shot editor-flow-stream 4
xdotool key --window "$window" space
kill "$editor_pid"
wait "$editor_pid" 2>/dev/null || true
editor_pid=''
