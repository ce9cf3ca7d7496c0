#!/usr/bin/env bash
# A normal exit leaves nothing behind, and a crash's copy is offered with what it changes;
# driven through X input under Xvfb. The issue's case: autosave, then undo back to the saved
# state, then Ctrl+Q (no question, the level is clean) used to leave the recovery copy, and the
# next start offered it as if the editor had crashed. Here:
#  1. a stale Play folder of a crashed editor (marked, pid gone) is removed at start; an
#     unmarked one is left alone;
#  2. a stroke, the autosave writes a copy; F5 plays it from a scratch folder under TMPDIR;
#  3. Ctrl+Z back to the saved state removes the copy at once; Ctrl+Q quits without asking;
#     neither the copy nor the Play folder is left;
#  4. the next start offers nothing; a menu opened with a click closes on Esc, and Ctrl+Q with
#     a menu open quits (a menu left open used to take every key, Ctrl+Q and Esc included);
#  5. a stroke, the autosave, SIGKILL: the next start offers the copy with its time and the
#     mask samples it changes (and the screenshot shows the offer); Esc puts it off, Ctrl+Q
#     quits and the crash's copy is still there.
# SHOTS_DIR (optional): where the screenshot of the offer is copied.
# usage: editor_normal_exit.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"
recovery=$XDG_STATE_HOME/tarn/recovery
tmp=$scratch/tmp
mkdir -p "$tmp"
cp -r "$src/levels/twin-lakes" "$scratch/level"
cd "$scratch"

# A crashed editor's Play folder (its pid past the kernel's largest, so surely gone) and a
# folder with a Play-like name that this tool did not make (no marker).
dead=$(( $(cat /proc/sys/kernel/pid_max) + 1 ))
mkdir -p "$tmp/tarn-play-$dead/level" "$tmp/tarn-play-$((dead + 1))"
echo "tarn-editor play scratch of pid $dead" >"$tmp/tarn-play-$dead/.tarn-play"

editor_env=(TMPDIR="$tmp")
failure_details() { echo "--- recovery copies:"; ls -lR "$recovery" 2>/dev/null; }
# A complete copy: recovery.json is written after the level.
has_copy() { compgen -G "$recovery/*/recovery.json" >/dev/null; }
until_copy() {  # until_copy yes|no WHAT
  for _ in $(seq 100); do
    if has_copy; then [[ $1 == yes ]] && return 0; else [[ $1 == no ]] && return 0; fi
    sleep 0.1
  done
  fail "$2"
}

# 1. Stale Play folders at start.
start_editor "$scratch/level" --size 960x540 --autosave 2
until_title '^tarn-editor — level$' "the level did not open"
[[ -e $tmp/tarn-play-$dead ]] && fail "the crashed editor's Play folder was not removed at start"
[[ -d $tmp/tarn-play-$((dead + 1)) ]] || fail "a Play-like folder without the marker was removed"
frame_wait

# 2. A stroke, its autosave, Play.
stroke 300
until_title '\*$' "the stroke did not make the level dirty"
until_copy yes "no autosave after 10 s"
xdotool key --window "$window" F5
for _ in $(seq 100); do grep -q '^playing ' "$scratch/stdout" && break; sleep 0.1; done
grep -q '^playing ' "$scratch/stdout" || fail "F5 did not start the viewer"
viewer_pid=$(sed -n 's/^playing .* (pid \([0-9]*\))$/\1/p' "$scratch/stdout")
play_folder=$tmp/tarn-play-$editor_pid
[[ -f $play_folder/level/level.json ]] || fail "the unsaved level was not played from $play_folder"
kill -9 "$viewer_pid" 2>/dev/null || true
viewer_pid=''

# 3. Undo back to the saved state: the copy goes at once; Ctrl+Q quits without a question.
xdotool key --window "$window" ctrl+z
until_title '^tarn-editor — level$' "Ctrl+Z did not bring back the saved state"
until_copy no "the recovery copy is still there after undoing back to the saved state"
quit_and_expect_exit "clean level"
has_copy && fail "a normal exit left a recovery copy"
[[ -e $play_folder ]] && fail "the Play folder $play_folder is still there after the editor exited"

