#!/usr/bin/env bash
# The editor under random X input for a bounded time, driven with xdotool under Xvfb from a
# fixed seed (bash's RANDOM, seeded): tool keys and strokes, clicks and drags over the viewport
# and the panels (sliders, buttons, checkboxes), the camera (orbit, pan, wheel), undo and redo,
# the menus, Ctrl+S, Save As into new folders and Ctrl+O of a saved one. Asserts: the editor
# never crashes (a run it quits itself, from a menu, must have exited 0 and is started again),
# every exit reports 0 GL errors (the editor prints its KHR_debug count and exits 1 on any), no
# `error:` line, and every level it saved loads in tarn-viewer. Play (F5) is left out of the
# keys; a menu click may still start a viewer, which calm() closes. The end saves, then quits,
# retrying with longer waits and answering the quit question with Enter (Save) if it shows.
# usage: editor_random_input.sh BIN_DIR SOURCE_DIR [SECONDS] [SEED]
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
duration_s=${3:-60} seed=${4:-14}
source "$src/tests/e2e/editor_driver.sh"

# A random menu click may quit the editor (File > Quit on a clean level): its window goes before
# its process does, and an xdotool call aimed at the window then fails (BadWindow). That is the
# editor doing what it was asked, not a fault: wait for the process to end, and the loop checks
# its exit and starts it again. A call that fails while the editor keeps running fails the run.
xdotool() {
  local rc=0
  command xdotool "$@" || rc=$?
  ((rc == 0)) && return 0
  for _ in $(seq 50); do
    [[ -n ${editor_pid:-} ]] && kill -0 "$editor_pid" 2>/dev/null || return 0
    sleep 0.1
  done
  fail "xdotool $* failed ($rc) while the editor runs (seed $seed, after $actions actions)"
}

RANDOM=$seed
pick() { echo $((RANDOM % $1)); }                 # 0 .. N-1
between() { echo $(($1 + RANDOM % ($2 - $1 + 1))); }  # A .. B
cp -r "$src/levels/twin-lakes" "$scratch/level"
mkdir -p "$scratch/saved"
saves=0 save_as=0 starts=0 actions=0
declare -A counts=()
current=$scratch/level   # the folder the open level lives in

