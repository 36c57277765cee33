#!/usr/bin/env bash
# Speed and accuracy of the post passes on the built-in scene, against the exact reference
# (pipelines/reference.json: 16 samples per pixel, ray-traced shadows):
#  1. anti-aliasing: no AA, FXAA (each preset) and MSAA 4x — RMSE (8-bit units, `facet compare`)
#     against the reference, and the median GPU frame time (`--stats`);
#  2. SSAO: GPU time of DepthNormal + SSAO + AOBlur in pipelines/viewer.json per quality setting.
# Usage: scripts/bench-post.sh [BUILD_DIR]   (SIZE=WxH, FRAMES=N; default 640x360, 30)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
size=${SIZE:-640x360}
frames=${FRAMES:-30}
out=out/bench-post
mkdir -p "$out"
facet="$build/bin/facet"

# forward_nomsaa.json with FXAA after Tonemap.
fxaa_pipeline() {
    python3 - "$1" > "$out/forward_fxaa_$1.json" <<'PY'
import json, sys
p = json.load(open("pipelines/forward_nomsaa.json"))
p["pipeline"] = "forward_fxaa"
for q in p["passes"]:
    if q["type"] == "Tonemap": q["outputs"]["ldr"] = "ldr_mapped"
p["passes"].append({"name": "fxaa", "type": "FXAA", "inputs": {"src": "ldr_mapped"},
                    "outputs": {"dst": "ldr"}, "params": {"preset": sys.argv[1]}})
json.dump(p, sys.stdout, indent=1)
PY
}

frame_ms() {  # median frame GPU time from a --stats file
    python3 -c "import json,sys; print('%.3f' % json.load(open(sys.argv[1]))['frame_gpu_ms'])" "$1"
}
pass_ms() {  # summed GPU time of the passes of the given types
    python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
print('%.3f' % sum(p['gpu_ms'] for p in j['passes'] if p['type'] in sys.argv[2:]))" "$@"
}

"$facet" render --pipeline pipelines/reference.json --size "$size" --out "$out/reference.png" > /dev/null 2>&1
echo "anti-aliasing at $size (RMSE against the 16x supersampled reference, 8-bit units):"
printf '%-14s %8s %10s\n' method rmse frame_ms
run_aa() {  # name pipeline [--set ...]
    local name=$1 pipeline=$2
    shift 2
    "$facet" render --pipeline "$pipeline" --size "$size" --frames "$frames" --out "$out/$name.png" \
        --stats "$out/$name.json" "$@" > /dev/null 2>&1
    local rmse
    rmse=$("$facet" compare "$out/reference.png" "$out/$name.png" --tolerance 255 | sed -n 's/.*RMSE \([0-9.]*\).*/\1/p')
    printf '%-14s %8s %10s\n' "$name" "$rmse" "$(frame_ms "$out/$name.json")"
}
run_aa no_aa pipelines/forward_nomsaa.json
for preset in 20 12 39; do
    fxaa_pipeline "$preset"
    run_aa "fxaa_$preset" "$out/forward_fxaa_$preset.json"
done
run_aa msaa4 pipelines/forward.json

echo
echo "SSAO in pipelines/viewer.json at $size (GPU ms of DepthNormal + SSAO + AOBlur; frame):"
printf '%-12s %10s %10s\n' quality ao_ms frame_ms
for q in "2 4" "4 6" "8 12" "16 16"; do
    set -- $q
    name="ssao_${1}x$2"
    "$facet" render --pipeline pipelines/viewer.json --size "$size" --frames "$frames" --out "$out/$name.png" \
        --stats "$out/$name.json" --set "ssao.directions=$1" --set "ssao.steps=$2" > /dev/null 2>&1
    printf '%-12s %10s %10s\n' "${1}x$2" "$(pass_ms "$out/$name.json" DepthNormal SSAO AOBlur)" \
        "$(frame_ms "$out/$name.json")"
done
