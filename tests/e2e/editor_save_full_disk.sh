#!/usr/bin/env bash
# Ctrl+S onto a full disk, driven through X input under Xvfb: the editor runs with an
# LD_PRELOAD shim (full_disk_shim.cpp) that makes write(2) and fwrite(3) into the level folder
# fail with ENOSPC while a flag file exists (level.json's write is the one a save reaches). The failed save must say so in one error line, keep the `*`,
# and leave the level folder exactly as it was (no temporary or half-written file beside it);
# once the disk has room again, Ctrl+S saves the work and the level loads with it.
# usage: editor_save_full_disk.sh BIN_DIR SOURCE_DIR SHIM
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd) shim=$3
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/twin-lakes" "$scratch/level"
cp -r "$scratch/level" "$scratch/level-original"
touch "$scratch/disk-full"
editor_env=(LD_PRELOAD="$shim" TARN_TEST_FULL_DISK_FLAG="$scratch/disk-full"
  TARN_TEST_FULL_DISK_DIR="$scratch/level")
cd "$scratch"
open_and_paint "$scratch/level" --size 960x540 --autosave 0

xdotool key --window "$window" ctrl+s
for _ in $(seq 100); do grep -q '^error:' "$scratch/stderr" && break; sleep 0.1; done
[[ $(grep -c '^error:' "$scratch/stderr") -eq 1 ]] || fail "the failed save did not give one error line"
grep -q 'No space left on device' "$scratch/stderr" || fail "the error does not say the disk is full"
expect_save_failed_intact "$scratch/level" "$scratch/level-original"

# Room again: the error box closes with Esc, and Ctrl+S writes the work.
xdotool key --window "$window" Escape
frame_wait
rm "$scratch/disk-full"
xdotool key --window "$window" ctrl+s
until_title '^tarn-editor — level$' "Ctrl+S after the disk had room did not save"
cmp -s "$(level_mask "$scratch/level")" "$scratch/level-original/water.png" &&
  fail "the saved mask lacks the stroke"
"$bin/tarn-viewer" "$scratch/level" --headless --size 64x36 --frames 1 >/dev/null 2>"$scratch/viewer.err" ||
  fail "the saved level does not load: $(cat "$scratch/viewer.err")"

quit_and_expect_exit "after the save"
echo "a save onto a full disk said so in one line ($(grep '^error:' "$scratch/stderr")), kept the * and the folder, and the next save wrote the work"
