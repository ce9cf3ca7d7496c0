#!/usr/bin/env bash
# The Open dialog's Recent list in a real window under Xvfb, driven through X input with
# xdotool. The recent files list holds a level that is gone (first) and a copy of Terraces in a
# folder `pond-a` (second). The editor starts with no level:
#  1. Ctrl+O, a click on the gone level's entry: its one-line `error:` (on stderr and in the
#     status line, with the Error box; Enter closes it) and still no level;
#  2. Ctrl+O, a click on pond-a's entry: pond-a opens;
#  3. a stroke makes it dirty; Ctrl+O and a click on its entry (now first) asks about the
#     unsaved changes first: Enter saves them, then pond-a opens again, clean, with the stroke
#     in its saved mask; Ctrl+Q.
# usage: editor_open_recent.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

cp -r "$src/levels/terraces" "$scratch/pond-a"
gone=$scratch/gone-level
mkdir -p "$XDG_CONFIG_HOME/tarn"
printf '{ "format": "tarn-recent-files", "version": 1, "levels": ["%s", "%s"] }\n' \
  "$gone" "$scratch/pond-a" >"$XDG_CONFIG_HOME/tarn/recent.json"

# The Open dialog at this window size: centred, so with two Recent entries the first is at
# y 288 and the next one text line (17 px) below.
recent_first_y=288
open_dialog() {
  xdotool key --window "$window" ctrl+o
  frame_wait
  frame_wait
}
click_recent() {  # click_recent INDEX (0: the first entry)
  xdotool mousemove --window "$window" 300 $((recent_first_y + 17 * $1))
  frame_wait
  xdotool click --window "$window" 1
}

start_editor --size 960x540 --autosave 0
until_title '^tarn-editor$' "the editor did not start"
frame_wait

open_dialog
click_recent 0
for _ in $(seq 50); do grep -q "^error: .*gone-level" "$scratch/stderr" && break; sleep 0.1; done
grep -q "^error: .*gone-level" "$scratch/stderr" ||
  fail "a click on the gone level's Recent entry gave no error line naming it"
[[ $(grep -c '^error:' "$scratch/stderr") -eq 1 ]] || fail "expected one error line"
[[ $(title) == 'tarn-editor' ]] || fail "after the gone level the title is '$(title)'"
xdotool key --window "$window" Return  # the Error box's OK
frame_wait

open_dialog
click_recent 1
until_title '^tarn-editor — pond-a$' "a click on pond-a's Recent entry did not open it"
frame_wait

stroke 300
until_title '^tarn-editor — pond-a \*$' "the stroke did not make pond-a dirty"
open_dialog
click_recent 0  # pond-a, first since it was opened
frame_wait
xdotool key --window "$window" Return  # Save, in the unsaved-changes question
until_title '^tarn-editor — pond-a$' \
  "a Recent entry with unsaved changes did not ask, save and reopen (title '$(title)')"
for _ in $(seq 50); do [[ $(grep -c '^opening pond-a:' "$scratch/stdout") -ge 2 ]] && break; sleep 0.1; done
[[ $(grep -c '^opening pond-a:' "$scratch/stdout") -ge 2 ]] || fail "pond-a was not opened again"
[[ $(grep -c "^saved .*pond-a" "$scratch/stdout") -eq 1 ]] || fail "the question's Save did not save"
idiff -q "$src/levels/terraces/water.png" "$(level_mask "$scratch/pond-a")" >/dev/null 2>&1 &&
  fail "the stroke is not in the saved pond-a: the work was lost"
quit_and_expect_exit "after the Recent entries"
echo "the gone level's Recent entry gave one error line; pond-a's opened it; with unsaved" \
  "changes its entry asked first, Enter saved the stroke and pond-a opened again; Ctrl+Q exited 0"
