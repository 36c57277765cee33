#!/usr/bin/env bash
# Screen-space AO against the exact reference (issue 19 item 1): SSAO (GTAO) + AOBlur, as
# pipelines/viewer.json runs them, against ReferenceAO (Embree, 512 cosine-distributed rays a
# pixel, the same ray length) for the same view, per quality setting, like the shadow sweep.
# Sweeps directions x steps at the default radius, and the radius (reference re-traced for each)
# at the default 4 x 6. Error: the AO image's RMSE in 8-bit units (`facet compare` over R, G, B;
# the AO is in R and G = B = 0 in both images, so the AO's own RMSE is sqrt(3) x compare's).
# Cost: median GPU ms of DepthNormal + SSAO + AOBlur (`--stats`, FRAMES frames).
# Writes docs/bench/ao.csv, docs/bench/ao.md and docs/bench/ao.png.
# Usage: scripts/bench-ao.sh [BUILD_DIR]   (SIZE=WxH, default 320x180; FRAMES=N, default 8;
# SCENE=path, default the built-in scene; PLOT_ONLY=1: only ao.md and ao.png from ao.csv)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
size=${SIZE:-320x180}
frames=${FRAMES:-8}
scene_args=()
[[ -n "${SCENE:-}" ]] && scene_args=(--scene "$SCENE")
out=out/bench-ao
mkdir -p "$out" docs/bench
facet="$build/bin/facet"

pipelines() {  # RADIUS DIRECTIONS STEPS: writes $out/ref_R.json and $out/ssao_R_D_S.json
    python3 - "$out" "$1" "$2" "$3" <<'PY'
import json, sys
out, radius, dirs, steps = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
viewer = json.load(open("pipelines/viewer.json"))
by_type = {q["type"]: q for q in viewer["passes"]}
ssao = json.loads(json.dumps(by_type["SSAO"]))
ssao["params"].update({"radius": radius, "directions": dirs, "steps": steps})
desc = {"pipeline": "ssao_only", "description": "viewer.json's AO chain alone",
        "passes": [by_type["DepthNormal"], ssao, by_type["AOBlur"]], "output": "ao"}
json.dump(desc, open(f"{out}/ssao_{radius}_{dirs}_{steps}.json", "w"), indent=1)
ref = {"pipeline": "ao_reference", "description": "ReferenceAO alone",
       "passes": [{"name": "reference_ao", "type": "ReferenceAO", "outputs": {"ao": "ao"},
                   "params": {"radius": radius, "samples": 512}}], "output": "ao"}
json.dump(ref, open(f"{out}/ref_{radius}.json", "w"), indent=1)
PY
}
ms_of() {  # the summed median GPU ms of the AO passes in a --stats file
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print('%.2f' % sum(p['gpu_ms'] for p in d['passes'] if p['type'] in ('DepthNormal','SSAO','AOBlur')))" "$1"
}

csv=docs/bench/ao.csv
point() {  # RADIUS DIRECTIONS STEPS
    local r=$1 d=$2 s=$3 name="ssao_$1_$2_$3"
    pipelines "$r" "$d" "$s"
    if [[ ! -f "$out/ref_$r.png" ]]; then
        "$facet" render "${scene_args[@]}" --pipeline "$out/ref_$r.json" --size "$size" \
            --out "$out/ref_$r.png" > /dev/null 2>&1
    fi
    "$facet" render "${scene_args[@]}" --pipeline "$out/$name.json" --size "$size" \
        --frames "$frames" --out "$out/$name.png" --stats "$out/$name.json.stats" > /dev/null 2>&1
    local rmse ms
    rmse=$("$facet" compare "$out/ref_$r.png" "$out/$name.png" --tolerance 255 |
        sed -n 's/.*RMSE \([0-9.]*\).*/\1/p')
    rmse=$(python3 -c "import math,sys; print('%.3f' % (float(sys.argv[1]) * math.sqrt(3)))" "$rmse")
    ms=$(ms_of "$out/$name.json.stats")
    echo "$r,$d,$s,$rmse,$ms" >> "$csv"
    printf '%6s %4s %4s %8s %8s\n' "$r" "$d" "$s" "$rmse" "$ms"
}
if [[ -z "${PLOT_ONLY:-}" ]]; then
    echo "radius,directions,steps,rmse,ao_ms" > "$csv"
    printf '%6s %4s %4s %8s %8s\n' radius dirs steps rmse ao_ms
    for q in "1 2" "2 4" "4 6" "8 12" "16 16"; do point 0.1 $q; done
    for r in 0.05 0.2; do point "$r" 4 6; done
fi

# Debian's python3 has matplotlib (scripts/install-deps.sh); another python3 first on PATH may not.
py=python3
[[ -x /usr/bin/python3 ]] && py=/usr/bin/python3
"$py" - "$csv" "$size" "${SCENE:-built-in scene}" "$frames" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
size, scene, frames = sys.argv[2], sys.argv[3], sys.argv[4]
with open("docs/bench/ao.md", "w") as f:
    f.write("# Screen-space AO against ray-traced AO\n\n")
    f.write(f"`scripts/bench-ao.sh` writes this file, ao.csv and ao.png: {scene}, {size}, the "
            "default camera. SSAO (GTAO) + AOBlur as `pipelines/viewer.json` configures them "
            "against ReferenceAO (Embree, 512 cosine-distributed rays a pixel, the same ray "
            "length `radius` x the scene's bounding radius). RMSE of the AO image in 8-bit "
            "units; cost: median GPU ms of DepthNormal + SSAO + AOBlur over "
            f"{frames} frames (llvmpipe timer queries on a shared 2-core machine while other "
            "builds ran: compare them with each other).\n\n")
    f.write("| radius | directions x steps | RMSE | AO passes ms |\n|---|---|---|---|\n")
    for r in rows:
        f.write(f"| {r['radius']} | {r['directions']} x {r['steps']} | {r['rmse']} | {r['ao_ms']} |\n")
    f.write("\n![](ao.png)\n")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
fig, ax = plt.subplots(figsize=(6, 4))
sweep = [r for r in rows if r["radius"] == "0.1"]
ax.plot([float(r["ao_ms"]) for r in sweep], [float(r["rmse"]) for r in sweep], "o-",
        label="radius 0.1, directions x steps")
for r in sweep:
    ax.annotate(f"{r['directions']}x{r['steps']}", (float(r["ao_ms"]), float(r["rmse"])),
                textcoords="offset points", xytext=(4, 4), fontsize=8)
for r in rows:
    if r["radius"] != "0.1":
        ax.plot(float(r["ao_ms"]), float(r["rmse"]), "s", label=f"radius {r['radius']}, 4x6")
ax.set_xlabel("DepthNormal + SSAO + AOBlur GPU ms (llvmpipe)")
ax.set_ylabel("RMSE vs ReferenceAO (8-bit units)")
ax.set_title(f"SSAO error against cost ({scene}, {size})")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("docs/bench/ao.png", dpi=100)
PY
echo "wrote docs/bench/ao.csv, docs/bench/ao.md, docs/bench/ao.png"
