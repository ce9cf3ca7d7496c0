#!/usr/bin/env bash
# The viewer in a real window under Xvfb, driven through X input with xdotool as a person
# would: F1 hides the HUD, nothing moves by itself, clicks on water drop ripples, a left drag orbits the
# camera, Tab switches to the fly camera and W moves it, F12 saves a screenshot, H switches
# the heights view, Esc quits with exit code 0, and --sequence saves what the window shows.
# usage: viewer_controls.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
scratch=$(mktemp -d)
cleanup() {
  [[ -n ${viewer_pid:-} ]] && kill "$viewer_pid" 2>/dev/null || true
  [[ -n ${xvfb_pid:-} ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT

source "$src/scripts/lib/private_xvfb.sh"
start_private_xvfb "$scratch" 1024x768x24

cd "$scratch"
"$bin/tarn-viewer" "$src/levels/twin-lakes" --size 960x540 >"$scratch/stdout" 2>"$scratch/stderr" &
viewer_pid=$!
window=$(timeout 30 xdotool search --sync --name 'tarn-viewer')
frame_wait() { sleep 0.6; }  # a few frame times on llvmpipe
frame_wait

shot() { import -window "$window" "$scratch/$1.png"; }
differs() {  # differs A B: true when the two screenshots are clearly different
  local rms
  rms=$(compare -metric RMSE "$scratch/$1.png" "$scratch/$2.png" null: 2>&1 | sed 's/.*(\(.*\))/\1/')
  awk -v r="$rms" 'BEGIN { exit !(r > 0.01) }'
}

pixels_changed() {  # pixels_changed A B: how many pixels differ by more than 2 %
  compare -metric AE -fuzz 2% "$scratch/$1.png" "$scratch/$2.png" null: 2>&1 || true
}

# The first frame can take seconds on a loaded machine: wait until the window shows the scene
# (its sky is never black) before comparing frames.
for _ in $(seq 60); do
  shot first
  mean=$(convert "$scratch/first.png" -format '%[fx:mean]' info:)
  awk -v m="$mean" 'BEGIN { exit !(m > 0.1) }' && break
  sleep 0.5
done

# F1 hides the HUD (its fps counter changes every frame). Then, with a still camera, only
# the water's small animated ripples change: less than 0.5 % of the picture between two
# frames (a camera that drifts changes most of it).
xdotool key --window "$window" F1
still=-1
for _ in $(seq 20); do
  shot calm
  frame_wait
  shot start
  still=$(pixels_changed calm start)
  ((still < 960 * 540 / 200)) && break
done
((still < 960 * 540 / 200)) || { echo "the view keeps changing with no input ($still pixels)" >&2; exit 1; }

# Clicks over a grid of points: those on land do nothing, those on water drop ripples.
for y in 140 270 400; do
  for x in 160 320 480 640 800; do
    xdotool mousemove --window "$window" "$x" "$y" click 1
    sleep 0.3
  done
done
frame_wait
shot clicked
changed=$(pixels_changed start clicked)
# From the overview a ripple is a pixel or two, so the viewer's log line says where it went:
# the lower lake lies under the grid point (480, 400).
grep -q '^ripple at (.*) m on Lower lake$' "$scratch/stdout" ||
  { echo "clicking the lower lake dropped no ripple:" >&2; cat "$scratch/stdout" "$scratch/stderr" >&2; exit 1; }
# ...and only ripples: clicks must not move the camera.
((changed < 960 * 540 / 50)) || { echo "clicks changed $changed pixels: the view moved" >&2; exit 1; }
frame_wait
shot start

# Frames can take a while on llvmpipe: the button stays down across several of them, and
# the result is polled for rather than expected after a fixed wait.
xdotool mousemove --window "$window" 480 320 mousedown 1
frame_wait
for x in 520 560 600 640 680; do xdotool mousemove --window "$window" "$x" 320; sleep 0.1; done
frame_wait
xdotool mouseup 1
eventually() {  # eventually BEFORE AFTER: poll screenshots AFTER until they differ from BEFORE
  for _ in $(seq 20); do
    frame_wait
    shot "$2"
    differs "$1" "$2" && return 0
  done
  return 1
}
eventually start orbited || { echo "a left drag did not move the orbit camera" >&2; exit 1; }

xdotool key --window "$window" Tab
frame_wait
xdotool keydown --window "$window" w
sleep 0.8
xdotool keyup --window "$window" w
eventually orbited flown || { echo "Tab then W did not move the fly camera" >&2; exit 1; }

xdotool key --window "$window" F12
for _ in $(seq 50); do [[ -s "$scratch/tarn-screenshot-1.png" ]] && break; sleep 0.1; done
test -s "$scratch/tarn-screenshot-1.png" || { echo "F12 wrote no screenshot" >&2; exit 1; }

# H switches the heights view on and off again: two taps at once, both counted.
xdotool key --window "$window" h h
for _ in $(seq 50); do grep -q '^heights view off$' "$scratch/stdout" && break; sleep 0.1; done
grep -q '^heights view on$' "$scratch/stdout" && grep -q '^heights view off$' "$scratch/stdout" ||
  { echo "two taps of H did not switch the heights view on and off" >&2; cat "$scratch/stdout" >&2; exit 1; }

xdotool key --window "$window" Escape
for _ in $(seq 100); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$viewer_pid" 2>/dev/null; then
  echo "the viewer was still running 10 s after Esc" >&2
  exit 1
fi
rc=0
wait "$viewer_pid" || rc=$?
viewer_pid=
[[ $rc -eq 0 ]] || { echo "viewer exited with $rc after Esc" >&2; cat "$scratch/stderr" >&2; exit 1; }
# --sequence in a window saves what the window shows: the HUD and overlay, which --screenshot
# (the scene alone) leaves out.
"$bin/tarn-viewer" "$src/tests/cli/fixture" --size 320x180 --frames 4 --overlay \
  --sequence "$scratch/seq" --screenshot "$scratch/scene.png" >/dev/null 2>"$scratch/stderr" \
  || { echo "the viewer failed writing a window sequence" >&2; cat "$scratch/stderr" >&2; exit 1; }
[[ $(ls "$scratch/seq" | wc -l) -eq 4 ]] || { echo "the window sequence is not 4 frames" >&2; exit 1; }
cp "$scratch/seq/frame-00003.png" "$scratch/shown.png"
differs scene shown || { echo "the window sequence shows no HUD or overlay" >&2; exit 1; }
echo "clicks drop ripples ($changed pixels changed); orbit drag, Tab + W fly, F12, H, Esc and a window --sequence work"
