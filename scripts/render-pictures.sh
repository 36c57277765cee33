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
