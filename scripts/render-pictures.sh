#!/usr/bin/env bash
# Renders the README's pictures into docs/images/ with `facet render` (default pipeline). The
# views are pinned (--orbit YAW,PITCH,DIST: DIST in bounding-sphere radii) and the models' own
# lighting is the two lights only (--env none), as when the pictures were made; the defaults a
# model gets without options are shown by the defaults_* pictures at the end.
# Needs ../shared/assets (or ASSETS=DIR) for the downloaded models.
set -euo pipefail
cd "$(dirname "$0")/.."
facet=${FACET:-build/bin/facet}
assets=${ASSETS:-../shared/assets}
out=docs/images
mkdir -p "$out"
size=640x360
"$facet" render --size $size --out $out/default.png
"$facet" render --size $size --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10,2.6 --env none --out $out/helmet.png
"$facet" render --size $size --scene "$assets/helmet_obj/helmet.obj" --orbit 30,10,2.6 --env none --out $out/helmet_obj.png
"$facet" render --size $size --scene "$assets/sketchfab_sci_fi_case/sci_fi_case.glb" --orbit 35,20,2.6 --env none --out $out/scifi.png
"$facet" render --size $size --scene "$assets/sketchfab_cat/scene.gltf" --orbit 30,10,2.6 --env none --out $out/cat.png

# Image-based lighting (README "Image-based lighting"): each view twice with the same two
# shadow-casting lights: *_noibl.png with the default pipeline (constant ambient), *_ibl.png lit
# by an HDR environment (pipelines/forward_ibl.json through --env; --env sky is the procedural
# sky, no file). The precompute is cached: a second run of this script skips it.
hdri="$assets/hdri"
ibl_pair() {  # NAME ENV ARGS...
  local name=$1 env=$2
  shift 2
  "$facet" render --size $size "$@" --env none --out $out/${name}_noibl.png
  "$facet" render --size $size "$@" --env "$env" --out $out/${name}_ibl.png
}
ibl_pair default sky
ibl_pair helmet "$hdri/royal_esplanade_1k.hdr" --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10,2.6
ibl_pair scifi "$hdri/pedestrian_overpass_1k.hdr" --scene "$assets/sketchfab_sci_fi_case/sci_fi_case.glb" --orbit 35,20,2.6
ibl_pair cat "$hdri/venice_sunset_1k.hdr" --scene "$assets/sketchfab_cat/scene.gltf" --orbit 30,10,2.6

# Post effects (README "Post effects"): the same views through pipelines/viewer.json (SSAO on the
# ambient term, the ground shadow, TAA over 16 frames, bloom, PostGrade), next to the *_ibl.png
# above (forward_ibl.json).
viewer() {  # NAME ENV ARGS...
  local name=$1 env=$2
  shift 2
  "$facet" render --size $size "$@" --env "$env" --pipeline pipelines/viewer.json --out $out/${name}_viewer.png
}
viewer default sky
viewer helmet "$hdri/royal_esplanade_1k.hdr" --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10,2.6
viewer scifi "$hdri/pedestrian_overpass_1k.hdr" --scene "$assets/sketchfab_sci_fi_case/sci_fi_case.glb" --orbit 35,20,2.6
viewer cat "$hdri/venice_sunset_1k.hdr" --scene "$assets/sketchfab_cat/scene.gltf" --orbit 30,10,2.6
# Ground shadow (README "Ground shadow"): the two Sketchfab views without it.
viewer cat_noground "$hdri/venice_sunset_1k.hdr" --scene "$assets/sketchfab_cat/scene.gltf" --orbit 30,10,2.6 --disable ground
viewer scifi_noground "$hdri/pedestrian_overpass_1k.hdr" --scene "$assets/sketchfab_sci_fi_case/sci_fi_case.glb" --orbit 35,20,2.6 --disable ground
# Bloom (README "Post effects"): the helmet's viewer view with bloom off and strong; the default
# (threshold 1, intensity 0.05) is helmet_viewer.png above.
"$facet" render --size $size --env "$hdri/royal_esplanade_1k.hdr" --pipeline pipelines/viewer.json \
  --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10,2.6 \
  --set bloom.intensity=0 --out $out/helmet_viewer_nobloom.png
"$facet" render --size $size --env "$hdri/royal_esplanade_1k.hdr" --pipeline pipelines/viewer.json \
  --scene "$assets/damaged_helmet/glTF-Binary/DamagedHelmet.glb" --orbit 30,10,2.6 \
  --set bloom.intensity=0.3 --set bloom.threshold=0.8 --out $out/helmet_viewer_bloom.png

# Defaults (README "Defaults for models that bring nothing"): a model without camera or lights,
# before (the old default, reproduced: an orbit from the front, 10 degrees up, the bounding
# sphere filling 1/1.1 of the height = 1.1/sin(22.5 degrees) = 2.8745 radii; the two lights and
# the constant ambient) and after (no options: the framing view and the neutral environment).
defaults_pair() {  # NAME MODEL
  "$facet" render --size 480x270 --scene "$2" --orbit 0,10,2.8745 --env none --out $out/defaults_${1}_before.png
  "$facet" render --size 480x270 --scene "$2" --out $out/defaults_${1}_after.png
}
defaults_pair cat "$assets/sketchfab_cat/scene.gltf"
defaults_pair scifi "$assets/sketchfab_sci_fi_case/sci_fi_case.glb"
defaults_pair helmet_obj "$assets/helmet_obj/helmet.obj"

# Transmission (README feature list): each model with KHR_materials_transmission / _volume shaded
# (*_transmission.png) and without (*_opaque.png: the opaque scene-colour passes of forward_ibl.json, the default here, disabled, so
# PBRForward's scene_color input takes its fallback and the surfaces shade as opaque). The file's
# camera and the default lights and neutral environment.
transmission_pair() {  # NAME MODEL
  "$facet" render --size 480x270 --scene "$2" --camera 0 --disable opaque --disable opaque_sky --disable scene_mips --out $out/${1}_opaque.png
  "$facet" render --size 480x270 --scene "$2" --camera 0 --out $out/${1}_transmission.png
}
transmission_pair transmission_test "$assets/gltf_khronos_more/TransmissionTest/TransmissionTest.gltf"
transmission_pair attenuation_test "$assets/gltf_khronos_more/AttenuationTest/AttenuationTest.gltf"

# Sheen's environment (README feature list): KHR_materials_sheen lit by an HDR with the GGX
# prefiltered cube at the sheen roughness standing in (*_sheen_ggx.png: SheenPrefilter disabled,
# PBRForward's sheen_prefiltered input takes its fallback) and with SheenPrefilter's Charlie cube
# (*_sheen_charlie.png). The file's camera and lights.
sheen_pair() {  # NAME MODEL
  local env="$assets/hdri/royal_esplanade_1k.hdr"
  "$facet" render --size 480x270 --scene "$2" --camera 0 --env "$env" --disable sheen_prefilter --out $out/${1}_sheen_ggx.png
  "$facet" render --size 480x270 --scene "$2" --camera 0 --env "$env" --out $out/${1}_sheen_charlie.png
}
sheen_pair glam_velvet_sofa "$assets/gltf_khronos_more/GlamVelvetSofa/GlamVelvetSofa.gltf"
