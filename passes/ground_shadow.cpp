// GroundShadow: a shadow catcher under the model, as the model viewers' "ground shadow". A
// square ground plane just under the scene's bounds (sized from them) that shows nothing but the
// share of the punctual lights' irradiance the shadow maps take from it, as a darkening of what
// is already behind it (the skybox or the background colour). Drawn onto the forward pass's
// colour and depth after Skybox: depth-tested against the scene (the model in front hides it),
// writing its depth (TAA reprojects the ground as ground), culled from below. A lit ground pixel
// blends alpha 0 and keeps the background bit for bit.
//
// The shadow lookup is PBRForward's (common/shadow.glsl, the same filter params and variants)
// except that a receiver beyond the map's far plane still tests against it: the directional fit
// spans the scene's bounds, and the ground lies below them. With `ao` > 0 the pass also renders
// a height map of the scene from below (ShadowDepth's program, orthographic, looking up from the
// ground) for a contact occlusion; at 0 neither the map nor the lookup runs (a variant).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "passes/forward_variant.h"
#include "passes/fullscreen_draw.h"
#include "passes/light_block.h"
#include "passes/pass_common.h"
#include "passes/scene_bindings.h"
#include "passes/shadow_draw.h"

namespace facet::passes {
namespace {

constexpr GLuint kHeightUnit = kShadowCubeUnit + 1;  // u_height (ground.frag)

// What the ground's programs read: the lights (LightBlock::bind) and the height map.
ProgramInterface ground_interface() {
    ProgramInterface i = light_interface();
    i.samplers.push_back({"u_height", kHeightUnit});
    return i;
}

gl::ProgramDesc ground_program(const ForwardVariant& v, bool ao) {
    gl::ProgramDesc d{
        "GroundShadow/ground[" + v.key() + (ao ? ",ao" : "") + "]",
        {{GL_VERTEX_SHADER, "ground/ground.vert"}, {GL_FRAGMENT_SHADER, "ground/ground.frag"}},
        {}};
    add_shadow_defines(v, d);
    if (ao) d.defines.push_back("FACET_GROUND_AO");
    return d;
}

// The ground square: centre x, height, centre z, half-width (world units).
glm::vec4 ground_square(const Bounds& b, const graph::ParamSet& params) {
    const glm::vec3 c = b.center(), e = b.extent();
    const float diagonal = std::max(glm::length(e), 1e-6f);
    // A model with no horizontal extent (a vertical card) still gets a ground its diagonal wide.
    const float footprint = std::max({e.x, e.z, 1e-3f * diagonal});
    return {c.x, b.min.y - params.get_float("offset") * diagonal, c.z,
            0.5f * params.get_float("size") * footprint};
}

class GroundShadowPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        warn_unpaired_shadow_inputs(ctx.pass);
        watched_.clear();
        programs_.clear();  // a reload: the shaders may have changed
        where_ = pass_label(ctx.pass);
        ForwardVariant guess = likely_variant(ctx);
        guess.shadows = filtered_shadow_settings(*ctx.pass.type, ctx.pass.params);
        const bool ao = ctx.pass.params.get_float("ao") > 0.0f;
        programs_.get(ground_program(guess, ao), where_, watched_, ground_interface());
        height_program_ = build_shadow_depth_program(where_, false, watched_);
        lights_.create("GroundShadow/lights");
        if (!vao_) vao_ = make_empty_vao("GroundShadow/vao");
        if (!height_sampler_)
            height_sampler_ = make_clamp_sampler("GroundShadow/height", GL_LINEAR);
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        if (!frame.scene || !frame.gpu || !frame.scene->bounds.valid()) return;
        const auto& params = ctx.params();
        const glm::vec4 ground = ground_square(frame.scene->bounds, params);
        // Seen from below (or edge on) the catcher has nothing to show.
        if (camera_position(frame.view).y <= ground.y) return;

        const ShadowSettings shadows = filtered_shadow_settings(*ctx.pass().type, params);
        lights_.update(ctx, frame, ShadowInputs::of(ctx), shadows, 0.0f);
        const ForwardVariant variant = forward_variant(lights_, shadows, false, false);
        const float ao = params.get_float("ao");
        const BoundProgram& program =
            programs_.get(ground_program(variant, ao > 0.0f), where_, watched_, ground_interface());
        const GLuint p = program.id();
        const glm::mat4 view_proj = frame.projection * frame.view;
        glProgramUniformMatrix4fv(p, program.view_proj(), 1, GL_FALSE, &view_proj[0][0]);
        glProgramUniform4fv(p, program.uniform("u_ground"), 1, &ground[0]);
        glProgramUniform1f(p, program.uniform("u_opacity"), params.get_float("opacity"));
        glProgramUniform1f(p, program.uniform("u_fade"), params.get_float("fade"));
        if (ao > 0.0f) {
            const Bounds& b = frame.scene->bounds;
            const float range = std::max(b.max.y - ground.y, 1e-6f);
            const glm::mat4 height_matrix = render_height_map(ctx, ground, range);
            const float radius = params.get_float("ao_radius") * glm::length(b.extent());
            glProgramUniformMatrix4fv(p, program.uniform("u_height_matrix"), 1, GL_FALSE,
                                      &height_matrix[0][0]);
            glProgramUniform4f(p, program.uniform("u_ao"), std::max(radius, 1e-6f), ao, range,
                               0.0f);
        }

