#!/usr/bin/env bash
# Save As onto a folder that holds another level, driven through X input under Xvfb: the
# editor asks "Replace level?" first (Esc cancels and nothing on disk changes), Enter replaces,
# the replaced level is kept as the .bak files, and a later stroke and Ctrl+S leave those .bak
# files as they were (the issue's case: they used to be replaced by the first save).
# SHOTS_DIR (optional): where the screenshot of the question is copied.
# usage: editor_save_as_replace.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/twin-lakes" "$scratch/level"
cp -r "$src/levels/terraces" "$scratch/other"
cp -r "$scratch/other" "$scratch/other-original"
cd "$scratch"
start_editor "$scratch/level" --size 960x540 --autosave 0

# The other folder's level files are still those it had.
other_is_original() {
  for f in level.json terrain.png water.png; do
    cmp -s "$scratch/other/$f" "$scratch/other-original/$f" || return 1
  done
}
# Ctrl+Shift+S, replace the folder field's text with $scratch/other, Enter.
save_as_other() {
  xdotool key --window "$window" ctrl+shift+s
  frame_wait
  replace_field_text "$scratch/other"
  xdotool key --window "$window" Return
  frame_wait
}

until_title '^tarn-editor — level$' "the level did not open"
frame_wait
stroke 300
until_title '^tarn-editor — level \*$' "the stroke did not make the level dirty"
frame_wait

# First try: the question comes, Esc answers Cancel, nothing is written.
save_as_other
sleep 1
other_is_original || fail "Save As wrote into a folder holding a level before asking"
[[ $(title) == 'tarn-editor — level *' ]] || fail "the document changed before the question was answered (title '$(title)')"
import -window root "$scratch/replace-question.png"
if [[ -n ${SHOTS_DIR:-} ]]; then cp "$scratch/replace-question.png" "$SHOTS_DIR/"; fi
xdotool key --window "$window" Escape
sleep 1
other_is_original || fail "Cancel still replaced the other level"
[[ $(title) == 'tarn-editor — level *' ]] || fail "Cancel changed the document (title '$(title)')"

# Second try: Enter answers Replace. The replaced level is kept as the .bak files.
save_as_other
xdotool key --window "$window" Return
until_title '^tarn-editor — other$' "Replace did not save into the other folder"
other_is_original && fail "Replace left the other folder as it was"
for f in level.json terrain.png water.png; do
  cmp -s "$scratch/other/$f.bak" "$scratch/other-original/$f" ||
    fail "$f.bak is not the replaced level's $f"
done
grep -q '"name": "Twin Lakes"' "$scratch/other/level.json" || fail "the other folder does not hold the saved level"

# A stroke and Ctrl+S: the .bak files still hold the replaced level, not the first save.
frame_wait
stroke 360
until_title '^tarn-editor — other \*$' "the second stroke did not make the level dirty"
cp "$(level_mask "$scratch/other")" "$scratch/first-save-water.png"
xdotool key --window "$window" ctrl+s
until_title '^tarn-editor — other$' "Ctrl+S did not save"
cmp -s "$(level_mask "$scratch/other")" "$scratch/first-save-water.png" && fail "Ctrl+S did not write the new stroke"
for f in level.json terrain.png water.png; do
  cmp -s "$scratch/other/$f.bak" "$scratch/other-original/$f" ||
    fail "after Ctrl+S, $f.bak is no longer the replaced level's $f"
done
# The level it came from is untouched.
cmp -s "$scratch/level/water.png" "$src/levels/twin-lakes/water.png" || fail "the source level changed"

quit_and_expect_exit "after the saves"
echo "Save As onto a level asked first, Cancel kept it, Replace kept it as .bak through a later Ctrl+S"
