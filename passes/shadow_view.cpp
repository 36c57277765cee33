#include "passes/shadow_view.h"

#include <algorithm>

#include "core/log.h"
#include "passes/light_block.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

void add_records(const std::vector<graph::BufferView>& views,
                 const std::vector<graph::TextureView>& maps, bool cube, std::uint64_t frame,
                 std::vector<ShadowView>& out) {
    for (std::size_t k = 0; k < views.size() && k < maps.size(); ++k) {
        const ShadowViewRecord* r = views[k].as<ShadowViewRecord>();
        if (!r || r->valid != 1 || r->frame != frame || r->light < 0 ||
            std::size_t(r->light) >= out.size() || maps[k].desc.cube != cube)
            continue;
        ShadowView& sv = out[std::size_t(r->light)];
        const int cascades = std::clamp(r->cascades, 1, 16);
        if (r->cascade == 0) {
            std::vector<ShadowView::Cascade> kept = std::move(sv.cascades);
            sv = ShadowView{};
            sv.cascades = std::move(kept);
            sv.valid = true;
            sv.light_view_proj = r->light_view_proj;
            sv.light_dir = glm::vec3(r->light_dir);
            sv.texel_world = r->texel_world;
            sv.depth_range = r->depth_range;
            sv.perspective = r->perspective != 0;
            sv.near = r->near;
            sv.bias_constant = r->bias_constant;
            sv.bias_slope = r->bias_slope;
            sv.bias_normal = r->bias_normal;
            sv.map = maps[k];
        }
        if (cascades > 1 && r->cascade >= 0 && r->cascade < cascades) {
            sv.cascades.resize(std::size_t(cascades));
            ShadowView::Cascade& c = sv.cascades[std::size_t(r->cascade)];
            c.light_view_proj = r->light_view_proj;
            c.texel_world = r->texel_world;
            c.split_far = r->split_far;
            c.map = maps[k];
        }
    }
}

}  // namespace

ShadowInputs ShadowInputs::of(const graph::PassContext& ctx) {
    ShadowInputs in;
    in.maps = ctx.input_array("shadow_maps");
    in.cubes = ctx.input_array("shadow_cubes");
    in.map_views = ctx.input_buffers("shadow_views");
    in.cube_views = ctx.input_buffers("shadow_cube_views");
    return in;
}

void gather_shadow_views(const ShadowInputs& in, std::size_t lights, std::uint64_t frame,
                         std::vector<ShadowView>& out) {
    out.resize(lights);
    for (ShadowView& sv : out) {
        sv.valid = false;
        sv.map = {};
        sv.cascades.clear();
    }
    add_records(in.map_views, in.maps, false, frame, out);
    add_records(in.cube_views, in.cubes, true, frame, out);
    // A light whose first map is missing has no shadow, whatever its later cascades left.
    for (ShadowView& sv : out)
        if (!sv.valid) sv.cascades.clear();
}

graph::SlotDecl shadow_view_output() {
    graph::SlotDecl s;
    s.name = "view";
    s.dir = graph::SlotDir::Output;
    s.kind = graph::SlotKind::Buffer;
    s.access = graph::SlotAccess::Written;
    s.init = graph::OutputInit::Overwrite;
    s.default_desc = [](const graph::ParamSet&) {
        return graph::buffer_desc(sizeof(ShadowViewRecord));
    };
    s.help = "what a receiver needs to use the map (light view-projection, depth range, texel "
             "size, biases; a buffer of " +
             std::to_string(sizeof(ShadowViewRecord)) +
             " bytes): bind `shadow_view[]` next to "
             "the map array";
    return s;
}

std::vector<graph::ParamDecl> shadow_filter_params() {
    return {param_enum("shadow_filter", "pcf", {"hard", "pcf", "poisson"},
                       "as PBRForward's shadow_filter"),
            param_int("pcf_radius", 1, 0, 8, "as PBRForward's pcf_radius"),
            param_int("poisson_samples", 16, 1, 64, "as PBRForward's poisson_samples")};
}

ShadowSettings filtered_shadow_settings(const graph::PassType& type,
                                        const graph::ParamSet& params) {
    ShadowSettings shadows;
    shadows.filter = ShadowFilter(enum_index(type, params, "shadow_filter"));
    shadows.radius = params.get_int("pcf_radius");
    shadows.poisson_samples = params.get_int("poisson_samples");
    return shadows;
}

std::vector<graph::SlotDecl> shadow_receiver_inputs(std::string maps_help, std::string cubes_help) {
    std::vector<graph::SlotDecl> v;
    for (auto [name, help] : {std::pair{"shadow_maps", std::move(maps_help)},
                              std::pair{"shadow_cubes", std::move(cubes_help)}}) {
        graph::SlotDecl s = sampled_input(name, graph::SlotKind::Depth, graph::SampleReq::Single,
                                          false, "no shadow", std::move(help));
        s.array = true;
        v.push_back(std::move(s));
    }
    for (graph::SlotDecl& s : shadow_view_inputs())  // the records that go with the maps
        v.push_back(std::move(s));
    return v;
}

std::vector<graph::SlotDecl> shadow_view_inputs() {
    std::vector<graph::SlotDecl> v;
    for (const auto& [name, help] :
         {std::pair<const char*, const char*>{"shadow_views",
                                              "the ShadowDepth records (`shadow_view[]`), one per "
                                              "element of shadow_maps"},
          {"shadow_cube_views", "the PointShadowDepth records (`shadow_cube_view[]`), one per "
                                "element of shadow_cubes"}}) {
        graph::SlotDecl s;
        s.name = name;
        s.dir = graph::SlotDir::Input;
        s.kind = graph::SlotKind::Buffer;
        s.required = false;
        s.array = true;
        s.fallback = "no shadow";
        s.help = help;
        v.push_back(std::move(s));
    }
    return v;
}

void warn_unpaired_shadow_inputs(const graph::CompiledPass& pass) {
    const auto bound = [&](std::string_view slot) {
        const graph::SlotBinding* b = pass.input(slot);
        return b && !b->resources.empty();
    };
    for (const auto& [maps, views] :
         {std::pair<const char*, const char*>{"shadow_maps", "shadow_views"},
          {"shadow_cubes", "shadow_cube_views"}})
        if (bound(maps) != bound(views))
            log::warn("pass {}: '{}' is bound without '{}': its lights get no shadow",
                      pass_label(pass), bound(maps) ? maps : views, bound(maps) ? views : maps);
}

}  // namespace facet::passes
