#include "passes/forward_variant.h"

#include <algorithm>

#include "passes/forward_layers.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"
#include "passes/scene_bindings.h"
#include "passes/shadow_sets.h"

namespace facet::passes {
namespace {

// The variant with the unread parts set to fixed values (see ForwardVariant::key).
ForwardVariant normalized(ForwardVariant v) {
    if (v.visibility) {
        // One loop over every light with exact visibility.
        v.plain_lights = v.plain_lights || v.map_lights || v.cube_lights;
        v.map_lights = v.cube_lights = false;
    }
    if (!v.map_lights && !v.cube_lights) v.shadows = {ShadowFilter::Hard, 0, 1};
    v.cascades = v.map_lights ? std::clamp(v.cascades, 1, kMaxShadowCascades) : 1;
    if (v.shadows.filter == ShadowFilter::Hard) v.shadows.radius = 0;
    if (v.shadows.filter != ShadowFilter::Poisson) v.shadows.poisson_samples = 1;
    if (!v.sheen || !v.ibl) v.sheen_cube = false;
    return v;
}

const char* filter_name(ShadowFilter f) {
    switch (f) {
    case ShadowFilter::Hard:
        return "hard";
    case ShadowFilter::Pcf:
        return "pcf";
    case ShadowFilter::Poisson:
        return "poisson";
    }
    return "?";
}

}  // namespace

std::string ForwardVariant::key() const {
    const ForwardVariant v = normalized(*this);
    std::string k = v.visibility ? "visibility" : filter_name(v.shadows.filter);
    k += " r" + std::to_string(v.shadows.radius) + " n" + std::to_string(v.shadows.poisson_samples);
    k += " lights";
    if (v.map_lights) k += " map";
    if (v.cascades > 1) k += " c" + std::to_string(v.cascades);
    if (v.cube_lights) k += " cube";
    if (v.plain_lights) k += " plain";
    if (v.ibl) k += " ibl";
    if (v.ao) k += " ao";
    if (v.specular_ext) k += " specular";
    if (v.clearcoat) k += " clearcoat";
    if (v.sheen) k += " sheen";
    if (v.sheen_cube) k += " sheencube";
    if (v.transmission) k += " transmission";
    if (v.iridescence) k += " iridescence";
    if (v.anisotropy) k += " anisotropy";
    return k;
}

ForwardVariant forward_variant(const LightBlock& lights, const ShadowSettings& shadows, bool ibl,
                               bool visibility) {
    ForwardVariant v;
    v.ibl = ibl;
    v.visibility = visibility;
    v.map_lights = lights.map_lights() > 0;
    v.cube_lights = lights.cube_lights() > 0;
    v.plain_lights = lights.plain_lights() > 0;
    v.cascades = lights.max_cascades();
    v.shadows = shadows;
    return normalized(v);
}

ForwardVariant likely_variant(const graph::PrepareContext& ctx) {
    ForwardVariant v;
    if (!ctx.scene) return v;
    auto bound = [&](const char* slot) {
        const graph::SlotBinding* b = ctx.pass.input(slot);
        return b && !b->resources.empty();
    };
    const bool maps = bound("shadow_maps"), cubes = bound("shadow_cubes");
    for (const Light& l : ctx.scene->lights) {
        const bool point = l.type == LightType::Point;
        if (l.casts_shadow && point && cubes)
            v.cube_lights = true;
        else if (l.casts_shadow && !point && maps) {
            v.map_lights = true;
            v.cascades = std::max(v.cascades, cascade_count(l));
        } else
            v.plain_lights = true;
    }
    return v;
}

gl::ProgramDesc forward_program_desc(const ForwardVariant& variant) {
    const ForwardVariant v = normalized(variant);
    gl::ProgramDesc d{
        "PBRForward/forward[" + v.key() + "]",
        {{GL_VERTEX_SHADER, "common/scene.vert"}, {GL_FRAGMENT_SHADER, "pbr_forward/forward.frag"}},
        {}};
    if (v.visibility) d.defines.push_back("USE_VISIBILITY");
    if (v.ibl) d.defines.push_back("FACET_IBL");
    if (v.ao) d.defines.push_back("FACET_AO");
    if (v.specular_ext) d.defines.push_back("FACET_SPECULAR_EXT");
    if (v.clearcoat) d.defines.push_back("FACET_CLEARCOAT");
    if (v.sheen) d.defines.push_back("FACET_SHEEN");
    if (v.sheen_cube) d.defines.push_back("FACET_SHEEN_CUBE");
    if (v.transmission) d.defines.push_back("FACET_TRANSMISSION");
    if (v.iridescence) d.defines.push_back("FACET_IRIDESCENCE");
    if (v.anisotropy) d.defines.push_back("FACET_ANISOTROPY");
    add_shadow_defines(v, d);
    return d;
}

const ProgramInterface& forward_interface() {
    static const ProgramInterface iface = [] {
        ProgramInterface i = material_interface();
        i += light_interface();
        i.samplers.insert(i.samplers.end(), {
                                                {"u_ibl_irradiance", kIblIrradianceUnit},
                                                {"u_ibl_prefiltered", kIblPrefilteredUnit},
                                                {"u_ibl_brdf_lut", kIblBrdfLutUnit},
                                                {"u_sheen_lut", kSheenLutUnit},
                                                {"u_scene_color", kSceneColorUnit},
                                                {"u_sheen_prefiltered", kSheenCubeUnit},
                                                {"u_visibility", kVisibilityUnit},
                                                {"u_ao", kAoUnit},
                                            });
        return i;
    }();
    return iface;
}

void add_shadow_defines(const ForwardVariant& variant, gl::ProgramDesc& d) {
    const ForwardVariant v = normalized(variant);
    if (v.map_lights) d.defines.push_back("FACET_MAP_LIGHTS");
    if (v.cascades > 1) d.defines.push_back("FACET_SHADOW_CASCADES " + std::to_string(v.cascades));
    if (v.cube_lights) d.defines.push_back("FACET_CUBE_LIGHTS");
    if (v.plain_lights) d.defines.push_back("FACET_PLAIN_LIGHTS");
    d.defines.push_back("FACET_SHADOW_FILTER " + std::to_string(int(v.shadows.filter)));
    d.defines.push_back("FACET_SHADOW_RADIUS " + std::to_string(v.shadows.radius));
    d.defines.push_back("FACET_SHADOW_SAMPLES " + std::to_string(v.shadows.poisson_samples));
}

const BoundProgram& ProgramCache::get(const gl::ProgramDesc& desc, const std::string& where,
                                      std::vector<std::filesystem::path>& watched,
                                      const ProgramInterface& iface) {
    std::string key = desc.label;
    for (const auto& stage : desc.stages)
        key.append("\n").append(stage.path.string());
    for (const auto& d : desc.defines)
        key.append("\n").append(d);
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    BoundProgram p = build_bound_program(where, desc, iface, watched);
    return programs_.emplace(std::move(key), std::move(p)).first->second;
}

}  // namespace facet::passes
