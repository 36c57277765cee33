// The viewer's panel edits every declared param of every pass in pipelines/viewer.json (SSAO,
// AOBlur, Bloom, TAA, PostGrade, GroundShadow and the rest) through the same edit path it uses
// (app/desc_edit.h: param_value → set_param → Host::recompile): each edited value reaches the
// compiled pass the next frame renders with, and the frame renders without a GL error. Strings
// (file names) are the exception: the panel edits them as text, and a made-up path would only
// test the error for a missing file.
#include <algorithm>

#include <doctest/doctest.h>

#include "app/desc_edit.h"
#include "app/host.h"
#include "passes/registry.h"
#include "tests/app/app_test_support.h"

using namespace facet;

namespace {

// A value different from `cur` within the declaration's range.
graph::ParamValue edited(const graph::ParamDecl& d, const graph::ParamValue& cur) {
    const auto clamp = [&](double v) {
        if (d.min) v = std::max(v, *d.min);
        if (d.max) v = std::min(v, *d.max);
        return v;
    };
    switch (d.type) {
    case graph::ParamType::Bool:
        return !std::get<bool>(cur);
    case graph::ParamType::Int: {
        const int i = std::get<int>(cur);
        return int(clamp(i + 1)) != i ? int(clamp(i + 1)) : int(clamp(i - 1));
    }
    case graph::ParamType::Float: {
        const float f = std::get<float>(cur);
        const float up = float(clamp(f * 1.1 + 0.01));
        return up != f ? up : float(clamp(f * 0.9 - 0.01));
    }
    case graph::ParamType::Enum: {
        const auto& c = d.choices;
        const auto it = std::find(c.begin(), c.end(), std::get<std::string>(cur));
        const auto next = it == c.end() || it + 1 == c.end() ? c.begin() : it + 1;
        return *next;
    }
    case graph::ParamType::Vec3:
    case graph::ParamType::Color: {
        const glm::vec3 v = std::get<glm::vec3>(cur);
        glm::vec3 out;
        for (int k = 0; k < 3; ++k)
            out[k] = float(clamp(v[k] * 0.5 + 0.1));
        return out;
    }
    case graph::ParamType::String:
        break;
    }
    return cur;
}

}  // namespace

TEST_CASE("panel: every param of viewer.json's passes is edited live into the plan") {
    test::GlErrorGuard guard;
    app::HostConfig config;
    config.pipeline.path = (test::source_root() / "pipelines" / "viewer.json").string();
    config.screen = {48, 32};
    app::Host host(config);
    host.start_gpu();
    host.render_frame();

    const auto& registry = passes::builtin_registry();
    auto& desc = host.desc();
    struct Edit {
        std::string pass, param;
        graph::ParamValue value;
    };
    std::vector<Edit> edits;
    for (std::size_t i = 0; i < desc.passes.size(); ++i) {
        const graph::PassType* type = registry.find(desc.passes[i].type);
        REQUIRE(type);
        for (const graph::ParamDecl& d : type->params) {
            if (d.type == graph::ParamType::String) continue;
            const graph::ParamValue cur = app::param_value(desc.passes[i], d);
            const graph::ParamValue v = edited(d, cur);
            CAPTURE(desc.passes[i].name);
            CAPTURE(d.name);
            REQUIRE(v != cur);
            app::set_param(desc, i, d, v);
            edits.push_back({desc.passes[i].name, d.name, v});
        }
    }
    MESSAGE(edits.size() << " params edited");
    CHECK(edits.size() > 80);
    // The sketchfab-look passes are all among them.
    for (const char* type : {"SSAO", "AOBlur", "Bloom", "TAA", "PostGrade", "GroundShadow"})
        CHECK(app::find_pass_of_type(desc, type) >= 0);

    const bool compiled = host.recompile();
    for (const auto& e : host.errors())
        MESSAGE(e.message);
    REQUIRE(compiled);
    CHECK(host.errors().empty());
    const auto& plan = host.plan();
    for (const Edit& e : edits) {
        CAPTURE(e.pass);
        CAPTURE(e.param);
        // A repeated pass compiles into instances "name[k]"; the first one stands for all.
        int k = plan.find_pass(e.pass);
        if (k < 0) k = plan.find_pass(e.pass + "[0]");
        if (k < 0) continue;  // culled (e.g. no point light for point_shadow)
        CHECK(plan.passes[std::size_t(k)].params.get(e.param) == e.value);
    }
    host.render_frame();
    const Image img = host.output_image();
    CHECK(img.width == 48);
    CHECK(img.height == 32);
}
