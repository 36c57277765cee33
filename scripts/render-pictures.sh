#!/usr/bin/env bash
# Renders the README's pictures into docs/images/ with `facet render` (default pipeline).
# Needs ../shared/assets (or ASSETS=DIR) for the downloaded models.
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
assets=${ASSETS:-../shared/assets}
out=docs/images
mkdir -p "$out"
size=640x360
"$facet" render --size $size --out $out/default.png
"$facet" render --size $size --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10 --out $out/helmet.png
"$facet" render --size $size --scene "$assets/helmet_obj/helmet.obj" --orbit 30,10 --out $out/helmet_obj.png
"$facet" render --size $size --scene "$assets/sketchfab_sci_fi_case/sci_fi_case.glb" --orbit 35,20 --out $out/scifi.png
"$facet" render --size $size --scene "$assets/sketchfab_cat/scene.gltf" --orbit 30,10 --out $out/cat.png

# Image-based lighting (README "Image-based lighting"): each view twice with the same two
# shadow-casting lights: *_noibl.png with the default pipeline (constant ambient), *_ibl.png lit
# by an HDR environment (pipelines/forward_ibl.json through --env; --env sky is the procedural
# sky, no file). The precompute is cached: a second run of this script skips it.
hdri="$assets/hdri"
ibl_pair() {  # NAME ENV ARGS...
  local name=$1 env=$2
  shift 2
  "$facet" render --size $size "$@" --out $out/${name}_noibl.png
  "$facet" render --size $size "$@" --env "$env" --out $out/${name}_ibl.png
}
ibl_pair default sky
ibl_pair helmet "$hdri/royal_esplanade_1k.hdr" --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10
ibl_pair scifi "$hdri/pedestrian_overpass_1k.hdr" --scene "$assets/sketchfab_sci_fi_case/sci_fi_case.glb" --orbit 35,20
ibl_pair cat "$hdri/venice_sunset_1k.hdr" --scene "$assets/sketchfab_cat/scene.gltf" --orbit 30,10
