#!/usr/bin/env bash
# tarn-editor's command line: --help exits 0; a bad option, a level that does not load and a
# missing display are each refused with one `error:` line and exit code 1, before any window.
# usage: editor_cli.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

"$bin/tarn-editor" --help >"$scratch/help" 2>"$scratch/help.err"
grep -q '^usage: tarn-editor \[LEVEL\]' "$scratch/help" || { echo "--help printed no usage" >&2; exit 1; }
grep -q -- '--autosave S' "$scratch/help" || { echo "--help lists no --autosave" >&2; exit 1; }
[[ ! -s "$scratch/help.err" ]] || { echo "--help wrote to stderr" >&2; exit 1; }

refused() {  # refused WHAT PATTERN ARGS...: exit 1 with exactly one line matching PATTERN
  local what=$1 pattern=$2 rc=0
  shift 2
  "$@" >"$scratch/out" 2>"$scratch/err" || rc=$?
  [[ $rc -eq 1 ]] || { echo "$what: exit code $rc, not 1" >&2; exit 1; }
  [[ $(wc -l <"$scratch/err") -eq 1 ]] && grep -qE "$pattern" "$scratch/err" ||
    { echo "$what: stderr is not one matching error line:" >&2; cat "$scratch/err" >&2; exit 1; }
}
refused "bad option" '^error: --frobnicate: ' "$bin/tarn-editor" --frobnicate
refused "bad size" '^error: --size: ' "$bin/tarn-editor" --size 12x
refused "bad number" '^error: --autosave: needs seconds between autosaves, 0 \(off\) or in \[1, 86400\]$' "$bin/tarn-editor" --autosave 2m
refused "out of range" '^error: --autosave: needs seconds between autosaves' "$bin/tarn-editor" --autosave 0.5
refused "repeated option" '^error: --size: given more than once$' "$bin/tarn-editor" --size 640x480 --size 800x600
refused "two levels" '^error: b: only one LEVEL may be given$' "$bin/tarn-editor" a b
refused "missing level" '^error: .*nonexistent.*level\.json' "$bin/tarn-editor" "$scratch/nonexistent"
mkdir "$scratch/broken" && echo '{ "format": "tarn-level", "version": 99 }' >"$scratch/broken/level.json"
refused "future version" '^error: .*broken/level\.json' "$bin/tarn-editor" "$scratch/broken"
refused "no display" '^error: display: ' env -u DISPLAY -u WAYLAND_DISPLAY "$bin/tarn-editor" "$src/levels/twin-lakes"
echo "tarn-editor refuses bad input with one line and exit 1"
