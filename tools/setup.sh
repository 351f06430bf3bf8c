#!/usr/bin/env bash
# Installs the Debian packages Penumbra builds, runs and tests with (Debian 12 "bookworm").
# Idempotent: only missing packages are installed; uses sudo when not root.
set -euo pipefail

packages=(
  cmake make g++ pkg-config ccache
  libglfw3-dev libglm-dev glslang-dev glslang-tools spirv-tools
  libvulkan-dev vulkan-tools mesa-vulkan-drivers vulkan-validationlayers
  libimgui-dev libstb-dev libtinygltf-dev nlohmann-json3-dev libgtest-dev
  xvfb xauth assimp-testmodels gnuplot-nox
  libembree-dev libtbb-dev libopenexr-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" != 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
