#!/usr/bin/env bash
# Every tool's --version: exactly "<tool> (tarn) <version>" on stdout, nothing on stderr, exit
# code 0, the version being the one in the top-level CMakeLists.txt's project() (the unit tests
# of apps/common check --version after other options).
# usage: version_cli.sh BIN_DIR VERSION TOOL...
set -uo pipefail
bin=$1 version=$2
shift 2
failures=0
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for tool in "$@"; do
  "$bin/$tool" --version >"$scratch/out" 2>"$scratch/err"
  code=$?
  want="$tool (tarn) $version"
  if [[ $code -eq 0 && $(cat "$scratch/out") == "$want" && ! -s $scratch/err ]]; then
    echo "ok   $tool --version: $want"
  else
    echo "FAIL $tool --version: exit $code, stdout '$(cat "$scratch/out")', stderr '$(cat "$scratch/err")' (want '$want')"
    failures=$((failures + 1))
  fi
done
[[ $# -ge 6 ]] || { echo "FAIL expected at least the six tools, got: $*"; failures=$((failures + 1)); }
exit $((failures > 0))
