#include "passes/forward_variant.h"

#include <algorithm>

#include "passes/pass_common.h"

namespace facet::passes {
namespace {

// The variant with the unread parts set to fixed values (see ForwardVariant::key).
ForwardVariant normalized(ForwardVariant v) {
    v.light_count = std::clamp(v.light_count, 0, kMaxLights);
    v.shadow_mask &= (1u << v.light_count) - 1u;
    if (v.visibility) v.shadow_mask = 0;
    if (v.shadow_mask == 0) v.shadows = {ShadowFilter::Hard, 0, 1};
    if (v.shadows.filter == ShadowFilter::Hard) v.shadows.radius = 0;
    if (v.shadows.filter != ShadowFilter::Poisson) v.shadows.poisson_samples = 1;
    return v;
}

const char* filter_name(ShadowFilter f) {
    switch (f) {
    case ShadowFilter::Hard: return "hard";
    case ShadowFilter::Pcf: return "pcf";
    case ShadowFilter::Poisson: return "poisson";
    }
    return "?";
}

}  // namespace

std::string ForwardVariant::key() const {
    const ForwardVariant v = normalized(*this);
    std::string k = v.visibility ? "visibility" : filter_name(v.shadows.filter);
    k += " r" + std::to_string(v.shadows.radius) + " n" + std::to_string(v.shadows.poisson_samples);
    k += " lights " + std::to_string(v.light_count) + " mask " + std::to_string(v.shadow_mask);
    if (v.ibl) k += " ibl";
    return k;
}

ForwardVariant forward_variant(const LightBlockStd140& lights, bool ibl, bool visibility) {
    ForwardVariant v;
    v.ibl = ibl;
    v.visibility = visibility;
    v.light_count = std::clamp(lights.config.x, 0, kMaxLights);
    v.shadows = {ShadowFilter(std::clamp(lights.config.y, 0, 2)), lights.config.z, lights.config.w};
    for (int i = 0; i < v.light_count; ++i)
        if (lights.lights[i].radiance.a >= 0.5f) v.shadow_mask |= 1u << i;
    return normalized(v);
}

ForwardVariant likely_variant(const graph::PrepareContext& ctx) {
    ForwardVariant v;
    v.light_count = ctx.scene ? int(std::min<std::size_t>(ctx.scene->lights.size(), kMaxLights)) : 0;
    const graph::SlotBinding* maps = ctx.pass.input("shadow_maps");
    const int map_count = maps ? int(maps->resources.size()) : 0;
    for (int i = 0; i < std::min(v.light_count, map_count); ++i) v.shadow_mask |= 1u << i;
    return v;
}

gl::ProgramDesc forward_program_desc(const ForwardVariant& variant) {
    const ForwardVariant v = normalized(variant);
    gl::ProgramDesc d{"PBRForward/forward[" + v.key() + "]",
                      {{GL_VERTEX_SHADER, "common/scene.vert"},
                       {GL_FRAGMENT_SHADER, "pbr_forward/forward.frag"}},
                      {}};
    if (v.visibility) d.defines.push_back("USE_VISIBILITY");
    if (v.ibl) d.defines.push_back("FACET_IBL");
    add_shadow_defines(v, d);
    return d;
}

void add_shadow_defines(const ForwardVariant& variant, gl::ProgramDesc& d) {
    const ForwardVariant v = normalized(variant);
    d.defines.push_back("FACET_LIGHT_COUNT " + std::to_string(v.light_count));
    d.defines.push_back("FACET_SHADOW_MASK " + std::to_string(v.shadow_mask));
    d.defines.push_back("FACET_SHADOW_FILTER " + std::to_string(int(v.shadows.filter)));
    d.defines.push_back("FACET_SHADOW_RADIUS " + std::to_string(v.shadows.radius));
    d.defines.push_back("FACET_SHADOW_SAMPLES " + std::to_string(v.shadows.poisson_samples));
}

const gl::Program& ProgramCache::get(const gl::ProgramDesc& desc, const std::string& where,
                                     std::vector<std::filesystem::path>& watched) {
    std::string key = desc.label;
    for (const auto& stage : desc.stages) key.append("\n").append(stage.path.string());
    for (const auto& d : desc.defines) key.append("\n").append(d);
    if (auto it = programs_.find(key); it != programs_.end()) return it->second;
    gl::Program p = build_named_program(where, desc, watched);
    return programs_.emplace(std::move(key), std::move(p)).first->second;
}

}  // namespace facet::passes
