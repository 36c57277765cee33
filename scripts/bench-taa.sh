#!/usr/bin/env bash
# Temporal AA against the 16x supersampled image of the same shading (issue 19 item 3):
# pipelines/forward_nomsaa.json rendered at 4x4 the size and box-downsampled (Downsample,
# factor 4; 16 samples per pixel on a regular grid), with the same shadow maps, so the error is
# the anti-aliasing's alone. Points:
#  - TAA (pipelines/taa.json) after N = 1, 2, 4, 8, 16, 32 still, jittered frames
#    (`facet render --frames N` outputs the last);
#  - no AA (forward_nomsaa.json, "MSAA 1x"), MSAA 4x (forward.json), FXAA preset 12 after Tonemap.
# Error: RMSE of the 8-bit sRGB output against the reference (`facet compare`, 8-bit units).
# Time: the median frame GPU time of the run (`--stats`, frame_gpu_ms), and for TAA the time to
# reach the point (N x the frame time). Writes docs/bench/taa.csv and docs/bench/taa.md.
# Usage: scripts/bench-taa.sh [BUILD_DIR]   (SIZE=WxH, default 320x180; SCENE=path, default the
# built-in scene)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
size=${SIZE:-320x180}
scene_args=()
[[ -n "${SCENE:-}" ]] && scene_args=(--scene "$SCENE")
out=out/bench-taa
mkdir -p "$out" docs/bench
facet="$build/bin/facet"

# The 16x supersampled reference pipeline and the FXAA one, from the shipped files.
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
base = json.load(open("pipelines/forward_nomsaa.json"))
ss = json.loads(json.dumps(base))
ss["pipeline"] = "ss16"
ss["resources"] = {"hdr_ss": {"format": "rgba16f", "size": {"scale": 4}},
                   "depth_ss": {"format": "depth32f", "size": {"scale": 4}}}
passes = []
for q in ss["passes"]:
    if q["type"] == "PBRForward":
        q["outputs"] = {"color": "hdr_ss", "depth": "depth_ss"}
        passes.append(q)
        passes.append({"name": "downsample", "type": "Downsample", "inputs": {"src": "hdr_ss"},
                       "outputs": {"dst": "hdr"}, "params": {"factor": 4}})
    else:
        passes.append(q)
ss["passes"] = passes
json.dump(ss, open(out + "/ss16.json", "w"), indent=1)
fx = json.loads(json.dumps(base))
fx["pipeline"] = "forward_fxaa"
for q in fx["passes"]:
    if q["type"] == "Tonemap": q["outputs"]["ldr"] = "ldr_mapped"
fx["passes"].append({"name": "fxaa", "type": "FXAA", "inputs": {"src": "ldr_mapped"},
                     "outputs": {"dst": "ldr"}, "params": {"preset": "12"}})
json.dump(fx, open(out + "/fxaa.json", "w"), indent=1)
PY

frame_ms() {  # median frame GPU time from a --stats file
    python3 -c "import json,sys; print('%.3f' % json.load(open(sys.argv[1]))['frame_gpu_ms'])" "$1"
}
rmse_of() {  # RMSE of an image against the reference, 8-bit units
    "$facet" compare "$out/reference.png" "$1" --tolerance 255 | sed -n 's/.*RMSE \([0-9.]*\).*/\1/p'
}

"$facet" render "${scene_args[@]}" --pipeline "$out/ss16.json" --size "$size" \
    --out "$out/reference.png" > /dev/null 2>&1
csv=docs/bench/taa.csv
echo "method,frames,rmse,frame_ms,time_to_point_ms" > "$csv"
point() {  # method frames pipeline
    local method=$1 frames=$2 pipeline=$3 name="$1_$2"
    "$facet" render "${scene_args[@]}" --pipeline "$pipeline" --size "$size" --frames "$frames" \
        --out "$out/$name.png" --stats "$out/$name.json" > /dev/null 2>&1
    local rmse ms
    rmse=$(rmse_of "$out/$name.png")
    ms=$(frame_ms "$out/$name.json")
    # TAA's point costs every frame it took; a spatial method's costs one frame.
    local total
    total=$(python3 -c "import sys; print('%.3f' % (float(sys.argv[1]) * (int(sys.argv[2]) if sys.argv[3] == 'taa' else 1)))" "$ms" "$frames" "$method")
    echo "$method,$frames,$rmse,$ms,$total" >> "$csv"
    printf '%-8s %6s %8s %10s %12s\n' "$method" "$frames" "$rmse" "$ms" "$total"
}
printf '%-8s %6s %8s %10s %12s\n' method frames rmse frame_ms time_ms
for n in 1 2 4 8 16 32; do point taa "$n" pipelines/taa.json; done
# The spatial methods render as many frames as TAA's longest run so their medians are as steady.
point msaa1 32 pipelines/forward_nomsaa.json
point msaa4 32 pipelines/forward.json
point fxaa 32 "$out/fxaa.json"

python3 - "$csv" "$size" "${SCENE:-built-in scene}" > docs/bench/taa.md <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("# Temporal AA against the 16x supersampled image\n")
print(f"`scripts/bench-taa.sh` writes this file and taa.csv: {sys.argv[3]}, {sys.argv[2]}, the default "
      "camera standing still. Reference: `forward_nomsaa.json` rendered at 4x4 the size and "
      "box-downsampled (16 samples per pixel, the same shadow maps and shading), so the error is "
      "the anti-aliasing's alone. RMSE of the 8-bit sRGB output (`facet compare`, 8-bit units). "
      "TAA (`pipelines/taa.json`, feedback 0.95, YCoCg clamp on, blend in linear HDR) after N "
      "jittered frames (`facet render --frames N`); frame ms is the median frame GPU time "
      "(`--stats`), time to point = N x frame ms for TAA, one frame for the spatial methods. "
      "GPU times are llvmpipe's timer queries: compare them with each other, not with a GPU.\n")
print("| method | frames | RMSE | frame ms | time to point ms |")
print("|---|---|---|---|---|")
names = {"taa": "TAA", "msaa1": "no AA (MSAA 1x)", "msaa4": "MSAA 4x", "fxaa": "FXAA 12"}
for r in rows:
    frames = r["frames"] if r["method"] == "taa" else "-"
    print(f"| {names[r['method']]} | {frames} | {r['rmse']} | {r['frame_ms']} | {r['time_to_point_ms']} |")
print("\n![](taa.png)")
PY
# The chart (error over the time to reach each point): Debian's python3 has matplotlib.
py=python3
[[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
"$py" scripts/plot_aa.py docs/bench/taa.csv docs/bench/taa.png \
    "Temporal AA, forward_nomsaa.json (${SCENE:-built-in scene}, $size)" || echo "no chart (matplotlib missing)"
echo "wrote docs/bench/taa.csv, docs/bench/taa.md, docs/bench/taa.png"