start() {
  start_editor "$current" --size 960x540 --autosave 20
  starts=$((starts + 1))
  until_title '^tarn-editor — ' "the editor did not open $current"
  frame_wait
}
# The editor's exit: 0 and the GL error count of 0 in its last line, or the run fails.
expect_clean_exit() {
  local rc=0
  wait "$editor_pid" || rc=$?
  editor_pid=''
  [[ $rc -eq 0 ]] || fail "the editor exited with $rc (seed $seed, after $actions actions)"
  tail -n 1 "$scratch/stdout" | grep -Eq '[;,] 0 GL errors$' ||
    fail "the editor's exit line does not report 0 GL errors: $(tail -n 1 "$scratch/stdout")"
}
calm() {  # closes whatever popup or modal a random action opened
  # A menu click can reach File > Play in tarn-viewer: the viewer it starts (the editor's
  # child) would take the keys meant for the editor. Close it, as a user would.
  pkill -P "$editor_pid" -f tarn-viewer 2>/dev/null || true
  xdotool key --window "$window" Escape
  sleep 0.2
  xdotool key --window "$window" Escape
  sleep 0.2
}
folder_of_title() {
  local name
  name=$(title | sed -n 's/^tarn-editor — \(.*\)$/\1/p' | sed 's/ \*$//')
  case $name in
    level) echo "$scratch/level" ;;
    as-*) echo "$scratch/$name" ;;
    *) echo "" ;;
  esac
}
# The folder the editor last saved to, from its "saved FOLDER" line: the title names only the
# folder's last part, and a path mistyped into Save As (Ctrl+A raced a frame, so the typed path
# was appended to the old one) makes as-N inside another folder.
last_saved_folder() { sed -n 's/^saved //p' "$scratch/stdout" | tail -n 1; }
# Ctrl+S, and once the `*` is gone a copy of the folder to check at the end.
save() {
  calm
  [[ $(title) == *' *' ]] || return 0
  xdotool key --window "$window" ctrl+s
  for _ in $(seq 100); do [[ $(title) == *' *' ]] || break; sleep 0.1; done
  local folder
  folder=$(last_saved_folder)
  if [[ $(title) != *' *' && -d $folder ]]; then
    saves=$((saves + 1))
    cp -r "$folder" "$scratch/saved/$saves"
  fi
}
save_as_new() {
  calm
  save_as=$((save_as + 1))
  xdotool key --window "$window" ctrl+shift+s
  frame_wait
  replace_field_text "$scratch/as-$save_as"
  xdotool key --window "$window" Return
  for _ in $(seq 100); do [[ $(title) == "tarn-editor — as-$save_as" ]] && break; sleep 0.1; done
  if [[ $(title) == "tarn-editor — as-$save_as" && -d $(last_saved_folder) ]]; then
    current=$(last_saved_folder)
    saves=$((saves + 1))
    cp -r "$current" "$scratch/saved/$saves"
  fi
  calm
}
open_saved() {
  calm
  local target=$scratch/level
  ((save_as > 0)) && target=$scratch/as-$(between 1 "$save_as")
  [[ -f $target/level.json ]] || target=$scratch/level
  xdotool key --window "$window" ctrl+o
  frame_wait
  replace_field_text "$target"
  xdotool key --window "$window" Return
  frame_wait
  calm  # a dirty level asks first: Esc is Cancel
}
viewport_point() { echo "$(between 260 660) $(between 90 490)"; }
panel_point() { echo "$(between 680 950) $(between 30 530)"; }
drag() {  # button, from, to: the button held across frames
  local b=$1 x0=$2 y0=$3 x1=$4 y1=$5
  xdotool mousemove --window "$window" "$x0" "$y0" mousedown "$b"
  sleep 0.2
  for k in 1 2 3 4; do
    xdotool mousemove --window "$window" $((x0 + (x1 - x0) * k / 4)) $((y0 + (y1 - y0) * k / 4))
    sleep 0.08
  done
  xdotool mouseup "$b"
}

start
keys=(p e f g s bracketleft bracketright t r m h space ctrl+z ctrl+z ctrl+shift+z ctrl+y F1 ctrl+n)
deadline=$((SECONDS + duration_s))
while ((SECONDS < deadline)); do
  if ! kill -0 "$editor_pid" 2>/dev/null; then
    # It quit (a menu's Quit on a clean level): that exit must have been clean. Go on.
    expect_clean_exit
    counts[restart]=$((${counts[restart]:-0} + 1))
    start
  fi
  actions=$((actions + 1))
  case $(pick 20) in
    0 | 1 | 2 | 3)  # a stroke over the viewport with the current tool
      read -r x0 y0 <<<"$(viewport_point)"
      read -r x1 y1 <<<"$(viewport_point)"
      drag 1 "$x0" "$y0" "$x1" "$y1"; counts[stroke]=$((${counts[stroke]:-0} + 1)) ;;
    4 | 5 | 6)  # a key from the command table
      xdotool key --window "$window" "${keys[$(pick ${#keys[@]})]}"; counts[key]=$((${counts[key]:-0} + 1)) ;;
    7)  # a click on the viewport (Fill, Select, a new surface's or a prop's place)
      read -r x y <<<"$(viewport_point)"
      xdotool mousemove --window "$window" "$x" "$y" click 1; counts[click]=$((${counts[click]:-0} + 1)) ;;
    8 | 9 | 10)  # a click or a short drag on the panels: sliders, buttons, checkboxes, lists
      read -r x y <<<"$(panel_point)"
      if (($(pick 2) == 0)); then
        xdotool mousemove --window "$window" "$x" "$y" click 1
      else
        drag 1 "$x" "$y" $((x + $(between -80 80))) "$y"
      fi
      counts[panel]=$((${counts[panel]:-0} + 1)) ;;
    11)  # the camera: orbit, pan or zoom
      read -r x0 y0 <<<"$(viewport_point)"
      read -r x1 y1 <<<"$(viewport_point)"
      case $(pick 3) in
        0) drag 3 "$x0" "$y0" "$x1" "$y1" ;;
        1) drag 2 "$x0" "$y0" "$x1" "$y1" ;;
        2) xdotool mousemove --window "$window" "$x0" "$y0" click --repeat "$(between 1 4)" $((4 + $(pick 2))) ;;
      esac
      counts[camera]=$((${counts[camera]:-0} + 1)) ;;
    12 | 13)  # a menu: open one, maybe click an item, then close whatever opened
      xdotool mousemove --window "$window" "$(between 8 220)" 10 click 1
      sleep 0.3
      (($(pick 2) == 0)) && xdotool mousemove --window "$window" "$(between 8 260)" "$(between 28 220)" click 1
      sleep 0.3
      calm; counts[menu]=$((${counts[menu]:-0} + 1)) ;;
    14 | 15) save; counts[save]=$((${counts[save]:-0} + 1)) ;;
    16) save_as_new; counts[save_as]=$((${counts[save_as]:-0} + 1)) ;;
    17) open_saved; counts[open]=$((${counts[open]:-0} + 1)) ;;
    18 | 19)  # undo or redo runs
      for _ in $(seq "$(between 1 5)"); do
        xdotool key --window "$window" "$([[ $(pick 2) == 0 ]] && echo ctrl+z || echo ctrl+shift+z)"
        sleep 0.05
      done
      counts[undo_redo]=$((${counts[undo_redo]:-0} + 1)) ;;
  esac
  sleep 0.1
