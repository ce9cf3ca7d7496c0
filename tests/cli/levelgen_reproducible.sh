#!/usr/bin/env bash
# The committed sample levels are exactly what the generator makes.
# usage: levelgen_reproducible.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$bin/tarn-levelgen" "$scratch" >/dev/null
for level in twin-lakes terraces many-ponds ridge; do
  # Every file, props/ assets included.
  while IFS= read -r name; do
    cmp "$scratch/$level/$name" "$src/levels/$level/$name" || {
      echo "levels/$level/$name differs from the generator's output: run 'make levels'" >&2
      exit 1
    }
  done < <(cd "$scratch/$level" && find . -type f | sort)
done
echo "levels/ matches tarn-levelgen's output"
