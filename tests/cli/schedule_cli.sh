#!/usr/bin/env bash
# tarn-schedule: a trace line per frame in the documented shape, and one-line refusals.
# usage: schedule_cli.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0 passes=0
ok() { echo "ok   $1"; passes=$((passes + 1)); }
bad() { echo "FAIL $1"; failures=$((failures + 1)); }

"$bin/tarn-schedule" "$src/levels/terraces/level.json" --camera walk --frames 30 --captures 2 --trace "$scratch/t.jsonl"
[[ $(wc -l <"$scratch/t.jsonl") -eq 30 ]] && ok "one line per frame" || bad "one line per frame"
head -1 "$scratch/t.jsonl" | grep -Eq '^\{"frame":0,"t":0\.0,"captured":\[[0-9,]*\],"surfaces":\[\{"id":1,"group":[0-9]+,"visible":(true|false),"grade":[-0-9.e]+,"priority":[-0-9.e]+,"w":[-0-9.e]+\}' \
  && ok "line shape" || bad "line shape: $(head -c 300 "$scratch/t.jsonl")"
! grep -Eq '"captured":\[[0-9]+,[0-9]+,[0-9]+' "$scratch/t.jsonl" && ok "never more than 2 captures" || bad "budget of 2 exceeded"

refused() {  # refused NAME PATTERN ARGS...
  local name=$1 pattern=$2
  shift 2
  "$bin/tarn-schedule" "$@" >/dev/null 2>"$scratch/err"
  local rc=$?
  if [[ $rc -eq 1 && $(wc -l <"$scratch/err") -eq 1 ]] && grep -Eq "^error: $pattern" "$scratch/err"; then
    ok "refuses $name: $(cat "$scratch/err")"
  else
    bad "refuses $name (exit $rc): $(cat "$scratch/err")"
  fi
}
refused "unknown camera" ".*/level.json: --camera nowhere: no camera path of that name" "$src/levels/terraces" --camera nowhere --frames 3 --trace "$scratch/x.jsonl"
refused "missing level" ".*/nope/level.json: file: not found" "$scratch/nope" --camera walk --frames 3 --trace "$scratch/x.jsonl"
refused "bad policy" "--policy: must be" "$src/levels/terraces" --camera walk --frames 3 --policy best --trace "$scratch/x.jsonl"
refused "trace folder missing" ".*/no/x.jsonl: --trace: the folder does not exist" "$src/levels/terraces" --camera walk --frames 3 --trace "$scratch/no/x.jsonl"
refused "missing frames" "--frames: missing" "$src/levels/terraces" --camera walk --trace "$scratch/x.jsonl"

echo "$passes passed, $failures failed"
[[ $failures -eq 0 ]]
