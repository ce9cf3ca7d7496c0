#!/usr/bin/env bash
# tarn-sim's outside interface: the EXR it writes (size, single float channel, row Y =
# grid row Y, impulses at column X), a symmetric spread, CPU/GPU agreement, the bench
# JSON rows, and one-line refusals of bad input.
# usage: sim_cli.sh BIN_DIR
set -uo pipefail
sim=$1/tarn-sim
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0 passes=0
check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; passes=$((passes + 1)); else echo "FAIL $name"; failures=$((failures + 1)); fi
}
pixel() {  # pixel FILE X Y: the value of pixel (X, Y)
  oiiotool --dumpdata "$1" | awk -v want="($2, $3):" '$2 " " $3 == want { print $4 + 0 }'
}

"$sim" --model wave --size 33 --steps 0 --impulse 5,7,1.5 --out "$scratch/zero.exr"
check "exr is 33x33, one float channel" bash -c "oiiotool --info '$scratch/zero.exr' | grep -q '33 x   33, 1 channel, float openexr'"
check "impulse lands at column 5, row 7" test "$(pixel "$scratch/zero.exr" 5 7)" = "1.5"
check "and nowhere else" test "$(pixel "$scratch/zero.exr" 7 5)" = "0"

"$sim" --model wave --size 33 --steps 0 --impulse 0,7,2 --out "$scratch/ring.exr"
check "an impulse on the pinned ring is held at 0" test "$(pixel "$scratch/ring.exr" 0 7)" = "0"

"$sim" --model wave --size 41 --steps 60 --impulse 20,20,1 --out "$scratch/spread.exr"
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); exit !(d <= 1e-5 * m + 1e-12) }'; }
check "a centred impulse spreads symmetrically" near "$(pixel "$scratch/spread.exr" 14 20)" "$(pixel "$scratch/spread.exr" 20 26)"
check "and has moved away from the centre" test "$(pixel "$scratch/spread.exr" 14 20)" != "0"

"$sim" --model columns --size 41 --steps 60 --impulse 20,20,1 --threads 2 --out "$scratch/columns.exr"
check "columns model runs" test -s "$scratch/columns.exr"

"$sim" --model wave --size 64 --steps 100 --impulse 20,30,1 --impulse 40,12,-0.5 --backend cpu --threads 1 --out "$scratch/cpu1.exr"
"$sim" --model wave --size 64 --steps 100 --impulse 20,30,1 --impulse 40,12,-0.5 --backend cpu --threads 2 --out "$scratch/cpu2.exr"
check "1 and 2 CPU threads give the same bytes" cmp -s "$scratch/cpu1.exr" "$scratch/cpu2.exr"
if "$sim" --model wave --size 64 --steps 100 --impulse 20,30,1 --impulse 40,12,-0.5 --backend gpu --out "$scratch/gpu.exr" 2>"$scratch/gpu.err"; then
  check "CPU and GPU agree within 1e-5" idiff -q -fail 1e-5 "$scratch/cpu1.exr" "$scratch/gpu.exr"
else
  echo "FAIL gpu backend: $(cat "$scratch/gpu.err")"; failures=$((failures + 1))
fi

"$sim" --bench --sizes 16,32 --threads 1 --json "$scratch/bench.json" >"$scratch/bench.txt"
check "bench prints a table row per size" test "$(grep -c '^wave ' "$scratch/bench.txt")" -eq 2
for key in '"model": "wave"' '"backend": "cpu"' '"threads": 1' '"size": 32' '"ms_per_step"' '"str"'; do
  check "bench json has $key" grep -q "$key" "$scratch/bench.json"
done

refused() {  # refused NAME PATTERN ARGS...: exit 1, one line, matching
  local name=$1 pattern=$2
  shift 2
  "$sim" "$@" >/dev/null 2>"$scratch/err"
  local rc=$?
  if [[ $rc -eq 1 && $(wc -l <"$scratch/err") -eq 1 ]] && grep -Eq "^error: $pattern" "$scratch/err"; then
    echo "ok   refuses $name: $(cat "$scratch/err")"; passes=$((passes + 1))
  else
    echo "FAIL refuses $name (exit $rc):"; cat "$scratch/err"; failures=$((failures + 1))
  fi
}
base=(--model wave --size 16 --steps 1 --out "$scratch/x.exr")
refused "c = 0" "--c: " "${base[@]}" --c 0
refused "negative h" "--h: " "${base[@]}" --h -1
refused "damping above 1" "--damping: must be in \(0, 1\]" "${base[@]}" --damping 1.2
refused "NaN damping" "--damping: " "${base[@]}" --damping nan
refused "impulse outside" "--impulse: cell 16,3 is outside" "${base[@]}" --impulse 16,3,1
refused "missing out" "--out: missing" --model wave --size 16 --steps 1
refused "unknown option" "--fast: unknown option" "${base[@]}" --fast
# The shared front-end (runtime/apps/common): bad number, out of range, repeats, extra words.
refused "bad number" "--steps: needs a step count, at least 0$" --model wave --size 16 --steps ten --out "$scratch/x.exr"
refused "size out of range" "--size: needs a grid size N, in \[3, 8192\]$" --model wave --size 2 --steps 1 --out "$scratch/x.exr"
refused "dt out of range" "--dt: needs a time step in seconds, in \(0, 1\]$" "${base[@]}" --dt 2
refused "repeated option" "--model: given more than once$" "${base[@]}" --model columns
refused "stray word" "extra: unexpected argument \(see --help\)$" "${base[@]}" extra
if "$sim" --help >"$scratch/help" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] &&
  grep -q '^usage: tarn-sim --model' "$scratch/help" && grep -q -- '--impulse X,Y,AMP' "$scratch/help"; then
  echo "ok   --help: usage on stdout, exit 0"; passes=$((passes + 1))
else
  echo "FAIL --help"; failures=$((failures + 1))
fi
refused "out folder missing" ".*/nope/x.exr: --out: the folder does not exist" --model wave --size 16 --steps 1 --out "$scratch/nope/x.exr"

echo "$passes passed, $failures failed"
[[ $failures -eq 0 ]]
