#!/usr/bin/env bash
# tarn-viewer refuses every class of bad input with exit code 1 and exactly one line
# `error: <file>: <place>: <reason>` on stderr: no crash, no hang, no extra noise.
# usage: viewer_bad_input.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1/tarn-viewer
src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
passes=0

# A fresh copy of the small fixture level for each case.
fresh() {
  local dir=$scratch/$1
  rm -rf "$dir"
  cp -r "$src/tests/cli/fixture" "$dir"
  echo "$dir"
}

# expect NAME PATTERN -- COMMAND...: exit 1, one stderr line, matching ^error: PATTERN
expect() {
  local name=$1 pattern=$2
  shift 3
  local err=$scratch/stderr rc
  timeout 60 "$@" >/dev/null 2>"$err"
  rc=$?
  local lines
  lines=$(wc -l <"$err")
  if [[ $rc -ne 1 ]]; then
    echo "FAIL $name: exit code $rc, expected 1"; cat "$err"; failures=$((failures + 1)); return
  fi
  if [[ $lines -ne 1 ]]; then
    echo "FAIL $name: $lines lines on stderr, expected 1:"; cat "$err"; failures=$((failures + 1)); return
  fi
  if ! grep -Eq "^error: $pattern" "$err"; then
    echo "FAIL $name: stderr does not match 'error: $pattern':"; cat "$err"; failures=$((failures + 1)); return
  fi
  echo "ok   $name: $(cat "$err")"
  passes=$((passes + 1))
}

edit_json() {  # edit_json DIR SED_EXPRESSION
  sed -i "$2" "$1/level.json"
}

d=$(fresh malformed); edit_json "$d" 's/"version": 1,/"version": 1,,/'
expect malformed-json ".*/level.json: line [0-9]+, column [0-9]+: invalid JSON: syntax error" -- "$bin" "$d" --headless

d=$(fresh wrong-type); edit_json "$d" 's/"level_m": 4.25/"level_m": "deep"/'
expect wrong-type ".*/level.json: water.surfaces\[0\].level_m: must be a number, is a string" -- "$bin" "$d" --headless

d=$(fresh missing); rm "$d/level.json"
expect missing-file ".*/level.json: file: not found" -- "$bin" "$d" --headless

expect missing-folder ".*/no-such-level/level.json: file: not found" -- "$bin" "$scratch/no-such-level" --headless

d=$(fresh unreadable); rm "$d/level.json"; mkfifo "$d/level.json"
expect unreadable-fifo ".*/level.json: file: is not a regular file" -- "$bin" "$d" --headless

d=$(fresh empty); : >"$d/level.json"
expect empty-file ".*/level.json: file: is empty" -- "$bin" "$d" --headless

d=$(fresh truncated-json); head -c 200 "$src/tests/cli/fixture/level.json" >"$d/level.json"
expect truncated-json ".*/level.json: line [0-9]+, column [0-9]+: invalid JSON: " -- "$bin" "$d" --headless

d=$(fresh truncated-image); head -c 300 "$src/tests/cli/fixture/terrain.png" >"$d/terrain.png"
expect truncated-image ".*/terrain.png: (pixels|image): " -- "$bin" "$d" --headless

d=$(fresh empty-image); : >"$d/water.png"
expect empty-image ".*/water.png: file: is empty" -- "$bin" "$d" --headless

d=$(fresh wrong-size); oiiotool --pattern constant:color=0 8x8 1 -d uint16 -o "$d/water.png"
expect wrong-image-size ".*/water.png: image size: 8x8 does not match the heightmap's 16x12" -- "$bin" "$d" --headless

d=$(fresh over-limit); oiiotool --pattern constant:color=0.5 9000x4 1 -d uint16 -o "$d/terrain.png"
expect image-over-limit ".*/terrain.png: image size: 9000x4 is over the limit of 8192 per side" -- "$bin" "$d" --headless

d=$(fresh infinite); edit_json "$d" 's/"level_m": 4.25/"level_m": 1e999/'
expect infinite-number ".*/level.json: JSON: invalid JSON: number overflow" -- "$bin" "$d" --headless

