#!/usr/bin/env bash
# The editor in a real window under Xvfb, driven through X input with xdotool as a person
# would: open a copy of a sample level, drag a stroke over the terrain (the Paint tool and the
# first surface are active at start), check the autosave wrote a recovery copy and kept the `*`,
# Ctrl+Q asks about the unsaved changes (Esc cancels), Ctrl+S and check the saved mask changed
# and the recovery copy is gone; Ctrl+Z, Ctrl+S and check it equals the original again; Ctrl+Q
# exits with code 0.
# usage: editor_edit_save.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
scratch=$(mktemp -d)
cleanup() {
  [[ -n ${editor_pid:-} ]] && kill "$editor_pid" 2>/dev/null || true
  [[ -n ${xvfb_pid:-} ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT
fail() {
  echo "$*" >&2
  echo "--- editor stdout:" >&2; cat "$scratch/stdout" >&2 || true
  echo "--- editor stderr:" >&2; cat "$scratch/stderr" >&2 || true
  exit 1
}

source "$src/scripts/lib/private_xvfb.sh"
start_private_xvfb "$scratch" 1024x768x24
# Recent files and recovery copies stay in the scratch folder.
export XDG_CONFIG_HOME=$scratch/config XDG_STATE_HOME=$scratch/state

cp -r "$src/levels/twin-lakes" "$scratch/level"
cp "$scratch/level/water.png" "$scratch/original-water.png"
cd "$scratch"
"$bin/tarn-editor" "$scratch/level" --size 960x540 --autosave 2 >"$scratch/stdout" 2>"$scratch/stderr" &
editor_pid=$!
window=$(timeout 30 xdotool search --sync --name 'tarn-editor')

frame_wait() { sleep 0.6; }  # a few frame times on llvmpipe
title() { xdotool getwindowname "$window"; }
# until_title PATTERN WHAT: polls the window title (the editor shows "level *" while dirty).
until_title() {
  for _ in $(seq 100); do
    [[ $(title) =~ $1 ]] && return 0
    sleep 0.1
  done
  fail "$2 (title: '$(title)')"
}
same_image() { idiff -q "$1" "$2" >/dev/null 2>&1; }

until_title '^tarn-editor — level$' "the level did not open"
frame_wait

# A drag across the middle of the viewport (the terrain fills it): the button stays down
# across several frames, and the result is polled for rather than expected after a fixed wait.
xdotool mousemove --window "$window" 420 300 mousedown 1
frame_wait
for x in 440 460 480 500 520 540 560; do xdotool mousemove --window "$window" "$x" 310; sleep 0.1; done
frame_wait
xdotool mouseup 1
until_title '\*$' "the stroke did not make the level dirty"
frame_wait

# Autosave (every 2 s here) writes a recovery copy and never clears the `*`.
for _ in $(seq 100); do compgen -G "$XDG_STATE_HOME/tarn/recovery/*/level.json" >/dev/null && break; sleep 0.1; done
compgen -G "$XDG_STATE_HOME/tarn/recovery/*/level.json" >/dev/null || fail "no autosave after 10 s"
[[ $(title) == *'*' ]] || fail "the autosave cleared the unsaved mark"

# Ctrl+Q with unsaved changes asks first (Save / Don't save / Cancel); Esc cancels.
xdotool key --window "$window" ctrl+q
sleep 2
kill -0 "$editor_pid" 2>/dev/null || fail "Ctrl+Q with unsaved changes quit without asking"
xdotool key --window "$window" Escape
frame_wait

xdotool key --window "$window" ctrl+s
until_title '^tarn-editor — level$' "Ctrl+S did not save"
same_image "$scratch/original-water.png" "$scratch/level/water.png" &&
  fail "the saved mask did not change after a stroke"
compgen -G "$XDG_STATE_HOME/tarn/recovery/*/level.json" >/dev/null &&
  fail "the recovery copy is still there after a successful save"

xdotool key --window "$window" ctrl+z
until_title '\*$' "Ctrl+Z did not undo the saved stroke"
frame_wait
xdotool key --window "$window" ctrl+s
until_title '^tarn-editor — level$' "the second Ctrl+S did not save"
same_image "$scratch/original-water.png" "$scratch/level/water.png" ||
  fail "after Ctrl+Z and Ctrl+S the mask differs from the original"

xdotool key --window "$window" ctrl+q
for _ in $(seq 100); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$editor_pid" 2>/dev/null && fail "the editor was still running 10 s after Ctrl+Q"
rc=0
wait "$editor_pid" || rc=$?
editor_pid=
[[ $rc -eq 0 ]] || fail "the editor exited with $rc after Ctrl+Q"
echo "stroke autosaved and saved, quit asked while dirty, undo saved the original mask again," \
  "Ctrl+Q exited 0; $(tail -n 1 "$scratch/stdout")"