# 4. The next start offers nothing.
start_editor "$scratch/level" --size 960x540 --autosave 2
until_title '^tarn-editor — level$' "the level did not open the second time"
sleep 1
grep -q 'autosaved work found' "$scratch/stdout" && fail "a recovery was offered after a normal exit"
# Whether the Edit menu is open, from a shot of the window: its drop-down covers the Erase
# button below it, whose blue shows at (89, 55) when the menu is closed (focused or not) and the
# drop-down's grey when it is open. Polled, as frames are slow under load.
until_menu() {  # until_menu open|closed WHAT
  local rgb r g b i
  for i in $(seq 25); do
    import -window root "$scratch/menu-$1.png"
    rgb=$(convert "$scratch/menu-$1.png" -format '%[pixel:p{89,55}]' info:)
    IFS=, read -r r g b <<<"$(tr -dc '0-9,' <<<"$rgb")"
    [[ $1 == open ]] && ((b - r < 10)) && return 0
    [[ $1 == closed ]] && ((b - r > 25)) && return 0
    sleep 0.2
  done
  [[ -n ${SHOTS_DIR:-} ]] && cp "$scratch/menu-$1.png" "$SHOTS_DIR/"
  fail "$2 (the pixel under the menu is $rgb)"
}
until_menu closed "the Edit menu shows before it was clicked"
xdotool mousemove --window "$window" 69 10  # the menu bar's Edit, hovered first, then clicked
frame_wait
xdotool click 1
until_menu open "a click on Edit did not open its menu"
xdotool key --window "$window" Escape
until_menu closed "Esc did not close the Edit menu"
xdotool click 1  # open again: a command's key still runs with a menu open
until_menu open "a second click on Edit did not open its menu"
quit_and_expect_exit "second start, Ctrl+Q with the Edit menu open"

# 5. A crash after an autosave: the next start offers the copy and says what it changes.
start_editor "$scratch/level" --size 960x540 --autosave 2
until_title '^tarn-editor — level$' "the level did not open the third time"
frame_wait
stroke 320
until_title '\*$' "the third stroke did not make the level dirty"
until_copy yes "no autosave after the third stroke"
kill -9 "$editor_pid"
wait "$editor_pid" 2>/dev/null || true
editor_pid=''
start_editor "$scratch/level" --size 960x540 --autosave 2
for _ in $(seq 100); do grep -q 'autosaved work found' "$scratch/stdout" && break; sleep 0.1; done
offer=$(grep 'autosaved work found' "$scratch/stdout") || fail "the crash's copy was not offered"
[[ $offer =~ ^autosaved\ work\ found:\ $scratch/level:\ autosaved\ [0-9-]+\ [0-9:]+:\ mask:\ [0-9]+\ samples\ changed$ ]] ||
  fail "the offer does not give the copy's time and what it changes: '$offer'"
sleep 1.5
import -window root "$scratch/recovery-offer.png"
if [[ -n ${SHOTS_DIR:-} ]]; then cp "$scratch/recovery-offer.png" "$SHOTS_DIR/"; fi
xdotool key --window "$window" Escape
frame_wait
# The modal drops keys in the frame it closes in; under a loaded CPU (CI, parallel tests) Esc and
# Ctrl+Q can land in one frame. The level is clean, so no question can stand in the way of a
# second Ctrl+Q: send it again if the first was swallowed.
for _ in 1 2 3; do
  xdotool key --window "$window" ctrl+q
  for _ in $(seq 40); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$editor_pid" 2>/dev/null || break
done
kill -0 "$editor_pid" 2>/dev/null && fail "after putting the offer off: three Ctrl+Q did not quit"
rc=0
wait "$editor_pid" || rc=$?
editor_pid=''
[[ $rc -eq 0 ]] || fail "after putting the offer off: the editor exited with $rc after Ctrl+Q"
has_copy || fail "putting the offer off (Esc) removed the crash's copy"
echo "stale Play folder removed at start; undo to saved removed the copy; Ctrl+Q left nothing;" \
  "no offer after a normal exit; after a crash: $offer"
