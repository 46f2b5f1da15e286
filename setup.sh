#!/usr/bin/env bash
# Installs every Debian 12 package that twinlight's build and tests need. Idempotent and quiet.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config python3 python3-glad
  libglm-dev nlohmann-json3-dev libtinygltf-dev libcli11-dev
  libopenimageio-dev openimageio-tools libembree-dev
  libegl-dev libegl1 libgl1-mesa-dri libosmesa6 libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev glslang-tools libfmt-dev
  libglfw3-dev xvfb clang-14 libclang-rt-14-dev
  libimgui-dev chromium fonts-dejavu-core
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO=sudo
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "setup: all ${#packages[@]} packages present"