# A terrain 8192x2 samples over 100 km: the simulation grid would be ~100,000 cells wide, over
# what a height texture can hold (it used to reach glTexStorage2D and fail there).
d=$(fresh long-strip); oiiotool --pattern constant:color=0.5 8192x2 1 -d uint16 -o "$d/terrain.png"
oiiotool --pattern constant:color=0.0000152590219 8192x2 1 -d uint16 -o "$d/water.png"
edit_json "$d" 's/"size_m": \[30.0, 22.0\]/"size_m": [100000.0, 24.0]/'
expect sim-grid-over-texture ".*/level.json: water.surfaces\[0\].sim.cell_m: the simulation grid of this surface is [0-9]+x[0-9]+ cells at [0-9.]+ m, over the limit of 8192 cells per side" -- "$bin" "$d" --headless

d=$(fresh nan-height); oiiotool --pattern constant:color=0.5 16x12 1 -d float --fill:color=nan 4x1+3+2 -o "$d/terrain.exr"
edit_json "$d" 's/"terrain.png"/"terrain.exr"/'
expect nan-height ".*/terrain.exr: pixel \(3, 2\): is not a finite number" -- "$bin" "$d" --headless

d=$(fresh negative-size); edit_json "$d" 's/"size_m": \[/"size_m": [-/'
expect negative-size ".*/level.json: terrain.size_m\[0\]: must be greater than 0" -- "$bin" "$d" --headless

d=$(fresh zero-size); edit_json "$d" 's/"size_m": \[[0-9.]*,/"size_m": [0,/'
expect zero-size ".*/level.json: terrain.size_m\[0\]: must be greater than 0, is 0" -- "$bin" "$d" --headless

d=$(fresh unknown-id); oiiotool --pattern constant:color=0 16x12 1 --fill:color=0.00152590219 1x1+5+6 -d uint16 -o "$d/water.png"
expect mask-value-names-no-surface ".*/water.png: pixel \(5, 6\): value 100 names no surface" -- "$bin" "$d" --headless

d=$(fresh newer); edit_json "$d" 's/"version": 1,/"version": 7,/'
expect newer-version ".*/level.json: version: version 7 is newer than this program reads" -- "$bin" "$d" --headless

# Hostile inputs (issue 14): refused at load with one line, never a hang or a crash.
d=$(fresh duplicate-key); edit_json "$d" 's/"version": 1,/"version": 7, "version": 1,/'
expect duplicate-key ".*/level.json: version: is given twice" -- "$bin" "$d" --headless

d=$(fresh nul-garbage); printf '\0garbage' >>"$d/level.json"
expect nul-after-json ".*/level.json: line [0-9]+, column 1: a NUL byte" -- "$bin" "$d" --headless

d=$(fresh huge-wave-speed); edit_json "$d" 's/"level_m": 4.25/"level_m": 4.25, "sim": {"wave_speed": 1e9}/'
expect huge-wave-speed ".*/level.json: water.surfaces\[0\].sim.wave_speed: must be in \[0.01, 100\]" -- "$bin" "$d" --headless

d=$(fresh hls-playlist); printf '#EXTM3U\n#EXT-X-TARGETDURATION:1\n#EXTINF:1,\n/dev/zero\n' >"$d/terrain.mp4"
edit_json "$d" 's/"terrain.png"/"terrain.mp4"/'
expect hls-heightmap ".*/level.json: terrain.heightmap: must be a .png, .tif, .tiff or .exr image" -- "$bin" "$d" --headless

# A JPEG heightmap, whole or cut to 3000 bytes (a cut one once loaded as zeros): not a format
# the level format documents, so refused by its name before any reader opens it.
for cut in whole cut; do
  d=$(fresh jpeg-$cut); oiiotool --pattern fill:top=0:bottom=1 64x64 1 -o "$d/terrain.jpg"
  [[ $cut == cut ]] && truncate -s 3000 "$d/terrain.jpg"
  edit_json "$d" 's/"terrain.png"/"terrain.jpg"/'
  expect jpeg-heightmap-$cut ".*/level.json: terrain.heightmap: must be a .png, .tif, .tiff or .exr image" -- "$bin" "$d" --headless
