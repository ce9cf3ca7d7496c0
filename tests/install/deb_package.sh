#!/usr/bin/env bash
# cpack -G DEB from the build folder, then the packages inspected with dpkg-deb: name, version,
# maintainer, dependencies (dpkg-shlibdeps' for tarn, the stated list for tarn-dev) and
# description; the contents (the tools, the shaders, the levels; the libraries, headers and
# CMake package in tarn-dev); and tarn-viewer run from the package extracted into a scratch
# root: --help, --version, and a headless frame of the packaged twin-lakes level.
# usage: deb_package.sh BUILD_DIR VERSION
set -uo pipefail
build=$(cd "$1" && pwd) version=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0
check() {  # check NAME CONDITION-COMMAND...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}

SECONDS=0
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/out") \
  >"$scratch/cpack.log" 2>&1 || { echo "FAIL cpack -G DEB"; tail -30 "$scratch/cpack.log"; exit 1; }
echo "     cpack took ${SECONDS} s"
arch=$(dpkg --print-architecture)
tarn=$scratch/out/tarn_${version}_$arch.deb dev=$scratch/out/tarn-dev_${version}_$arch.deb
check "cpack wrote tarn_${version}_$arch.deb" test -f "$tarn"
check "cpack wrote tarn-dev_${version}_$arch.deb" test -f "$dev"
[[ -f $tarn && -f $dev ]] || exit 1

field() { dpkg-deb -f "$1" "$2"; }
check "tarn: Package" test "$(field "$tarn" Package)" = tarn
check "tarn: Version is the project's" test "$(field "$tarn" Version)" = "$version"
check "tarn: a Maintainer" bash -c "dpkg-deb -f '$tarn' Maintainer | grep -q '<.*@.*>'"
depends=$(field "$tarn" Depends)
echo "     tarn Depends: $depends"
for lib in libc6 libstdc++6 libopenimageio libglfw3 libepoxy0 libtinygltf; do
  check "tarn: Depends names $lib (dpkg-shlibdeps)" grep -q "$lib" <<<"$depends"
done
check "tarn: a Description" bash -c "dpkg-deb -f '$tarn' Description | grep -q 'reflection scheduler'"
check "tarn: its synopsis" test "$(field "$tarn" Description | head -1)" = "level editor and runtime for games with many small bodies of water"
check "tarn-dev: its synopsis" test "$(field "$dev" Description | head -1)" = "tarn's pure libraries, headers and CMake package"
check "tarn-dev: Package" test "$(field "$dev" Package)" = tarn-dev
check "tarn-dev: Depends names what tarnConfig.cmake finds" \
  bash -c "dpkg-deb -f '$dev' Depends | grep -q 'libopenimageio-dev' && dpkg-deb -f '$dev' Depends | grep -q 'libtinygltf-dev'"

dpkg-deb -c "$tarn" | awk '{ print $6 }' >"$scratch/tarn.list"
dpkg-deb -c "$dev" | awk '{ print $6 }' >"$scratch/dev.list"
for file in ./usr/bin/tarn-viewer ./usr/bin/tarn-editor ./usr/bin/tarn-schedule ./usr/bin/tarn-sim \
  ./usr/bin/tarn-levelgen ./usr/share/tarn/shaders/water.frag ./usr/share/tarn/shaders/common/lighting.glsl \
  ./usr/share/tarn/levels/twin-lakes/level.json ./usr/share/tarn/levels/twin-lakes/props/boat.glb \
  ./usr/share/tarn/levels/terraces/terrain.png; do
  check "tarn holds $file" grep -qxF "$file" "$scratch/tarn.list"
done
check "tarn holds no headers or libraries" bash -c "! grep -qE '^./usr/(include|lib)/' '$scratch/tarn.list'"
for file in ./usr/include/tarn/reflect/reflection_scheduler.h ./usr/include/tarn/core/version.h \
  ./usr/lib/libtarn_reflect.a ./usr/lib/cmake/tarn/tarnConfig.cmake; do
  check "tarn-dev holds $file" grep -qxF "$file" "$scratch/dev.list"
done

root=$scratch/root
dpkg-deb -x "$tarn" "$root"
viewer=$root/usr/bin/tarn-viewer
"$viewer" --help >"$scratch/help.txt" 2>&1
check "packaged tarn-viewer --help: exit code 0" test $? -eq 0
check "... prints its usage" grep -q '^usage: tarn-viewer LEVEL' "$scratch/help.txt"
check "packaged tarn-viewer --version" test "$("$viewer" --version)" = "tarn-viewer (tarn) $version"
# The binaries embed their shaders; a frame from the packaged level shows they build there.
"$viewer" "$root/usr/share/tarn/levels/twin-lakes" --headless --size 64x36 --frames 1 \
  --screenshot "$scratch/frame.png" >"$scratch/render.txt" 2>&1
check "packaged tarn-viewer renders the packaged twin-lakes headless" test $? -eq 0 -a -s "$scratch/frame.png"
[[ -s $scratch/frame.png ]] || tail -5 "$scratch/render.txt"
exit $((failures > 0))
