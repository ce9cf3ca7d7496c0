#!/usr/bin/env bash
# cmake --install into a temporary prefix, then, against that prefix alone, build and run
# examples/embed-scheduler (find_package(tarn), tarn::reflect) and a small consumer of
# tarn::world; check the installed layout and what the example prints: at most two captures a
# frame, every group captured, and the capture costs it reports back reaching the scheduler's
# predictions (with the report off, the predictions stay the cost model's first guess).
# usage: embed_scheduler.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix
failures=0
check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}
fail_now() { echo "FAIL $1"; [[ -f ${2:-} ]] && tail -30 "$2"; exit 1; }

SECONDS=0
cmake --install "$build" --prefix "$prefix" >"$scratch/install.log" 2>&1 || fail_now "cmake --install" "$scratch/install.log"
for file in bin/tarn-viewer bin/tarn-editor bin/tarn-schedule bin/tarn-sim bin/tarn-levelgen \
  share/tarn/levels/twin-lakes/level.json share/tarn/levels/twin-lakes/props/boat.glb \
  share/tarn/levels/terraces/level.json share/tarn/shaders/water.frag \
  share/tarn/shaders/common/lighting.glsl share/doc/tarn/CHANGELOG.md \
  include/tarn/reflect/reflection_scheduler.h include/tarn/world/world.h \
  include/tarn/core/version.h lib/libtarn_reflect.a lib/cmake/tarn/tarnConfig.cmake \
  lib/cmake/tarn/tarnConfigVersion.cmake lib/cmake/tarn/tarnTargets.cmake; do
  check "installed $file" test -e "$prefix/$file"
done
check "no test helper is installed" bash -c "! ls '$prefix/bin' | grep -qv '^tarn-'"

# The same compiler cache as the build, where there is one; nothing else of the build.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Paths under the scratch folder hash as relative ones, so a rerun hits the cache.
export CCACHE_BASEDIR=$scratch
configure_and_build() {  # configure_and_build SOURCE BINARY
  cmake -S "$1" -B "$2" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "${launcher[@]}" >"$2.log" 2>&1 &&
    cmake --build "$2" -j2 >>"$2.log" 2>&1
}
configure_and_build "$src/examples/embed-scheduler" "$scratch/example" ||
  fail_now "examples/embed-scheduler configures and builds against the prefix" "$scratch/example.log"
echo "     install, configure and build took ${SECONDS} s"
check "the example's build names nothing of tarn's build folder" \
  bash -c "! grep -rqF '$build' '$scratch/example/CMakeCache.txt' '$scratch/example/CMakeFiles'"

"$scratch/example/embed-scheduler" >"$scratch/own.txt" 2>&1
check "the example runs on its own ponds" test $? -eq 0
frames() { grep -c '^frame ' "$1"; }
check "90 frame plans printed" test "$(frames "$scratch/own.txt")" = 90
check "ponds 1 and 2 are coplanar: one group" grep -q '^  group 1 surfaces=1,2 ' "$scratch/own.txt"
check "at most two captures a frame" \
  awk -F'captured=' '/^frame / { split($2, w, " "); n = w[1] == "-" ? 0 : split(w[1], g, ","); if (n > 2) bad = 1 } END { exit bad }' "$scratch/own.txt"
check "every group captured at least once" \
  bash -c "grep -q '^summary: 90 frames, captures per group: 1:[1-9][0-9]* 3:[1-9][0-9]* 4:[1-9][0-9]*\$' '$scratch/own.txt'"
# Before any report the cost model guesses; after each group's first report it predicts what
# was reported (the simulated cost is fixed per group).
same_cost() {  # same_cost FILE FIRST LAST: predicted_ms == reported_ms on frames FIRST..LAST
  awk -v first="$2" -v last="$3" '/^frame / { f = $2 + 0; if (f < first || f > last) next;
      split($0, a, "predicted_ms="); split(a[2], p, " "); split($0, b, "reported_ms=");
      if (p[1] != b[2]) bad = 1 } END { exit bad }' "$1"
}
not() { ! "$@"; }
check "frame 0 is priced by the model's first guess" not same_cost "$scratch/own.txt" 0 0
check "the reported costs are what the last 30 frames predict" same_cost "$scratch/own.txt" 60 89

"$scratch/example/embed-scheduler" "$prefix/share/tarn/levels/terraces" >"$scratch/terraces.txt" 2>&1
check "the example plans the installed terraces level" test $? -eq 0
check "... 90 frames of it" test "$(frames "$scratch/terraces.txt")" = 90
check "... with captures" grep -q '^summary: 90 frames, captures per group: [0-9]' "$scratch/terraces.txt"
"$scratch/example/embed-scheduler" "$scratch/nowhere" >"$scratch/bad.txt" 2>&1
check "a missing level: exit code 1" test $? -eq 1
check "... and one error: line" bash -c "test \"\$(wc -l <'$scratch/bad.txt')\" = 1 && grep -q '^error: ' '$scratch/bad.txt'"

# Every exported library links from the prefix: tarn::world (level, sim, reflect, assets).
mkdir -p "$scratch/consumer-src"
cat >"$scratch/consumer-src/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(tarn_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tarn 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tarn::world)
CMAKE
cat >"$scratch/consumer-src/main.cpp" <<'CPP'
#include <cstdio>

#include "core/version.h"
#include "level/level_io.h"
#include "world/world.h"

int main(int, char** argv) {
  auto loaded = tarn::load_level(argv[1]);
  if (!loaded) return 1;
  tarn::world::PropAssets assets;
  tarn::world::WorldOptions options;
  options.level_folder = loaded->folder;
  auto world = tarn::world::World::create(loaded->level, assets, options);
  if (!world) return 1;
  world->step(1.0 / 60.0);
  std::printf("tarn %s: a world of %zu surfaces and %zu props\n", tarn::kVersion,
              loaded->level.water.surfaces.size(), loaded->level.props.size());
  return 0;
}
CPP
configure_and_build "$scratch/consumer-src" "$scratch/consumer" ||
  fail_now "a tarn::world consumer configures and builds against the prefix" "$scratch/consumer.log"
version=$(sed -n 's/^inline constexpr const char\* kVersion = "\(.*\)";$/\1/p' "$prefix/include/tarn/core/version.h")
check "a tarn::world consumer loads the installed twin-lakes with its props" \
  bash -c "'$scratch/consumer/consumer' '$prefix/share/tarn/levels/twin-lakes' | grep -q '^tarn $version: a world of [1-9][0-9]* surfaces and [1-9][0-9]* props\$'"
exit $((failures > 0))