done

d=$(fresh playlist-as-png); printf '#EXTM3U\n#EXTINF:1,\n/etc/passwd\n' >"$d/terrain.png"
expect playlist-as-png ".*/terrain.png: image: does not start like a png file" -- "$bin" "$d" --headless

d=$(fresh symlink-image); mv "$d/water.png" "$d/real-water.png"; ln -s real-water.png "$d/water.png"
expect symlink-image ".*/water.png: file: is a symbolic link" -- "$bin" "$d" --headless

d=$(fresh escape-in-key); edit_json "$d" 's/"version": 1,/"version": 1, "x\\u001b[31m": 0,/'
expect escaped-key '.*/level.json: "x\\u001b\[31m": is not a known field' -- "$bin" "$d" --headless

d=$(fresh cli)
expect bad-size "--size: expected WxH" -- "$bin" "$d" --headless --size big
expect unknown-option "--fast: unknown option" -- "$bin" "$d" --headless --fast
expect unknown-camera ".*/level.json: --camera nowhere: no camera path of that name" -- "$bin" "$d" --headless --camera nowhere
expect bad-screenshot "--screenshot: needs a FILE.png path" -- "$bin" "$d" --headless --screenshot out.jpg
expect screenshot-folder-missing ".*/no/such/folder/x.png: screenshot: the folder does not exist" -- "$bin" "$d" --headless --size 32x32 --screenshot "$scratch/no/such/folder/x.png"
touch "$scratch/a-file"
expect sequence-under-a-file ".*/a-file/frames: cannot create the folder" -- "$bin" "$d" --headless --size 32x32 --sequence "$scratch/a-file/frames"
# The shared front-end (runtime/apps/common): bad number, out of range, repeats, missing values.
expect bad-number "--frames: needs a whole number of frames, at least 1$" -- "$bin" "$d" --headless --frames two
expect dt-out-of-range "--dt: needs a time step in seconds, in \(0, 1\]$" -- "$bin" "$d" --headless --dt 1.5
expect captures-out-of-range "--captures: needs a capture count, in \[0, 64\]$" -- "$bin" "$d" --headless --captures 65
expect bad-policy "--policy: must be graded, every-frame, round-robin or nearest$" -- "$bin" "$d" --headless --policy best
expect repeated-option "--camera: given more than once$" -- "$bin" "$d" --headless --camera overview --camera overview
expect missing-value "--exposure: needs a value E$" -- "$bin" "$d" --headless --exposure
expect two-levels "other: only one LEVEL may be given$" -- "$bin" "$d" other --headless
expect bad-sequence-every "--sequence-every: needs a whole number" -- "$bin" "$d" --headless --sequence-every 0
# Outputs that exist and are not regular files are never replaced (issue 14, writes outside):
# a device as the trace, a FIFO as the screenshot; an escape in --camera is quoted.
expect trace-to-a-device "/dev/full: is a character device, not a file: it is not replaced$" -- "$bin" "$d" --headless --size 32x32 --frames 2 --trace /dev/full
mkfifo "$scratch/pipe.png"
expect screenshot-to-a-fifo ".*/pipe.png: is a FIFO, not a file: it is not replaced$" -- "$bin" "$d" --headless --size 32x32 --screenshot "$scratch/pipe.png"
[[ -p "$scratch/pipe.png" ]] && { echo "ok   screenshot-to-a-fifo: the FIFO is still there"; passes=$((passes + 1)); } ||
  { echo "FAIL screenshot-to-a-fifo: the FIFO was replaced"; failures=$((failures + 1)); }
expect escape-in-camera '.*/level.json: --camera "walk\\u001b\[31mred": no camera path of that name' -- "$bin" "$d" --headless --camera $'walk\x1b[31mred'

echo "$passes passed, $failures failed"
[[ $failures -eq 0 ]]
