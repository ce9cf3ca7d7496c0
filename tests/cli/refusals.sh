# Sourced by the tests/cli scripts: pass/fail counting and the one-line refusal check.
# Set `tool` (the binary) and `scratch` (a temporary folder) before calling refused.
failures=0 passes=0
ok() { echo "ok   $1"; passes=$((passes + 1)); }
bad() { echo "FAIL $1"; failures=$((failures + 1)); }

refused() {  # refused NAME PATTERN ARGS...: exit 1, one stderr line matching ^error: PATTERN
  local name=$1 pattern=$2
  shift 2
  "$tool" "$@" >/dev/null 2>"$scratch/err"
  local rc=$?
  if [[ $rc -eq 1 && $(wc -l <"$scratch/err") -eq 1 ]] && grep -Eq "^error: $pattern" "$scratch/err"; then
    ok "refuses $name: $(cat "$scratch/err")"
  else
    bad "refuses $name (exit $rc): $(cat "$scratch/err")"
  fi
}

finish() {  # the summary line; fails when any check did
  echo "$passes passed, $failures failed"
  [[ $failures -eq 0 ]]
}
