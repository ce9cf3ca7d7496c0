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
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/twin-lakes" "$scratch/level"
cp "$scratch/level/water.png" "$scratch/original-water.png"
cd "$scratch"
start_editor "$scratch/level" --size 960x540 --autosave 2
same_image() { idiff -q "$1" "$2" >/dev/null 2>&1; }

until_title '^tarn-editor — level$' "the level did not open"
frame_wait

# A drag across the middle of the viewport (the terrain fills it); the result is polled for
# rather than expected after a fixed wait.
stroke 305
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
same_image "$scratch/original-water.png" "$(level_mask "$scratch/level")" &&
  fail "the saved mask did not change after a stroke"
compgen -G "$XDG_STATE_HOME/tarn/recovery/*/level.json" >/dev/null &&
  fail "the recovery copy is still there after a successful save"

xdotool key --window "$window" ctrl+z
until_title '\*$' "Ctrl+Z did not undo the saved stroke"
frame_wait
xdotool key --window "$window" ctrl+s
until_title '^tarn-editor — level$' "the second Ctrl+S did not save"
same_image "$scratch/original-water.png" "$(level_mask "$scratch/level")" ||
  fail "after Ctrl+Z and Ctrl+S the mask differs from the original"

quit_and_expect_exit "after the saves"
echo "stroke autosaved and saved, quit asked while dirty, undo saved the original mask again," \
  "Ctrl+Q exited 0; $(tail -n 1 "$scratch/stdout")"
