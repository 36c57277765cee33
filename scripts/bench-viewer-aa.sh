#!/usr/bin/env bash
# Anti-aliasing of the viewer pipeline (pipelines/viewer.json) against its 16x supersampled
# image (issue 19 items 3 and 6): which AA the Sketchfab-like look ships with. The reference is
# viewer.json without TAA, with everything up to the ground shadow (the prepass, SSAO, AOBlur,
# PBRForward, Skybox, GroundShadow) rendered at 4x4 the size and box-downsampled in linear HDR
# (Downsample, factor 4) before Bloom, Tonemap and PostGrade, so the error is the anti-aliasing's
# alone. Points:
#  - TAA (the shipped viewer.json) after N = 1, 2, 4, 8, 16, 32 still, jittered frames;
#  - no AA (the TAA pass removed) and FXAA preset 12 (between Tonemap and PostGrade, where the
#    viewer had it before TAA).
# Error: RMSE of the 8-bit sRGB output against the reference (`facet compare`, 8-bit units).
# Time: the median frame GPU time of the run (`--stats`, frame_gpu_ms), and for TAA the time to
# reach the point (N x the frame time). Writes docs/bench/viewer_aa.csv and docs/bench/viewer_aa.md.
# Usage: scripts/bench-viewer-aa.sh [BUILD_DIR]   (SIZE=WxH, default 320x180; SCENE=path, default
# the built-in scene)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
size=${SIZE:-320x180}
scene_args=()
[[ -n "${SCENE:-}" ]] && scene_args=(--scene "$SCENE")
out=out/bench-viewer-aa
mkdir -p "$out" docs/bench
facet="$build/bin/facet"

python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
base = json.load(open("pipelines/viewer.json"))

def without_taa(desc):
    d = json.loads(json.dumps(desc))
    d.pop("resources", None)
    d["passes"] = [q for q in d["passes"] if q["type"] != "TAA"]
    for q in d["passes"]:
        if q["type"] == "Bloom": q["inputs"]["hdr"] = "hdr"
    return d

noaa = without_taa(base)
noaa["pipeline"] = "viewer_noaa"
json.dump(noaa, open(out + "/noaa.json", "w"), indent=1)

fx = without_taa(base)
fx["pipeline"] = "viewer_fxaa"
passes = []
for q in fx["passes"]:
    if q["type"] == "PostGrade":
        passes.append({"name": "fxaa", "type": "FXAA", "inputs": {"src": q["inputs"]["src"]},
                       "outputs": {"dst": "ldr_aa"}, "params": {"preset": "12"}})
        q["inputs"]["src"] = "ldr_aa"
    passes.append(q)
fx["passes"] = passes
json.dump(fx, open(out + "/fxaa.json", "w"), indent=1)

ss = without_taa(base)
ss["pipeline"] = "viewer_ss16"
scaled = {"hdr_ss": "rgba16f", "depth_ss": "depth32f", "gnormal": "rgba16f",
          "gdepth": "depth32f", "ao_raw": "r8", "ao": "r8"}
ss["resources"] = {k: {"format": f, "size": {"scale": 4}} for k, f in scaled.items()}
passes = []
for q in ss["passes"]:
    if q["type"] in ("PBRForward", "Skybox", "GroundShadow"):
        q["outputs"] = {"color": "hdr_ss", "depth": "depth_ss"}
    passes.append(q)
    if q["type"] == "GroundShadow":
        passes.append({"name": "downsample", "type": "Downsample", "inputs": {"src": "hdr_ss"},
                       "outputs": {"dst": "hdr"}, "params": {"factor": 4}})
ss["passes"] = passes
json.dump(ss, open(out + "/ss16.json", "w"), indent=1)
PY

frame_ms() {  # median frame GPU time from a --stats file
    python3 -c "import json,sys; print('%.3f' % json.load(open(sys.argv[1]))['frame_gpu_ms'])" "$1"
}
rmse_of() {  # RMSE of an image against the reference, 8-bit units
    "$facet" compare "$out/reference.png" "$1" --tolerance 255 | sed -n 's/.*RMSE \([0-9.]*\).*/\1/p'
}

