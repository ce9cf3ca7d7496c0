# Sourced by the scripts that drive a real window (tests/e2e/, the editor frame-time script).
# start_private_xvfb SCRATCH_DIR SCREEN: starts an X server on a display number it picks
# itself (-displayfd), so parallel runs never share one, waits until it is up, exports DISPLAY
# and sets xvfb_pid for the caller's cleanup. SCREEN is WxHxDEPTH, like 1024x768x24.
start_private_xvfb() {
  local scratch=$1 screen=$2
  Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp 3>"$scratch/display" >/dev/null 2>&1 &
  xvfb_pid=$!
  for _ in $(seq 100); do [[ -s "$scratch/display" ]] && break; sleep 0.05; done
  if ! kill -0 "$xvfb_pid" 2>/dev/null || [[ ! -s "$scratch/display" ]]; then
    echo "Xvfb did not start" >&2
    return 1
  fi
  DISPLAY=:$(head -n 1 "$scratch/display")
  export DISPLAY
}
