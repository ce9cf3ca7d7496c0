#!/usr/bin/env bash
# A soak of the viewer: Twin Lakes (water simulation, props, reflection captures) headless at
# 160x90 for FRAMES frames (default 1500; docs/reliability.md has a 20,000-frame run) with
# --memory-report. Asserts the resident memory's largest growth after the warm-up is at most
# MAX_GROWTH_PCT (default 5) and that the run had zero GL errors (the KHR_debug log's count in
# the summary line; the viewer also exits 1 on any).
# usage: viewer_soak.sh BIN_DIR SOURCE_DIR [FRAMES] [MAX_GROWTH_PCT]
set -euo pipefail
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
frames=${3:-1500} max_growth_pct=${4:-5}
out=$(mktemp)
trap 'rm -f "$out"' EXIT

rc=0
"$bin/tarn-viewer" "$src/levels/twin-lakes" --headless --size 160x90 --frames "$frames" \
  --memory-report >"$out" 2>&1 || rc=$?
cat "$out"
[[ $rc -eq 0 ]] || { echo "the viewer exited $rc after a $frames-frame soak" >&2; exit 1; }
grep -q ', 0 GL errors$' "$out" || { echo "the soak's summary line does not say 0 GL errors" >&2; exit 1; }
growth=$(sed -n 's/^resident memory: .*growth \([-+][0-9.]*\) %$/\1/p' "$out")
[[ -n $growth ]] || { echo "no resident memory report in the viewer's output" >&2; exit 1; }
awk -v g="$growth" -v max="$max_growth_pct" 'BEGIN { exit !(g <= max) }' ||
  { echo "resident memory grew $growth % after the warm-up, over $max_growth_pct %" >&2; exit 1; }
echo "soak: $frames frames, resident memory growth $growth % (limit $max_growth_pct %), 0 GL errors"
