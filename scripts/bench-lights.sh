#!/usr/bin/env bash
# Frame time against the number of lights of each kind (issue 15): the built-in scene at 480x270
# with the default pipeline (shadow-casting lights: one ShadowDepth or PointShadowDepth instance
# each, 4x MSAA), N = 1..32 directional, point or spot lights of 1/N of the light each, spread on
# a circle. `facet render --frames F --stats`: the median GPU time (timer queries) of the last
# frames, per pass type. Writes docs/bench/lights_scaling.csv.
# Usage: scripts/bench-lights.sh [--frames F] [--out FILE.csv] [--build DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=6
out=docs/bench/lights_scaling.csv
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    *) echo "bench-lights: unknown option $1" >&2; exit 2 ;;
  esac
done
facet="$build/bin/facet"
[ -x "$facet" ] || { echo "bench-lights: no $facet (build first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "kind,lights,frame_gpu_ms,shadow_gpu_ms,forward_gpu_ms,frame_cpu_ms" > "$out"
for kind in directional point spot; do
  for n in 1 2 4 8 16 32; do
    args=()
    for ((i = 0; i < n; i++)); do
      read -r x z az <<<"$(python3 -c "import math; a=2*math.pi*$i/$n; print(f'{3*math.cos(a):.4f} {3*math.sin(a):.4f} {360*$i/$n:.2f}')")"
      case $kind in
        directional) args+=(--light "$az,45,$(python3 -c "print(3/$n)")") ;;
        point) args+=(--point-light "$x,3,$z,$(python3 -c "print(40/$n)")") ;;
        spot) args+=(--spot-light "$x,3,$z,0,0,0,$(python3 -c "print(60/$n)"),inf,25,40") ;;
      esac
    done
    "$facet" render --size 480x270 --frames "$frames" --stats "$tmp/s.json" --out "$tmp/x.png" "${args[@]}" \
      > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
    python3 - "$tmp/s.json" "$kind" "$n" >> "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
shadow = sum(p["gpu_ms"] for p in d["passes"] if p["type"] in ("ShadowDepth", "PointShadowDepth"))
forward = sum(p["gpu_ms"] for p in d["passes"] if p["type"] == "PBRForward")
print(f"{sys.argv[2]},{sys.argv[3]},{d['frame_gpu_ms']:.2f},{shadow:.2f},{forward:.2f},{d['frame_cpu_ms']:.2f}")
PY
    tail -1 "$out"
  done
done
echo "bench-lights: wrote $out"
