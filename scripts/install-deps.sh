#!/usr/bin/env bash
# Installs every Debian package Facet needs to build, test, benchmark and fuzz.
# Idempotent: packages already present are left alone; apt-get update runs only
# when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  clang libclang-rt-14-dev                 # fuzzers + sanitizers
  libglm-dev libglfw3-dev libassimp-dev nlohmann-json3-dev libstb-dev doctest-dev
  libegl-dev libegl1-mesa-dev libgl-dev libgl1-mesa-dri libglx-mesa0 mesa-utils
  python3 python3-glad                     # glad is generated at build time
  libtinyexr-dev                           # EXR dumps
  libembree-dev                            # exact-visibility reference
  libimgui-dev                             # viewer panel
  glslang-tools                            # offline shader validation
  xvfb xauth                               # windowed smoke test
  python3-matplotlib                       # benchmark charts
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
