#!/usr/bin/env bash
# Installs the Debian packages tarn needs to build, test and run. Idempotent: when every
# package is already there it prints nothing and touches nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format clang-14 libclang-rt-14-dev
  libglfw3-dev libimgui-dev libstb-dev libglm-dev libtinygltf-dev
  libopenimageio-dev openimageio-tools nlohmann-json3-dev libcli11-dev
  libepoxy-dev libegl-dev libopengl0 libgl1 libgl1-mesa-dri libegl-mesa0 libgbm1
  libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev
  xvfb xauth xdotool x11-utils imagemagick
  gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$'; then
    missing+=("$p")
  fi
done
# The Khronos glTF validator (npm package gltf-validator, the version tests/tools/gltf-validator
# pins) into build-gltf-validator/, where the glTF test (tests/cli/gltf_validator.sh) looks.
install_gltf_validator() {
  local root dir
  root=$(cd "$(dirname "$0")/.." && pwd)
  dir=$root/build-gltf-validator
  [[ -d $dir/node_modules/gltf-validator ]] && return 0
  command -v npm >/dev/null || { echo "error: install-deps: npm is needed for the glTF validator" >&2; exit 1; }
  echo "install-deps: installing the glTF validator (npm) into build-gltf-validator/"
  mkdir -p "$dir"
  cp "$root/tests/tools/gltf-validator/package.json" "$root/tests/tools/gltf-validator/package-lock.json" "$dir/"
  (cd "$dir" && npm ci --silent --no-audit --no-fund >/dev/null) ||
    { echo "error: install-deps: npm could not install gltf-validator into $dir" >&2; exit 1; }
}

if ((${#missing[@]} == 0)); then
  install_gltf_validator
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=()
if ((EUID != 0)); then
  command -v sudo >/dev/null || { echo "error: install-deps: not root and no sudo to install ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
install_gltf_validator
echo "install-deps: done"
