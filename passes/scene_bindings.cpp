#include "passes/scene_bindings.h"

#include "core/scene/gpu_scene.h"
#include "passes/ibl_common.h"
#include "passes/light_block.h"

namespace facet::passes {

ProgramInterface material_interface() {
    ProgramInterface m;
    m.uniform_blocks = {{"FacetMaterial", kMaterialUboBinding}};
    m.samplers = {
        {"u_base_color_map", kUnitBaseColor}, {"u_metallic_roughness_map", kUnitMetallicRoughness},
        {"u_metallic_map", kUnitMetallic},    {"u_roughness_map", kUnitRoughness},
        {"u_normal_map", kUnitNormal},        {"u_occlusion_map", kUnitOcclusion},
        {"u_emissive_map", kUnitEmissive},
    };
    // GpuScene's layer slots, in their order (bind_material binds slot i to kFirstLayerUnit + i).
    static constexpr const char* kLayerMaps[kLayerUnitCount] = {
        "u_layer_specular_map",
        "u_layer_specular_color_map",
        "u_layer_clearcoat_map",
        "u_layer_clearcoat_roughness_map",
        "u_layer_clearcoat_normal_map",
        "u_layer_sheen_color_map",
        "u_layer_sheen_roughness_map",
        "u_layer_transmission_map",
        "u_layer_thickness_map",
        "u_layer_iridescence_map",
        "u_layer_iridescence_thickness_map",
        "u_layer_anisotropy_map",
    };
    for (GLuint i = 0; i < kLayerUnitCount; ++i)
        m.samplers.push_back({kLayerMaps[i], kFirstLayerUnit + i});
    return m;
}

ProgramInterface light_interface() {
    ProgramInterface l;
    l.uniform_blocks = {{"LightBlock", kLightBlockBinding}};
    l.storage_blocks = {{"LightBuffer", kLightBufferBinding}};
    l.samplers = {{"u_shadow_maps", kShadowMapUnit}, {"u_shadow_cubes", kShadowCubeUnit}};
    return l;
}

ProgramInterface ibl_interface() {
    ProgramInterface i;
    i.samplers = {
        {"u_ibl_irradiance", kIblIrradianceUnit},
        {"u_ibl_prefiltered", kIblPrefilteredUnit},
        {"u_ibl_brdf_lut", kIblBrdfLutUnit},
        {"u_ibl_environment", kIblEnvironmentUnit},
    };
    return i;
}

}  // namespace facet::passes
