#!/usr/bin/env bash
# Ctrl+S into a level folder the editor may not write, driven through X input under Xvfb: the
# editor says "error: <folder>: folder is not writable" (not the image writer's complaint
# about a temporary file), keeps the `*`, leaves the folder as it was and offers Save As;
# Enter takes the offer, and the level is saved into another folder. Root writes into
# read-only folders, so as root the editor runs as user nobody (setpriv).
# SHOTS_DIR (optional): where the screenshot of the offer is copied.
# usage: editor_save_not_writable.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/twin-lakes" "$scratch/level"
mkdir -p "$scratch/mine" "$XDG_CONFIG_HOME" "$XDG_STATE_HOME" "$scratch/cache"
if [[ $(id -u) -eq 0 ]]; then
  # The level stays root's (not writable for nobody); the rest is nobody's.
  chmod a+rx "$scratch"
  chown -R 65534:65534 "$scratch/mine" "$XDG_CONFIG_HOME" "$XDG_STATE_HOME" "$scratch/cache"
  editor_env=(XDG_CACHE_HOME="$scratch/cache" setpriv --reuid=65534 --regid=65534 --clear-groups)
else
  chmod a-w "$scratch/level"
  editor_env=(XDG_CACHE_HOME="$scratch/cache")
fi
cp -r "$scratch/level" "$scratch/level-original"
cd "$scratch"
open_and_paint "$scratch/level" --size 960x540 --autosave 0

xdotool key --window "$window" ctrl+s
for _ in $(seq 100); do grep -q 'not writable' "$scratch/stderr" && break; sleep 0.1; done
grep -qx "error: $scratch/level: folder is not writable" "$scratch/stderr" ||
  fail "Ctrl+S into a folder that is not writable did not say so in one line"
grep -q 'tmp-' "$scratch/stderr" && fail "the error names a temporary file"
expect_save_failed_intact "$scratch/level" "$scratch/level-original"
import -window root "$scratch/not-writable.png"
if [[ -n ${SHOTS_DIR:-} ]]; then cp "$scratch/not-writable.png" "$SHOTS_DIR/"; fi

# Enter takes the offer: Save As, prefilled with the folder; another folder is typed in.
xdotool key --window "$window" Return
frame_wait
replace_field_text "$scratch/mine/copy"
xdotool key --window "$window" Return
until_title '^tarn-editor — copy$' "Save As from the offer did not save into another folder"
[[ -f $scratch/mine/copy/level.json ]] || fail "no level.json in the folder saved to"
cmp -s "$scratch/mine/copy/water.png" "$scratch/level/water.png" && fail "the saved copy lacks the stroke"

quit_and_expect_exit "after Save As"
echo "a save into a folder that is not writable said so ($(grep 'not writable' "$scratch/stderr")), kept the level, and Save As saved it elsewhere"
