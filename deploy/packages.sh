#!/usr/bin/env bash
# Installs the Debian 12 packages that are missing, for one purpose:
#   deploy/packages.sh build   - build and run the kiosk
#   deploy/packages.sh test    - also what the tests need (googletest, node for the glTF validator)
# Already-installed packages are left alone, so this is quick on a prepared machine.
set -euo pipefail

build_pkgs=(build-essential cmake pkg-config
  libsdl2-dev libglm-dev libinput-dev libudev-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libmeshoptimizer-dev
  libfreetype-dev libharfbuzz-dev libfontconfig-dev fonts-dejavu-core
  libegl-dev libgles-dev libgbm-dev libegl-mesa0 libgl1-mesa-dri libsystemd-dev)
test_pkgs=(libgtest-dev libgmock-dev googletest xvfb xauth)

want=("${build_pkgs[@]}")
if [ "${1:-build}" = test ]; then
  want+=("${test_pkgs[@]}")
  # The Khronos glTF validator runs on Node.js; a machine that already has node keeps its own.
  command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || want+=(nodejs npm)
fi

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deploy: installing missing Debian packages: ${missing[*]}"
sudo=()
if [ "$(id -u)" != 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "deploy: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