"$facet" render "${scene_args[@]}" --pipeline "$out/ss16.json" --size "$size" \
    --out "$out/reference.png" > /dev/null 2>&1
csv=docs/bench/viewer_aa.csv
echo "method,frames,rmse,frame_ms,time_to_point_ms" > "$csv"
point() {  # method frames pipeline
    local method=$1 frames=$2 pipeline=$3 name="$1_$2"
    "$facet" render "${scene_args[@]}" --pipeline "$pipeline" --size "$size" --frames "$frames" \
        --out "$out/$name.png" --stats "$out/$name.json" > /dev/null 2>&1
    local rmse ms total
    rmse=$(rmse_of "$out/$name.png")
    ms=$(frame_ms "$out/$name.json")
    # TAA's point costs every frame it took; a spatial method's costs one frame.
    total=$(python3 -c "import sys; print('%.3f' % (float(sys.argv[1]) * (int(sys.argv[2]) if sys.argv[3] == 'taa' else 1)))" "$ms" "$frames" "$method")
    echo "$method,$frames,$rmse,$ms,$total" >> "$csv"
    printf '%-8s %6s %8s %10s %12s\n' "$method" "$frames" "$rmse" "$ms" "$total"
}
printf '%-8s %6s %8s %10s %12s\n' method frames rmse frame_ms time_ms
for n in 1 2 4 8 16 32; do point taa "$n" pipelines/viewer.json; done
# The spatial methods render 16 frames (the same picture each time) for a steadier median.
point noaa 16 "$out/noaa.json"
point fxaa 16 "$out/fxaa.json"

python3 - "$csv" "$size" "${SCENE:-built-in scene}" > docs/bench/viewer_aa.md <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("# The viewer pipeline's anti-aliasing against its 16x supersampled image\n")
print(f"`scripts/bench-viewer-aa.sh` writes this file and viewer_aa.csv: {sys.argv[3]}, "
      f"{sys.argv[2]}, the default camera standing still. Reference: `pipelines/viewer.json` "
      "without TAA, its prepass, SSAO, forward, skybox and ground shadow rendered at 4x4 the size "
      "and box-downsampled in linear HDR before Bloom, Tonemap and PostGrade (16 samples per "
      "pixel), so the error is the anti-aliasing's alone. RMSE of the 8-bit sRGB output "
      "(`facet compare`, 8-bit units). TAA: the shipped viewer.json (feedback 0.95, clamp on, "
      "before Bloom) after N jittered frames; FXAA 12 between Tonemap and PostGrade (what "
      "viewer.json used before); frame ms is the median frame GPU time (`--stats`), time to "
      "point = N x frame ms for TAA, one frame for the others. llvmpipe timer queries, taken "
      "while other builds ran on the machine: compare them with each other, not with a GPU.\n")
print("| method | frames | RMSE | frame ms | time to point ms |")
print("|---|---|---|---|---|")
names = {"taa": "TAA", "noaa": "no AA", "fxaa": "FXAA 12"}
for r in rows:
    frames = r["frames"] if r["method"] == "taa" else "-"
    print(f"| {names[r['method']]} | {frames} | {r['rmse']} | {r['frame_ms']} | {r['time_to_point_ms']} |")
print("\n![](viewer_aa.png)")
PY
# The chart (error over the time to reach each point): Debian's python3 has matplotlib.
py=python3
[[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
"$py" scripts/plot_aa.py docs/bench/viewer_aa.csv docs/bench/viewer_aa.png \
    "viewer.json anti-aliasing (${SCENE:-built-in scene}, $size)" || echo "no chart (matplotlib missing)"
echo "wrote docs/bench/viewer_aa.csv, docs/bench/viewer_aa.md, docs/bench/viewer_aa.png"
