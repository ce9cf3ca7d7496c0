#!/usr/bin/env bash
# Editor frame time while painting, for docs/benchmarks.md: for each level, tarn-editor opens a
# copy of it at 1280x720 in a private Xvfb (Mesa llvmpipe), one long zigzag stroke is dragged
# over the terrain through X input, and the editor's own summary line on exit gives the frame
# times (all frames that had work, and those during the stroke).
# usage: scripts/editor-paint-frame-times.sh [BIN_DIR] [LEVEL...]
#   (defaults: build/bin, levels/twin-lakes levels/terraces)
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
  "$bin/tarn-editor" "$scratch/$name" --autosave 0 >"$scratch/stdout" 2>"$scratch/stderr" &
  editor_pid=$!
  window=$(timeout 30 xdotool search --sync --pid "$editor_pid" --name 'tarn-editor')
  for _ in $(seq 100); do [[ $(xdotool getwindowname "$window") == "tarn-editor — $name" ]] && break; sleep 0.1; done
  sleep 2
  # A zigzag across the middle of the 666x675 viewport, 41 moves 50 ms apart.
  xdotool mousemove --window "$window" 450 250 mousedown 1
  sleep 0.3
  for k in $(seq 0 40); do
    xdotool mousemove --window "$window" $((450 + k * 10)) $((250 + (k % 10) * 30))
    sleep 0.05
  done
  xdotool mouseup 1
  sleep 1
  xdotool key --window "$window" ctrl+z  # back to the saved state, so Ctrl+Q quits at once
  sleep 1
  xdotool key --window "$window" ctrl+q
  wait "$editor_pid"
  editor_pid=
  echo "$name: $(tail -n 1 "$scratch/stdout")"
done
echo "load average: $(cut -d ' ' -f 1-3 /proc/loadavg) on $(nproc) CPUs"
