#!/usr/bin/env bash
# Conformance harness: renders every shared glTF model with Facet and with the Khronos glTF
# Sample Renderer (headless Chromium), compares them and writes docs/conformance/ (README.md,
# results_<mode>.csv, run_<mode>.json, <mode>/<Model>.jpg). Not part of CI (it needs Chromium).
#
#   scripts/install-deps.sh --conformance     # once: chromium, python3-numpy/pil, npm packages
#   scripts/conformance.sh [--mode punctual|ibl] [--models PATTERN] [--size WxH] [--timeout S]
#                          [--env FILE.hdr] [--facet PATH] [--reuse-khronos] [--merge]
#                          [--no-anisotropy] [--work DIR] [--docs DIR]
#
# --merge with --models: only those models' rows and contact sheets are replaced; the other rows
# of results_<mode>.csv stay, and run_<mode>.json lists the partial run under partial_runs.
# PATTERN is an fnmatch pattern on model names (e.g. 'Damaged*'). Builds build/bin/facet first
# when it is missing (Release, Ninja). Every step is bounded by --timeout seconds per model and
# renderer; a model that fails or hangs is a failed row and the run goes on.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"

facet="$root/build/bin/facet"
for ((i = 1; i <= $#; i++)); do
  if [ "${!i}" = "--facet" ]; then j=$((i + 1)); facet="${!j}"; fi
done

die() { echo "conformance: $*" >&2; exit 2; }
command -v node >/dev/null || die "node missing: scripts/install-deps.sh --conformance"
[ -x "${CONFORMANCE_CHROMIUM:-/usr/bin/chromium}" ] || die "chromium missing: scripts/install-deps.sh --conformance"
[ -d scripts/conformance/node_modules/playwright-core ] && [ -d scripts/conformance/node_modules/@khronosgroup/gltf-viewer ] \
  || die "npm packages missing: scripts/install-deps.sh --conformance"
/usr/bin/python3 -c "import numpy, PIL" 2>/dev/null || die "python3-numpy / python3-pil missing: scripts/install-deps.sh --conformance"

if [ ! -x "$facet" ]; then
  echo "conformance: building $facet"
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target facet -j"$(nproc)"
fi

# WebGL2 must work in headless Chromium, and the network guard must abort a request elsewhere.
timeout 120 node scripts/conformance/khronos_render.mjs --probe \
  || die "probe failed: no WebGL2 in headless Chromium, or a non-loopback request got through"

exec /usr/bin/python3 scripts/conformance/conformance.py --facet "$facet" "$@"
