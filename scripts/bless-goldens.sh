#!/usr/bin/env bash
# `make bless`: re-renders every golden image listed in tests/golden/images.list into
# tests/golden/images/. Open each changed PNG and check it shows what it should before
# committing: a golden is a claim that the picture is right.
set -euo pipefail
cd "$(dirname "$0")/.."
grep -v '^#' tests/golden/images.list | while read -r name level args; do
  [[ -n $name ]] || continue
  # shellcheck disable=SC2086
  bash tests/golden/golden_image.sh bless build/bin . build/golden-out "$name" "$level" $args
done
git status --short tests/golden/images
