#!/usr/bin/env bash
# tarn-bench's command line (no benchmark is run): --help for the tool and each suite on stdout
# with exit code 0, and one-line refusals of a missing or unknown suite and of bad suite options.
# usage: bench_cli.sh BIN_DIR
set -uo pipefail
tool=$1/tarn-bench
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
source "$(dirname "$0")/refusals.sh"

helps() {  # helps NAME PATTERN ARGS...: exit 0, PATTERN on stdout, nothing on stderr
  local name=$1 pattern=$2
  shift 2
  if "$tool" "$@" >"$scratch/out" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] &&
    grep -Eq -e "$pattern" "$scratch/out"; then
    ok "$name"
  else
    bad "$name: $(cat "$scratch/err")"
  fi
}

helps "--help lists the suites" '^  reflections ' --help
helps "paint --help" '^usage: tarn-bench paint' paint --help
helps "reflections --help" '--captures K' reflections --help
helps "flow --help" '^usage: tarn-bench flow' flow --help
refused "no suite" "SUITE: missing"
refused "unknown suite" "mystery: unknown suite" mystery
refused "unknown option" "--fast: unknown option" --fast
refused "unknown suite option" "--fast: unknown option" paint --fast
refused "bad number" "--size: needs a mask side in samples, in \[64, 8192\]$" paint --size big
refused "out of range" "--dt: needs seconds per frame, in \(0, 1\]$" reflections --dt 3
refused "captures over the level limit" "--captures: needs a capture count, in \[0, 64\]$" reflections --captures 65
refused "repeated option" "--frames: given more than once$" reflections --frames 10 --frames 20
refused "unknown lookup" "--lookup: must be plain, march or both$" reflections --lookup fancy
refused "warm-up too long" "--warmup: must be smaller than --frames$" reflections --frames 10 --warmup 10
refused "unknown tuning key" "--tuning: no tuning key foo \\(the keys: " reflections --tuning foo=1
refused "tuning value out of range" "--tuning: blend_start_w needs a number, in \\[0, 1\\]$" reflections --tuning blend_start_w=2
refused "flow warm-up too long" "--warmup: must be smaller than --frames$" flow --frames 10 --warmup 10
refused "flow on a level without a flow map" ".*/pool: water.flow: the level has no flow map to measure$" \
  flow --level "$(dirname "$0")/../golden/levels/pool"

finish
