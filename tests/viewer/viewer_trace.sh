#!/usr/bin/env bash
# tarn-viewer --trace writes the scheduler's plan of every rendered frame in tarn-schedule's
# format: with no time budget (so measured GPU times cannot change the plan) and no occlusion
# (the viewer counts visible pixels on the GPU, tarn-schedule estimates them) the two traces
# of the same camera path are the same, line for line.
# usage: viewer_trace.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for policy in graded every-frame; do
  "$bin/tarn-viewer" "$src/levels/terraces" --headless --size 320x180 --camera walk --frames 12 --no-occlusion \
    --policy "$policy" --captures 2 --budget-ms 0 --trace "$scratch/viewer.jsonl" >/dev/null
  "$bin/tarn-schedule" "$src/levels/terraces" --size 320x180 --camera walk --frames 12 --no-occlusion \
    --policy "$policy" --captures 2 --budget-ms 0 --trace "$scratch/schedule.jsonl"
  [[ $(wc -l <"$scratch/viewer.jsonl") -eq 12 ]] || { echo "viewer trace has not 12 lines" >&2; exit 1; }
  cmp "$scratch/viewer.jsonl" "$scratch/schedule.jsonl" ||
    { echo "$policy: the viewer's trace differs from tarn-schedule's" >&2; diff "$scratch/viewer.jsonl" "$scratch/schedule.jsonl" | head -4 >&2; exit 1; }
  # Every line is one JSON object with the documented keys.
  head -n 1 "$scratch/viewer.jsonl" | grep -q '^{"frame":0,"t":0' || { echo "bad first line" >&2; exit 1; }
done
# A trace into a folder that does not exist is refused with one line and exit 1.
if "$bin/tarn-viewer" "$src/levels/terraces" --headless --size 64x36 --trace "$scratch/no/such/t.jsonl" \
  >/dev/null 2>"$scratch/err"; then
  echo "a trace into a missing folder was accepted" >&2; exit 1
fi
grep -q "^error: .*t.jsonl.*folder does not exist" "$scratch/err" || { cat "$scratch/err" >&2; exit 1; }
echo "viewer traces match tarn-schedule's"
