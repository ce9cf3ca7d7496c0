#!/usr/bin/env bash
# The dependency rule of DESIGN.md: the pure libraries (assets, core, level, sim, reflect) and the
# GL-free tool code include no OpenGL, EGL, GLFW or ImGui header and nothing from gl/ or
# render/. (The system include path would let such an include compile, so it is checked.)
# usage: pure_libraries_have_no_gl.sh SOURCE_DIR
set -euo pipefail
src=$1
pattern='#include *[<"](epoxy/|GL/|GLES|EGL/|GLFW/|imgui|gl/|render/)'
if grep -rnE "$pattern" "$src"/runtime/{assets,core,level,sim,reflect} "$src"/runtime/apps/schedule "$src"/runtime/apps/common \
  "$src"/runtime/apps/simtool/sim_options.* "$src"/runtime/apps/viewer/viewer_options.* \
  "$src"/editor/model "$src"/editor/ui/{editor_options,shortcuts,viewport_camera}.*; then
  echo "a pure library includes GL, windowing or UI code (above)" >&2
  exit 1
fi
echo "pure libraries include no GL, EGL, GLFW or ImGui"
