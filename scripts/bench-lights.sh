#!/usr/bin/env bash
# Frame time against the number of lights of each kind (issue 15): the built-in scene at 320x180
# with the default pipeline (shadow-casting lights: one ShadowDepth or PointShadowDepth instance
# each, 4x MSAA) at the auto shadow resolution (resolution_mode auto: 512² maps, 256² cube faces
# at this size; the fixed 2048² default would allocate 512 MiB for 32 directional lights),
# N = 1..32 directional, point or spot lights of 1/N of the light each, spread on a circle.
# `facet render --frames F --stats`: the median GPU time (timer queries) of the frames, per pass
# type, in R separate runs: the CSV has the median of the runs' medians and their min and max.
# Writes docs/bench/lights_scaling.csv.
# Usage: scripts/bench-lights.sh [--frames F] [--runs R] [--out FILE.csv] [--build DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=4
runs=3
out=docs/bench/lights_scaling.csv
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    *) echo "bench-lights: unknown option $1" >&2; exit 2 ;;
  esac
done
facet="$build/bin/facet"
[ -x "$facet" ] || { echo "bench-lights: no $facet (build first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "kind,lights,frame_gpu_ms,frame_gpu_min_ms,frame_gpu_max_ms,shadow_gpu_ms,forward_gpu_ms,frame_cpu_ms,runs,frames" > "$out"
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
    for ((r = 0; r < runs; r++)); do
      "$facet" render --size 320x180 --frames "$frames" --stats "$tmp/s$r.json" --out "$tmp/x.png" \
        --set shadow.resolution_mode=auto --set point_shadow.resolution_mode=auto "${args[@]}" \
        > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
    done
    python3 - "$tmp" "$runs" "$kind" "$n" "$frames" >> "$out" <<'PY'
import json, statistics, sys
tmp, runs, kind, n, frames = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
rows = []
for r in range(runs):
    d = json.load(open(f"{tmp}/s{r}.json"))
    shadow = sum(p["gpu_ms"] for p in d["passes"] if p["type"] in ("ShadowDepth", "PointShadowDepth"))
    forward = sum(p["gpu_ms"] for p in d["passes"] if p["type"] == "PBRForward")
    rows.append((d["frame_gpu_ms"], shadow, forward, d["frame_cpu_ms"]))
med = lambda i: statistics.median(x[i] for x in rows)
gpu = [x[0] for x in rows]
print(f"{kind},{n},{med(0):.2f},{min(gpu):.2f},{max(gpu):.2f},{med(1):.2f},{med(2):.2f},{med(3):.2f},{runs},{frames}")
PY
    tail -1 "$out"
  done
done
echo "bench-lights: wrote $out"
