#!/usr/bin/env bash
# Windowed smoke test: 30 frames in a GLFW window under Xvfb, screenshot, compared with the
# headless render of the same view (same size, scene, pipeline and camera).
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
xvfb-run -a -s "-screen 0 1280x1024x24" "$facet" view --size 320x180 --frames 30 --screenshot "$dir/view.png"
"$facet" render --size 320x180 --frames 30 --out "$dir/render.png"
"$facet" compare "$dir/view.png" "$dir/render.png" --tolerance 2 --max-fraction 0.001
echo "window smoke test OK: facet view under Xvfb matches facet render"
