#!/usr/bin/env bash
# PBRForward's GPU time (facet render --stats, median of the steady-state frames) for
# DamagedHelmet at 1280x720 and the built-in scene, with and without MSAA, for one binary or
# two run alternately (a shared machine's load drifts; interleaving keeps the comparison fair).
#   scripts/bench-shadow-lookup.sh                     # build/bin/facet, this tree's shaders
#   BEFORE=/tmp/facet-before BEFORE_ROOT=/tmp/shadow-base scripts/bench-shadow-lookup.sh
# BEFORE_ROOT is the FACET_ROOT (pipelines/, shaders/) of the old binary. REPEATS runs each.
# Prints one line per run (side, config, PBRForward ms, process CPU seconds) and a summary:
# median, min and max of the runs' PBRForward ms, and the median CPU seconds of a whole run
# (loading included: compare the sides, not the absolute value).
set -euo pipefail
cd "$(dirname "$0")/.."
after=${AFTER:-build/bin/facet}
before=${BEFORE:-}
before_root=${BEFORE_ROOT:-$PWD}
repeats=${REPEATS:-3}
frames=${FRAMES:-8}
helmet=${HELMET:-../shared/assets/damaged_helmet/glTF/DamagedHelmet.gltf}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# one SIDE BIN ROOT CONFIG SCENE PIPELINE: one render → "side config ms" in $tmp/runs
one() {
  local side=$1 bin=$2 root=$3 config=$4 scene=$5 pipeline=$6
  local args=(render --size 1280x720 --frames "$frames" --stats "$tmp/s.json" --out "$tmp/$side.png"
              --pipeline "$root/pipelines/$pipeline")
  [ "$scene" = builtin ] || args+=(--scene "$scene")
  /usr/bin/time -f "%U %S" -o "$tmp/time" env FACET_ROOT="$root" "$bin" "${args[@]}" >"$tmp/log" 2>&1 ||
    { cat "$tmp/log"; exit 1; }
  local ms cpu
  ms=$(python3 -c 'import json,sys; print(next(p["gpu_ms"] for p in json.load(open(sys.argv[1]))["passes"] if p["type"] == "PBRForward"))' "$tmp/s.json")
  cpu=$(awk '{print $1 + $2}' "$tmp/time")
  echo "$side $config $ms $cpu" | tee -a "$tmp/runs"
}

for r in $(seq "$repeats"); do
  for cfg in "helmet_msaa4 $helmet forward.json" "helmet_nomsaa $helmet forward_nomsaa.json" \
             "builtin_msaa4 builtin forward.json" "builtin_nomsaa builtin forward_nomsaa.json"; do
    set -- $cfg
    [ -z "$before" ] || one before "$before" "$before_root" "$1" "$2" "$3"
    one after "$after" "$PWD" "$1" "$2" "$3"
  done
done

python3 - "$tmp/runs" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    side, config, ms, cpu = line.split()
    runs.setdefault((config, side), []).append((float(ms), float(cpu)))
print("config side median_ms min_ms max_ms median_cpu_s runs")
for (config, side), v in sorted(runs.items()):
    ms = [m for m, _ in v]
    cpu = statistics.median(c for _, c in v)
    print(f"{config} {side} {statistics.median(ms):.1f} {min(ms):.1f} {max(ms):.1f} {cpu:.2f} {len(v)}")
PY
