#!/usr/bin/env bash
# Installs every Debian package Facet needs to build, test, benchmark and fuzz.
# Idempotent: packages already present are left alone; apt-get update runs only
# when something is missing.
#   --conformance  also the conformance harness's parts (scripts/conformance.sh): Debian's
#                  chromium, python3-numpy, python3-pil, node + npm, and `npm ci` in
#                  scripts/conformance/ (@khronosgroup/gltf-viewer, playwright-core; no browser
#                  download: the harness launches /usr/bin/chromium).
set -euo pipefail

conformance=0
for a in "$@"; do
  case "$a" in
    --conformance) conformance=1 ;;
    *) echo "install-deps: unknown option $a (known: --conformance)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  clang libclang-rt-14-dev                 # fuzzers + sanitizers
  libglm-dev libglfw3-dev libassimp-dev libdraco-dev libmeshoptimizer-dev nlohmann-json3-dev libstb-dev doctest-dev
  libegl-dev libegl1-mesa-dev libgl-dev libgl1-mesa-dri libglx-mesa0 mesa-utils
  python3 python3-glad                     # glad is generated at build time
  libtinyexr-dev                           # EXR dumps
  libembree-dev                            # exact-visibility reference
  libimgui-dev                             # viewer panel
  glslang-tools                            # offline shader validation
  clang-format                             # the style check (scripts/check-format.sh)
  xvfb xauth                               # windowed smoke test
  python3-matplotlib                       # benchmark charts
)
if [ "$conformance" = 1 ]; then
  packages+=(chromium python3-numpy python3-pil)
  command -v npm >/dev/null || packages+=(nodejs npm)
fi

npm_install() {
  [ "$conformance" = 1 ] || return 0
  echo "install-deps: npm ci in scripts/conformance"
  (cd "$(dirname "$0")/conformance" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  npm_install
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
npm_install
echo "install-deps: done"
