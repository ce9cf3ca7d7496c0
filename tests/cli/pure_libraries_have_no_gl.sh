#!/usr/bin/env bash
# The dependency rule of docs/architecture.md:
# 1. the pure libraries (core, level, sim, reflect, assets, world, the editor model) and the
#    GL-free tool code include no OpenGL, EGL, GLFW or ImGui header and nothing from gl/ or
#    render/ (the system include path would let such an include compile, so it is checked);
# 2. the pure libraries are layered: each includes only the project folders below it
#    (core < level < sim, reflect < world; assets < world), never the world, the renderer,
#    the apps or the editor from below.
# usage: pure_libraries_have_no_gl.sh SOURCE_DIR
set -euo pipefail
src=$1
pattern='#include *[<"](epoxy/|GL/|GLES|EGL/|GLFW/|imgui|gl/|render/)'
if grep -rnE "$pattern" "$src"/runtime/{assets,core,level,sim,reflect,world} "$src"/runtime/apps/schedule "$src"/runtime/apps/common \
  "$src"/runtime/apps/simtool/sim_options.* "$src"/runtime/apps/viewer/viewer_options.* \
  "$src"/editor/model "$src"/editor/ui/{commands,editor_options,editor_state,status_line,viewer_launcher,viewport_camera}.*; then
  echo "a pure library includes GL, windowing or UI code (above)" >&2
  exit 1
fi

# folder: the project folders it must not include from.
declare -A forbidden=(
  [core]='level|sim|reflect|assets|world'
  [level]='sim|reflect|assets|world'
  [sim]='reflect|assets|world'
  [reflect]='sim|assets|world'
  [assets]='level|sim|reflect|world'
  [world]='apps|model|ui|viewer'
)
status=0
for folder in "${!forbidden[@]}"; do
  if grep -rnE "#include *\"(${forbidden[$folder]})/" "$src/runtime/$folder"; then
    echo "runtime/$folder includes from a layer above it (above): see docs/architecture.md" >&2
    status=1
  fi
done
((status == 0)) || exit 1
echo "pure libraries include no GL, EGL, GLFW or ImGui, and each only the layers below it"
