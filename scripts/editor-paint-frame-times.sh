#!/usr/bin/env bash
# Editor frame time while painting, for docs/benchmarks.md: for each level, tarn-editor opens a
# copy of it at 1280x720 in a private Xvfb (Mesa llvmpipe), one long zigzag stroke is dragged
# over the terrain through X input, and the editor's own summary line on exit gives the frame
# times (all frames that had work, those during the stroke, and the world's updates: the first
# is the open's build, the next the stroke's mouse-up). The open's and the save's stage timings
# and the editor's peak RSS are printed too.
# usage: scripts/editor-paint-frame-times.sh [BIN_DIR] [LEVEL...]
#   (defaults: build/bin, levels/twin-lakes levels/terraces; Big Valley: `make big-level`,
#   then build/levels/big-valley)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(cd "${1:-build/bin}" && pwd)
shift || true
levels=("$@")
((${#levels[@]})) || levels=(levels/twin-lakes levels/terraces)
scratch=$(mktemp -d)
cleanup() {
  [[ -n ${editor_pid:-} ]] && kill "$editor_pid" 2>/dev/null || true
  [[ -n ${xvfb_pid:-} ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT
source scripts/lib/private_xvfb.sh  # the working folder is the repository root
start_private_xvfb "$scratch" 1280x720x24
export XDG_CONFIG_HOME=$scratch/config XDG_STATE_HOME=$scratch/state

for level in "${levels[@]}"; do
  name=$(basename "$level")
  rm -rf "${scratch:?}/$name" && cp -r "$level" "$scratch/$name"
  /usr/bin/time -f 'peak RSS %M KiB' -o "$scratch/time" \
    "$bin/tarn-editor" "$scratch/$name" --autosave 0 >"$scratch/stdout" 2>"$scratch/stderr" &
  editor_pid=$!
  window=$(timeout 60 xdotool search --sync --name 'tarn-editor' | head -n 1)
  # Big Valley takes minutes to open here: the stroke starts once the editor printed its open's
  # stage timings, which it does after its first view was drawn, so the stroke's frames are
  # painting frames and not a queue behind that first render.
  for _ in $(seq 3000); do grep -q "^opening $name: " "$scratch/stdout" && break; sleep 0.2; done
  sleep 1
  # A zigzag across the middle of the 666x675 viewport, 41 moves 50 ms apart.
  xdotool mousemove --window "$window" 450 250 mousedown 1
  sleep 0.3
  for k in $(seq 0 40); do
    xdotool mousemove --window "$window" $((450 + k * 10)) $((250 + (k % 10) * 30))
    sleep 0.05
  done
  xdotool mouseup 1
  sleep 1
  # Saved over the copy, so the save's stages are timed too; then the stroke undone, and saved
  # again, so Ctrl+Q quits at once.
  # Keys typed while a save runs are ignored, so each waits for the title to say it is done.
  until_title() { for _ in $(seq 1200); do [[ $(xdotool getwindowname "$window") =~ $1 ]] && return; sleep 0.1; done; }
  until_title '\*$'
  xdotool key --window "$window" ctrl+s
  until_title "— $name\$"
  xdotool key --window "$window" ctrl+z
  until_title '\*$'
  xdotool key --window "$window" ctrl+s
  until_title "— $name\$"
  xdotool key --window "$window" ctrl+q
  wait "$editor_pid"
  editor_pid=
  echo "$name: $(tail -n 1 "$scratch/stdout")"
  grep -E '^(opening|saving) ' "$scratch/stdout" | sed "s/^/  /"
  echo "  $(cat "$scratch/time")"
done
echo "load average: $(cut -d ' ' -f 1-3 /proc/loadavg) on $(nproc) CPUs"
