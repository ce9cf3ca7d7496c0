#!/usr/bin/env bash
# tarn-schedule: a trace line per frame in the documented shape, and one-line refusals.
# usage: schedule_cli.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
tool=$bin/tarn-schedule
source "$(dirname "$0")/refusals.sh"

"$bin/tarn-schedule" "$src/levels/terraces/level.json" --camera walk --frames 30 --captures 2 --trace "$scratch/t.jsonl"
[[ $(wc -l <"$scratch/t.jsonl") -eq 30 ]] && ok "one line per frame" || bad "one line per frame"
head -1 "$scratch/t.jsonl" | grep -Eq '^\{"frame":0,"t":0\.0,"captured":\[[0-9,]*\],"surfaces":\[\{"id":1,"group":[0-9]+,"visible":(true|false),"grade":[-0-9.e]+,"priority":[-0-9.e]+,"w":[-0-9.e]+,"visible_px":([-0-9.e]+|null),"source":[0-9]+\}' \
  && ok "line shape" || bad "line shape: $(head -c 300 "$scratch/t.jsonl")"
! grep -Eq '"captured":\[[0-9]+,[0-9]+,[0-9]+' "$scratch/t.jsonl" && ok "never more than 2 captures" || bad "budget of 2 exceeded"

refused "unknown camera" ".*/level.json: --camera nowhere: no camera path of that name" "$src/levels/terraces" --camera nowhere --frames 3 --trace "$scratch/x.jsonl"
refused "missing level" ".*/nope/level.json: file: not found" "$scratch/nope" --camera walk --frames 3 --trace "$scratch/x.jsonl"
# An output that is a device is refused, never replaced (as root a rename would replace it).
refused "a device as the trace" "/dev/null: is a character device, not a file: it is not replaced" "$src/levels/terraces" --camera walk --frames 3 --trace /dev/null
[[ -c /dev/null ]] && ok "/dev/null is still a device" || bad "/dev/null was replaced"
refused "bad policy" "--policy: must be" "$src/levels/terraces" --camera walk --frames 3 --policy best --trace "$scratch/x.jsonl"
refused "trace folder missing" ".*/no/x.jsonl: --trace: the folder does not exist" "$src/levels/terraces" --camera walk --frames 3 --trace "$scratch/no/x.jsonl"
refused "missing frames" "--frames: missing" "$src/levels/terraces" --camera walk --trace "$scratch/x.jsonl"
# The shared front-end (runtime/apps/common): unknown option, bad number, out of range, repeats.
run=("$src/levels/terraces" --camera walk --frames 3 --trace "$scratch/x.jsonl")
refused "unknown option" "--warp: unknown option \(see --help\)$" "${run[@]}" --warp
refused "bad number" "--frames: needs a frame count, in \[1, 10000000\]$" "$src/levels/terraces" --camera walk --frames 2.5 --trace "$scratch/x.jsonl"
refused "dt out of range" "--dt: needs seconds per frame, in \(0, 1\]$" "${run[@]}" --dt 1.5
refused "captures out of range" "--captures: needs a capture count, in \[0, 64\]$" "${run[@]}" --captures 65
refused "repeated option" "--policy: given more than once$" "${run[@]}" --policy graded --policy nearest
refused "missing value" "--trace: needs a value FILE.jsonl$" "${run[@]}" --trace
"$bin/tarn-schedule" --help >"$scratch/help" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] &&
  grep -q '^usage: tarn-schedule LEVEL' "$scratch/help" && grep -q -- '--budget-ms X' "$scratch/help" &&
  ok "--help: usage on stdout, exit 0" || bad "--help"

finish
