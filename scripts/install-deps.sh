#!/usr/bin/env bash
# Installs the Debian packages tarn needs to build, test and run. Idempotent: when every
# package is already there it prints nothing and touches nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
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
((${#missing[@]} == 0)) && exit 0

echo "install-deps: installing ${missing[*]}"
sudo=()
if ((EUID != 0)); then
  command -v sudo >/dev/null || { echo "error: install-deps: not root and no sudo to install ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