done

# The end: the work saved, then a clean quit. Under load a key can land while a modal, a text
# field or a slow frame has it, so each step is checked and retried with a longer wait:
# save until the title loses its `*` (Save As into a new folder when it has none of its own),
# Ctrl+Q, and if the editor is still there the quit question may be up: Enter answers it
# with Save, after which the quit goes on.
gone_within() {  # seconds: whether the editor exits within that time
  local tenths=$(($1 * 10))
  for _ in $(seq "$tenths"); do kill -0 "$editor_pid" 2>/dev/null || return 0; sleep 0.1; done
  ! kill -0 "$editor_pid" 2>/dev/null
}
kill -0 "$editor_pid" 2>/dev/null || { expect_clean_exit; start; }
quit_tries=0
for wait_s in 5 10 15 20 30; do
  quit_tries=$((quit_tries + 1))
  calm
  last_folder=$(folder_of_title)  # where the question's Save would write
  if [[ $(title) == *' *' ]]; then
    if [[ -n $(folder_of_title) ]]; then save; else save_as_new; fi
  fi
  xdotool key --window "$window" ctrl+q
  gone_within "$wait_s" && break
  xdotool key --window "$window" Return  # the quit question's Save
  gone_within "$wait_s" && break
done
if kill -0 "$editor_pid" 2>/dev/null; then
  import -window root "${SHOTS_DIR:-$scratch}/random-input-no-quit.png" || true
  fail "the editor did not quit at the end after $quit_tries tries (title '$(title)')"
fi
expect_clean_exit
# Errors the run's own typing causes are the editor telling the user, not a fault: a path
# the driver mistyped into Open (Ctrl+A raced the frame, so the typed path was appended to the
# old one) is "file: not found". Anything else is a fault.
faults=$(grep '^error:' "$scratch/stderr" | grep -v ': file: not found' || true)
[[ -z $faults ]] || fail "the run printed an error: $(head -3 <<<"$faults")"

# Every level it saved loads.
checked=0
for folder in "$scratch/saved"/*/ "$current" ${last_folder:+"$last_folder"}; do
  [[ -d $folder ]] || continue
  "$bin/tarn-viewer" "$folder" --headless --size 64x36 --frames 1 >/dev/null 2>"$scratch/viewer.err" ||
    fail "a level the editor saved does not load ($folder): $(cat "$scratch/viewer.err")"
  checked=$((checked + 1))
done
summary=""
for k in "${!counts[@]}"; do summary+="$k ${counts[$k]}, "; done
echo "random input, seed $seed, ${duration_s} s: $actions actions ($summary$starts start(s)), $saves save(s) ($save_as Save As), $checked saved level(s) loaded, quit in $quit_tries tr(ies), 0 GL errors"
