#!/usr/bin/env bash
# `make bless`: re-renders every golden image listed in tests/golden/images.list into
# tests/golden/images/ and re-writes the traces of tests/golden/traces.list into
# tests/golden/traces/. Open each changed PNG and read each changed trace before committing:
# a golden is a claim that the picture (or the schedule) is right.
set -euo pipefail
cd "$(dirname "$0")/.."
grep -v '^#' tests/golden/images.list | while read -r name level args; do
  [[ -n $name ]] || continue
  # shellcheck disable=SC2086
  bash tests/golden/golden_image.sh bless build/bin . build/golden-out "$name" "$level" $args
done
grep -v '^#' tests/golden/traces.list | while read -r name level args; do
  [[ -n $name ]] || continue
  # shellcheck disable=SC2086
  bash tests/golden/golden_trace.sh bless build/bin . build/golden-out "$name" "$level" $args
done
git status --short tests/golden/images tests/golden/traces
