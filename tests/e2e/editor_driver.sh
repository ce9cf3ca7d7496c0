# Sourced by the editor's e2e scripts, after `set -euo pipefail` and with `bin` (the folder
# holding tarn-editor) and `src` (the source tree) set. It makes the scratch folder (removed on
# exit together with the editor, a viewer the test started and the X server), starts a private
# Xvfb, keeps recent files and recovery copies inside the scratch folder, and defines:
#   start_editor ARGS...     tarn-editor ARGS under `env "${editor_env[@]}"` (default none),
#                            stdout/stderr to $scratch/stdout|stderr; sets editor_pid, window
#   fail MESSAGE             prints it, the editor's output and failure_details (if the script
#                            defines that function), exits 1
#   frame_wait               a few frame times on llvmpipe
#   title / until_title RE WHAT   the window title / poll it (the editor shows "level *" while dirty)
#   until_opened WHAT        waits (60 s) for the open's timing line on stdout: the level's first
#                            view is drawn (the title shows before that; under load it takes s)
#   stroke Y                 a left drag across the viewport at height Y (the Paint tool is on)
#   quit_and_expect_exit WHAT     Ctrl+Q, then the editor must exit 0 within 10 s
#   replace_field_text TEXT  Ctrl+A in the focused text field, then types TEXT over it
#   open_and_paint LEVEL ARGS...  start_editor on the folder LEVEL (named "level"), waits for
#                            it to open, paints a stroke and waits for the `*`
#   expect_save_failed_intact LEVEL ORIGINAL  after a failed Ctrl+S: the title keeps its `*` and
#                            the folder LEVEL is byte for byte the copy ORIGINAL
scratch=$(mktemp -d)
editor_pid='' viewer_pid='' xvfb_pid=''
editor_env=()
cleanup() {
  [[ -n ${editor_pid:-} ]] && kill -9 "$editor_pid" 2>/dev/null || true
  [[ -n ${viewer_pid:-} ]] && kill -9 "$viewer_pid" 2>/dev/null || true
  [[ -n ${xvfb_pid:-} ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT
fail() {
  echo "$*" >&2
  echo "--- editor stdout:" >&2; cat "$scratch/stdout" >&2 || true
  echo "--- editor stderr:" >&2; cat "$scratch/stderr" >&2 || true
  if declare -F failure_details >/dev/null; then failure_details >&2 || true; fi
  exit 1
}

source "$src/scripts/lib/private_xvfb.sh"
start_private_xvfb "$scratch" 1024x768x24
export XDG_CONFIG_HOME=$scratch/config XDG_STATE_HOME=$scratch/state

start_editor() {
  env "${editor_env[@]}" "$bin/tarn-editor" "$@" >"$scratch/stdout" 2>"$scratch/stderr" &
  editor_pid=$!
  window=$(timeout 30 xdotool search --sync --pid "$editor_pid" --name 'tarn-editor')
}
frame_wait() { sleep 0.6; }
# The path of the water mask a level folder's level.json names: a save over a level writes a
# changed mask as water-<hash>.png (docs/level-format.md, "Saving").
level_mask() {
  local name
  name=$(sed -n 's/^ *"mask": "\(.*\)",$/\1/p' "$1/level.json")
  [[ -n $name ]] || fail "$1/level.json names no mask"
  printf '%s/%s\n' "$1" "$name"
}
title() { xdotool getwindowname "$window"; }
until_title() {
  for _ in $(seq 100); do
    [[ $(title) =~ $1 ]] && return 0
    sleep 0.1
  done
  fail "$2 (title: '$(title)')"
}
until_opened() {
  for _ in $(seq 600); do
    grep -q '^opening [^:]*: .*drawing the first view' "$scratch/stdout" && return 0
    sleep 0.1
  done
  fail "$1: the open did not finish within 60 s"
}
# The button stays down across several frames; the caller polls for the result.
stroke() {
  xdotool mousemove --window "$window" 420 "$1" mousedown 1
  frame_wait
  for x in 440 460 480 500 520 540 560; do xdotool mousemove --window "$window" "$x" "$1"; sleep 0.1; done
  frame_wait
  xdotool mouseup 1
}
quit_and_expect_exit() {
  xdotool key --window "$window" ctrl+q
  for _ in $(seq 100); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$editor_pid" 2>/dev/null && fail "$1: the editor was still running 10 s after Ctrl+Q"
  local rc=0
  wait "$editor_pid" || rc=$?
  editor_pid=''
  [[ $rc -eq 0 ]] || fail "$1: the editor exited with $rc after Ctrl+Q"
}
# Ctrl stays down across frames so the A tap is seen with it however the frames fall.
replace_field_text() {
  xdotool keydown --window "$window" ctrl
  sleep 0.3
  xdotool key --window "$window" a
  sleep 0.3
  xdotool keyup --window "$window" ctrl
  sleep 0.2
  xdotool type --window "$window" --delay 30 "$1"
  sleep 0.2
}
open_and_paint() {
  local level=$1
  shift
  start_editor "$level" "$@"
  until_title '^tarn-editor — level$' "the level did not open"
  frame_wait
  stroke 300
  until_title '^tarn-editor — level \*$' "the stroke did not make the level dirty"
  frame_wait
}
expect_save_failed_intact() {
  sleep 1
  [[ $(title) == 'tarn-editor — level *' ]] || fail "the failed save changed the title: '$(title)'"
  diff -r "$1" "$2" >/dev/null ||
    fail "the failed save changed the level folder: $(diff -r "$1" "$2" 2>&1 | head -5)"
}
