#!/usr/bin/env bash
# Runs one golden scheduling case and compares its trace with the blessed one, byte for byte
# (the scheduler is deterministic).
# usage: golden_trace.sh check|bless BIN_DIR SOURCE_DIR OUT_DIR NAME LEVEL [args...]
set -euo pipefail
mode=$1 bin=$2 src=$3 out=$4 name=$5 level=$6
shift 6
golden=$src/tests/golden/traces/$name.jsonl
mkdir -p "$out"
actual=$out/$name.actual.jsonl
"$bin/tarn-schedule" "$src/$level" "$@" --trace "$actual"
if [[ $mode == bless ]]; then
  mkdir -p "$(dirname "$golden")"
  cp "$actual" "$golden"
  echo "blessed $golden"
  exit 0
fi
[[ -f $golden ]] || { echo "no golden trace $golden: run 'make bless' and read it" >&2; exit 1; }
if ! cmp -s "$golden" "$actual"; then
  echo "trace $name differs from $golden (actual: $actual); first difference:" >&2
  diff <(tr '{' '\n' <"$golden") <(tr '{' '\n' <"$actual") | head -8 >&2
  exit 1
fi
rm -f "$actual"
echo "trace $name matches"
