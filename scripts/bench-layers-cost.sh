#!/usr/bin/env bash
# What the layered glTF materials (issue 18) cost a scene without any: DamagedHelmet (no layered
# material) rendered by one facet binary with three shader trees (FACET_ROOT copies):
#   current  the tree as it is (the helmet's draws get the plain program: no FACET_* lobe defined)
#   none     shaders/common/layers.glsl cut down to its plain branch (the SHADE_* macros straight to
#            brdf.glsl / ibl_sample.glsl): the program a Facet without layered materials compiles
#   forced   every draw compiled with FACET_CLEARCOAT and FACET_SHEEN (the lobes evaluated with
#            zero weight): the control, what the helmet would pay if the lobes were not per-draw
#            variants; it shows the measurement can see a layer's cost
# ROUNDS interleaved rounds (default 5) of `facet render --frames FRAMES --stats` (default 60) at
# 1280x720 with royal_esplanade_1k.hdr (pipelines/forward_ibl.json); per round the median of the
# frames' PBRForward GPU time (llvmpipe: CPU work) and of the whole frame (the executor's medians). Writes
# docs/bench/layers_cost.csv (one row per round and tree) and prints median [min-max] per tree.
set -euo pipefail
cd "$(dirname "$0")/.."
facet=$(realpath "${FACET:-build/bin/facet}")
assets=${ASSETS:-../shared/assets}
rounds=${ROUNDS:-5}
frames=${FRAMES:-60}
out=${OUT:-docs/bench/layers_cost.csv}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for tree in current none forced; do
  mkdir -p "$tmp/$tree"
  cp -r shaders pipelines "$tmp/$tree/"
done
/usr/bin/python3 - "$tmp" <<'PY'
import re, sys
tmp = sys.argv[1]
p = f"{tmp}/none/shaders/common/layers.glsl"
s = open(p).read()
plain = s[s.index("#else\n#define SHADE_LIGHT"):]
plain = plain[len("#else\n"):plain.index("#endif")]
open(p, "w").write("#ifndef FACET_LAYERS_GLSL\n#define FACET_LAYERS_GLSL\n" + plain + "#endif\n")
p = f"{tmp}/forced/shaders/common/layers.glsl"
s = open(p).read()
open(p, "w").write(s.replace("#define FACET_LAYERS_GLSL\n",
                             "#define FACET_LAYERS_GLSL\n#define FACET_CLEARCOAT\n#define FACET_SHEEN\n", 1))
PY

scene="$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb"
env="$assets/hdri/royal_esplanade_1k.hdr"
echo "round,tree,frames,pbr_forward_gpu_ms,frame_gpu_ms" > "$out"
for ((r = 1; r <= rounds; r++)); do
  for tree in current none forced; do
    FACET_ROOT="$tmp/$tree" FACET_LOG=warn "$facet" render --scene "$scene" --env "$env" \
      --size 1280x720 --frames "$frames" --out "$tmp/$tree.png" --stats "$tmp/$tree.json" >/dev/null
    /usr/bin/python3 - "$tmp/$tree.json" "$r" "$tree" "$frames" >> "$out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
passes = j["passes"]
fwd = [p for p in passes if p.get("type") == "PBRForward"]
pbr = sum(p["gpu_ms"] for p in fwd)
total = j["frame_gpu_ms"]
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{pbr:.3f},{total:.3f}")
PY
  done
done
/usr/bin/python3 - "$out" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for tree in ("current", "none", "forced"):
    for key in ("pbr_forward_gpu_ms", "frame_gpu_ms"):
        v = [float(r[key]) for r in rows if r["tree"] == tree]
        print(f"{tree:8s} {key}: median {statistics.median(v):.2f} ms [{min(v):.2f}-{max(v):.2f}] over {len(v)} rounds")
PY