        reset_gl_state();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glEnable(GL_BLEND);
        // Premultiplied "over" with black: rgb × (1 − a), and alpha gains a (a transparent
        // background, PBRForward's clear_alpha 0 without a skybox, keeps the shadow as coverage).
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        lights_.bind();
        if (ao > 0.0f) {
            glBindTextureUnit(kHeightUnit, height_);
            glBindSampler(kHeightUnit, height_sampler_.id());
        }
        glUseProgram(p);
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glBindVertexArray(0);
        glUseProgram(0);
        if (ao > 0.0f) {
            glBindTextureUnit(kHeightUnit, 0);
            glBindSampler(kHeightUnit, 0);
        }
        lights_.unbind();
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    // The scene's lowest surfaces over the ground square: an orthographic depth map from the
    // ground looking up (+Y), depth 0 at the ground and 1 at `range` above it. Back faces are
    // culled, so only surfaces that face the ground occlude it: a single-sided floor the model
    // brings (facing up) does not darken the ground around its edges, a closed model's underside
    // does. Leaves the pass's framebuffer bound again. Returns world → map clip space.
    glm::mat4 render_height_map(graph::PassContext& ctx, const glm::vec4& ground, float range) {
        // The plan's scratch, `ao_resolution`² (ScratchDecl::size_param).
        const graph::TextureView* height = ctx.scratch("height_map");
        if (!height) throw std::logic_error("GroundShadow: no height_map scratch");
        height_ = height->texture;
        const glm::vec3 eye(ground.x, ground.y, ground.z);
        const glm::mat4 view = glm::lookAt(eye, eye + glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
        const float w = ground.w;
        const glm::mat4 matrix = glm::ortho(-w, w, -w, w, 0.0f, range) * view;
        reset_gl_state();
        const GLuint fbo = ctx.target_level(*height, 0);  // binds it, viewport = its size
        const float one = 1.0f;
        glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
        begin_shadow_depth(0.0f);
        glProgramUniformMatrix4fv(height_program_.id(),
                                  height_program_.uniform("u_light_view_proj"), 1, GL_FALSE,
                                  &matrix[0][0]);
        draw_shadow_casters(ctx.frame(), height_program_, ShadowCull::Back);
        reset_gl_state();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
        if (const graph::TextureView* color = ctx.output("color"))
            glViewport(0, 0, color->desc.width, color->desc.height);
        return matrix;
    }

    ProgramCache programs_;
    std::string where_;
    LightBlock lights_;
    gl::VertexArray vao_;
    BoundProgram height_program_;
    GLuint height_ = 0;  // this frame's height map (the plan's scratch)
    gl::Sampler height_sampler_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_GroundShadow() {
    using namespace graph;
    PassType t;
    t.name = "GroundShadow";
    t.help = "a shadow catcher: a ground square under the scene's bounds that shows only the "
             "shadows it receives, darkening the background behind it (run after Skybox)";
    for (SlotDecl& s : shadow_receiver_inputs())
        t.slots.push_back(std::move(s));
    t.slots.push_back(color_output("color", OutputInit::Preserve,
                                   "the forward pass's HDR colour, after Skybox (darkened)"));
    t.slots.push_back(depth_output("depth", OutputInit::Preserve,
                                   "the forward pass's depth (tested; the ground writes its own)"));
    t.params.push_back(param_float("opacity", 0.6f, 0.0, 1.0,
                                   "how dark a full shadow is: the background × (1 − opacity × "
                                   "the share of direct light blocked)"));
    t.params.push_back(param_float("size", 3.0f, 0.01, 100.0,
                                   "the ground's width as a multiple of the scene bounds' larger "
                                   "horizontal extent"));
    // A little below the lowest point by default: a model that brings its own floor at that
    // height hides the catcher instead of z-fighting with it.
    t.params.push_back(param_float("offset", 0.001f, -1.0, 1.0,
                                   "how far below the bounds' lowest point, as a fraction of "
                                   "their diagonal"));
    t.params.push_back(param_float("fade", 0.5f, 0.0, 1.0,
                                   "outer fraction of the ground's radius over which shadows fade "
                                   "out (0: a hard square edge)"));
    t.params.push_back(param_float("ao", 0.0f, 0.0, 1.0,
                                   "contact occlusion under the model: how dark a fully "
                                   "covered ground point gets (0: off, nothing rendered)"));
    t.params.push_back(param_float("ao_radius", 0.1f, 0.001, 1.0,
                                   "how far the occlusion reaches (and the height that still "
                                   "occludes), as a fraction of the bounds' diagonal"));
    t.params.push_back(param_int("ao_resolution", 256, 16, 4096,
                                 "the height map's size in texels (it covers the ground square)"));
    ScratchDecl height;
    height.name = "height_map";
    height.format = Format::Depth32F;
    height.size_param = "ao_resolution";
    height.help = "the scene's downward-facing surfaces seen from the ground, for `ao`";
    t.scratch.push_back(std::move(height));
    for (ParamDecl& p : shadow_filter_params())
        t.params.push_back(std::move(p));
    t.create = [] { return std::make_unique<GroundShadowPass>(); };
    for (graph::ScratchDecl& d : light_block_scratch())
        t.scratch.push_back(std::move(d));
    return t;
}

// The default filter with 2D maps, and every group with a Poisson filter.
std::vector<gl::ProgramDesc> programs_GroundShadow() {
    ForwardVariant maps, all;
    maps.map_lights = true;
    all.map_lights = all.cube_lights = all.plain_lights = true;
    all.shadows = {ShadowFilter::Poisson, 2, 16};
    return {ground_program(maps, false), ground_program(all, true)};
}

}  // namespace facet::passes
