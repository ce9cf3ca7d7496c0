#!/usr/bin/env bash
# An editor killed with SIGKILL in the middle of a save leaves a level that still loads. The
# editor runs under Xvfb on a copy of a sample level; a stroke makes it dirty, Ctrl+S starts a
# save, and the moment the save's first temporary file appears in the level folder the editor
# is killed. The level must then load (tarn-viewer --headless exits 0): every file is the old
# one or a complete new one. A save can finish before the poll sees it; then the round repeats.
# usage: editor_kill_during_save.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/e2e/editor_driver.sh"

level=$scratch/level
cp -r "$src/levels/twin-lakes" "$level"
cd "$scratch"
killed_mid_save=0
for round in 1 2 3 4 5; do
  "$bin/tarn-editor" "$level" --size 960x540 --autosave 0 >"$scratch/stdout" 2>"$scratch/stderr" &
  editor_pid=$!
  window=$(timeout 30 xdotool search --sync --name 'tarn-editor')
  for _ in $(seq 100); do [[ $(xdotool getwindowname "$window") == 'tarn-editor — level' ]] && break; sleep 0.1; done
  sleep 0.6
  # A different stroke each round, so every save has something new to write.
  y=$((200 + round * 30))
  xdotool mousemove --window "$window" 400 "$y" mousedown 1
  sleep 0.6
  for x in 430 460 490 520 550; do xdotool mousemove --window "$window" "$x" "$y"; sleep 0.1; done
  sleep 0.6
  xdotool mouseup 1
  for _ in $(seq 100); do [[ $(xdotool getwindowname "$window") == *'*' ]] && break; sleep 0.1; done
  [[ $(xdotool getwindowname "$window") == *'*' ]] || fail "round $round: the stroke did not make the level dirty"
  cp "$(level_mask "$level")" "$scratch/before.png"

  xdotool key --window "$window" ctrl+s
  # Busy-poll for a staged file of the save (".water.tmp-PID-N.png" and the like).
  saw_temp=0
  for _ in $(seq 20000); do
    if compgen -G "$level/.*.tmp-*" >/dev/null; then
      saw_temp=1
      break
    fi
    grep -q '^saved' "$scratch/stdout" && break
  done
  kill -9 "$editor_pid"
  wait "$editor_pid" 2>/dev/null || true
  editor_pid=

  "$bin/tarn-viewer" "$level" --headless --size 64x36 --frames 1 >/dev/null 2>"$scratch/viewer.err" ||
    fail "round $round: after SIGKILL during a save the level no longer loads: $(cat "$scratch/viewer.err")"
  if ((saw_temp)); then
    killed_mid_save=$((killed_mid_save + 1))
    break
  fi
done
((killed_mid_save > 0)) || fail "no round caught a save in progress (saves finished too fast to kill)"
echo "killed the editor during a save (round $round); the level still loads"
