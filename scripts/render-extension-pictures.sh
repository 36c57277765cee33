#!/usr/bin/env bash
# Renders the README's with / without pictures of the layered glTF material extensions into
# docs/images/ext_<extension>_{with,without}.png: each Khronos sample model once as the file is
# and once with `facet render --ignore-extension KHR_materials_<extension>` (the extension's
# defaults on every material; Facet warns that it is turned off). 320x240, the model's framing
# camera (the file's first camera where it has one), the default lights (the file's where it has
# them) and royal_esplanade_1k.hdr through pipelines/forward_ibl.json.
# Needs ../shared/assets (or ASSETS=DIR). The IBL precompute is cached: a second run skips it.
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
assets=${ASSETS:-../shared/assets}
models="$assets/gltf_khronos_more"
env="$assets/hdri/royal_esplanade_1k.hdr"
out=docs/images
mkdir -p "$out"

pair() {  # EXTENSION MODEL [ARGS...]: ext_EXTENSION_with.png and ext_EXTENSION_without.png
  local ext=$1 model=$2
  shift 2
  local file="$models/$model/$model.gltf"
  "$facet" render --size 320x240 --scene "$file" --env "$env" "$@" --out "$out/ext_${ext}_with.png"
  "$facet" render --size 320x240 --scene "$file" --env "$env" "$@" \
    --ignore-extension "KHR_materials_$ext" --out "$out/ext_${ext}_without.png"
}

pair clearcoat ClearCoatTest
pair sheen SheenChair --orbit 30,15
pair specular SpecularTest
pair ior TransmissionRoughnessTest
pair transmission TransmissionTest --camera 0
pair volume AttenuationTest
pair iridescence IridescenceLamp --orbit 20,15
pair anisotropy AnisotropyRotationTest
