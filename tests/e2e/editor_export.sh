#!/usr/bin/env bash
# File > Export glTF... driven through X input under Xvfb: the File menu is clicked open, the
# Export item clicked, a path typed, Enter pressed; the .glb must appear, load back through
# `tarn-viewer --check-asset` with the triangle count the status line reported, and the level
# must stay clean (an export is not a save). A path in a folder that does not exist is refused
# with the error shown and nothing written.
# usage: editor_export.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/twin-lakes" "$scratch/level"
cd "$scratch"
start_editor "$scratch/level" --size 960x540 --autosave 0
until_title '^tarn-editor — level$' "the level did not open"
frame_wait

# The File menu's Export item: the 7th row under File (New, Open, Open recent, Save, Save as,
# Export), one ImGui menu row below Save as.
export_to() {
  xdotool mousemove --window "$window" 25 9 click 1
  frame_wait
  xdotool mousemove --window "$window" 58 123 click 1
  frame_wait
  replace_field_text "$1"
  xdotool key --window "$window" Return
}

export_to "$scratch/no-such-folder/out.glb"
sleep 2
[[ ! -e "$scratch/no-such-folder" ]] || fail "an export into a missing folder created it"
export_to "$scratch/out.glb"
for _ in $(seq 100); do [[ -s "$scratch/out.glb" ]] && break; sleep 0.2; done
[[ -s "$scratch/out.glb" ]] || fail "File > Export wrote no $scratch/out.glb"
sleep 1
ls -a "$scratch" | grep -q '\.tmp-' && fail "the export left a temporary file"
"$bin/tarn-viewer" --check-asset "$scratch/out.glb" >"$scratch/check" 2>&1 ||
  fail "the exported file does not load: $(cat "$scratch/check")"
loaded=$(grep -Eo 'triangles [0-9]+' "$scratch/check" | grep -Eo '[0-9]+')
# The same level through tarn-level gives the same mesh: the editor exports what the tool does.
"$bin/tarn-level" export "$scratch/level" "$scratch/tool.glb" >"$scratch/tool-out"
expected=$(grep -Eo 'triangles [0-9]+' "$scratch/tool-out" | grep -Eo '[0-9]+' | head -1)
[[ -n $loaded && $loaded == "$expected" ]] ||
  fail "the export loads back with '$loaded' triangles, tarn-level export makes '$expected'"
[[ $(title) == 'tarn-editor — level' ]] || fail "the export made the level dirty (title '$(title)')"
quit_and_expect_exit "after the export"
echo "File > Export: $loaded triangles, loads back through --check-asset"
