#!/usr/bin/env bash
# tarn-viewer's image outputs on a full disk: `--screenshot` and `--sequence` run with the
# LD_PRELOAD shim full_disk_shim.cpp, which makes write(2), pwrite(2) and fwrite(3) into the
# output folder fail with ENOSPC while a flag file exists. Each must print one `error:` line
# naming the output, exit 1 and leave nothing in the folder (no truncated or 0-byte PNG, no
# temporary file); with room again the same commands write PNGs that decode.
# usage: viewer_outputs_full_disk.sh BIN_DIR SOURCE_DIR SHIM
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd) shim=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "$*" >&2; exit 1; }

mkdir -p "$scratch/out"
touch "$scratch/disk-full"
full_disk=(LD_PRELOAD="$shim" TARN_TEST_FULL_DISK_FLAG="$scratch/disk-full"
  TARN_TEST_FULL_DISK_DIR="$scratch/out")
level=$src/tests/cli/fixture
viewer=("$bin/tarn-viewer" "$level" --headless --size 64x36 --frames 3)

# expect_refused WHAT ARGS...: exit 1, one error line naming the output, nothing in out/.
expect_refused() {
  local what=$1 rc=0
  shift
  env "${full_disk[@]}" "${viewer[@]}" "$@" >"$scratch/stdout" 2>"$scratch/stderr" || rc=$?
  [[ $rc -eq 1 ]] || fail "$what on a full disk exited $rc, not 1: $(cat "$scratch/stdout" "$scratch/stderr")"
  [[ $(wc -l <"$scratch/stderr") -eq 1 ]] && grep -q "^error: $scratch/out/.*No space left on device" "$scratch/stderr" ||
    fail "$what on a full disk did not give one error line naming the output: $(cat "$scratch/stderr")"
  grep -q '^wrote' "$scratch/stdout" && fail "$what on a full disk still says: $(grep '^wrote' "$scratch/stdout")"
  local left
  left=$(find "$scratch/out" -type f)
  [[ -z $left ]] || fail "$what on a full disk left files behind: $(ls -la "$scratch/out" "$scratch/out"/* 2>&1)"
  echo "$what on a full disk: $(cat "$scratch/stderr")"
}

expect_refused "--screenshot" --screenshot "$scratch/out/shot.png"
mkdir -p "$scratch/out/frames"
expect_refused "--sequence" --sequence "$scratch/out/frames"

# Room again: the same outputs are written and decode at the size asked for.
rm "$scratch/disk-full"
env "${full_disk[@]}" "${viewer[@]}" --screenshot "$scratch/out/shot.png" >/dev/null ||
  fail "--screenshot with room failed"
env "${full_disk[@]}" "${viewer[@]}" --sequence "$scratch/out/frames" >/dev/null ||
  fail "--sequence with room failed"
for png in "$scratch/out/shot.png" "$scratch/out/frames"/frame-0000{0,1,2}.png; do
  [[ $(oiiotool --info "$png" 2>&1) == *"64 x   36, 3 channel"* ]] ||
    fail "$png does not decode as a 64x36 RGB PNG: $(oiiotool --info "$png" 2>&1)"
done
echo "with room: the screenshot and 3 frames written and decoded"
