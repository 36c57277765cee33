// DebugView: replaces (or, with opacity < 1, overlays) the LDR output with one diagnostic view:
// material channels, normals, depth, wireframe, a shadow map, a light's shadow mask, lighting
// only, or where the HDR image holds NaN/Inf. Scene views draw the scene again with the same
// surface / BRDF / shadow code as PBRForward; texture views are fullscreen.
#include "passes/light_block.h"
#include "passes/pass_common.h"
#include "passes/scene_bindings.h"
#include "passes/scene_draw.h"

namespace facet::passes {
namespace {

enum View {
    Albedo,
    Metallic,
    Roughness,
    Normal,
    Ao,
    Emissive,
    Depth,
    Wireframe,
    ShadowMap,
    ShadowMask,
    Lighting,
    Nonfinite,
    Clearcoat,
    ClearcoatRoughness,
    SheenColor,
    SheenRoughness,
    Specular,
    Ior,
    Transmission,
    Thickness,
    Iridescence,
    IridescenceThickness,
    Anisotropy,
    AnisotropyDirection
};
const std::vector<std::string> kViewNames = {"albedo",       "metallic",
                                             "roughness",    "normal",
                                             "ao",           "emissive",
                                             "depth",        "wireframe",
                                             "shadow_map",   "shadow_mask",
                                             "lighting",     "nonfinite",
                                             "clearcoat",    "clearcoat_roughness",
                                             "sheen_color",  "sheen_roughness",
                                             "specular",     "ior",
                                             "transmission", "thickness",
                                             "iridescence",  "iridescence_thickness",
                                             "anisotropy",   "anisotropy_direction"};

// The layered materials' views (KHR_materials_clearcoat, _sheen, _specular, _ior, _transmission,
// _volume, _iridescence, _anisotropy) sample the
// layer maps: a program of their own, so the other views run the program they always did.
gl::ProgramDesc scene_program(bool layers = false) {
    gl::ProgramDesc d{
        layers ? "DebugView/scene layers" : "DebugView/scene",
        {{GL_VERTEX_SHADER, "common/scene.vert"}, {GL_FRAGMENT_SHADER, "debug_view/scene.frag"}},
        {}};
    if (layers)
        d.defines = {"FACET_SPECULAR_EXT", "FACET_CLEARCOAT",   "FACET_SHEEN",
                     "FACET_TRANSMISSION", "FACET_IRIDESCENCE", "FACET_ANISOTROPY"};
    return d;
}
gl::ProgramDesc fullscreen_program() {
    return {"DebugView/fullscreen",
            {{GL_VERTEX_SHADER, "common/fullscreen.vert"},
             {GL_FRAGMENT_SHADER, "debug_view/fullscreen.frag"}},
            {}};
}

// The texture views' units: u_source, u_shadow_source (debug_view/fullscreen.frag).
constexpr GLuint kSourceUnit = graph::PassContext::kFirstInputUnit;
constexpr GLuint kShadowSourceUnit = kSourceUnit + 1;

// What the scene views' programs read: the material (with its layer maps) and the lights.
ProgramInterface scene_interface() {
    ProgramInterface i = material_interface();
    i += light_interface();
    return i;
}
ProgramInterface fullscreen_interface() {
    ProgramInterface i;
    i.samplers = {{"u_source", kSourceUnit}, {"u_shadow_source", kShadowSourceUnit}};
    return i;
}

class DebugViewPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        warn_unpaired_shadow_inputs(ctx.pass);
        watched_.clear();
        const std::string where = pass_label(ctx.pass);
        scene_ = build_bound_program(where, scene_program(), scene_interface(), watched_);
        scene_layers_ =
            build_bound_program(where, scene_program(true), scene_interface(), watched_);
        fullscreen_ =
            build_bound_program(where, fullscreen_program(), fullscreen_interface(), watched_);
        lights_.create("DebugView/lights");
        if (!vao_) vao_ = make_empty_vao("DebugView/vao");
        if (!raw_sampler_) {
            raw_sampler_ = gl::Sampler("DebugView/raw");
            glSamplerParameteri(raw_sampler_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glSamplerParameteri(raw_sampler_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glSamplerParameteri(raw_sampler_.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
            glSamplerParameteri(raw_sampler_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glSamplerParameteri(raw_sampler_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        // Without a `depth` output bound in the pipeline, scene views use the scratch depth
        // (declared below): the plan allocates it and the executor attaches and clears it.
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        const auto& params = ctx.params();
        const int view = enum_index(*ctx.pass().type, params, "view");
        const int light = params.get_int("light");
        const float opacity = params.get_float("opacity");
        const graph::TextureView* ldr = ctx.output("ldr");
        if (!ldr) return;

        reset_gl_state();
        const GLuint fbo = ctx.framebuffer();
        const bool scene_view = view != ShadowMap && view != Nonfinite;
        // Replace: start from the background colour (sRGB-encoded like the ldr image).
        if (opacity >= 1.0f) {
            const glm::vec3 bg = params.get_vec3("clear_color");
            const float c[4] = {bg.r, bg.g, bg.b, 1.0f};
            glClearNamedFramebufferfv(fbo, GL_COLOR, 0, c);
        } else {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }

        if (scene_view)
            draw_scene(ctx, frame, fbo, view, light, opacity);
        else
            draw_texture(ctx, frame, view, light, opacity);

        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx.framebuffer());
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    void draw_scene(graph::PassContext& ctx, graph::FrameData& frame, GLuint fbo, int view,
                    int light, float opacity) {
        if (!frame.scene || !frame.gpu) return;
        const float one = 1.0f;
        glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
        ShadowSettings
            shadows;  // the default filter: the mask shows what PBRForward sees by default
        lights_.update(ctx, frame, ShadowInputs::of(ctx), shadows, view == Lighting ? 0.03f : 0.0f);
        const BoundProgram& program = view >= Clearcoat ? scene_layers_ : scene_;
        const GLuint p = program.id();
        const glm::mat4 view_proj = frame.projection * frame.view;
        const glm::vec3 eye = camera_position(frame.view);
        glProgramUniformMatrix4fv(p, program.view_proj(), 1, GL_FALSE, &view_proj[0][0]);
        glProgramUniform3fv(p, program.uniform("u_camera_pos"), 1, &eye[0]);
        glProgramUniform1i(p, program.uniform("u_view"), view);
        glProgramUniform1i(p, program.uniform("u_light"), light);
        glProgramUniform2f(p, program.uniform("u_near_far"), frame.camera.znear, frame.camera.zfar);
        glProgramUniformMatrix4fv(p, program.uniform("u_view_matrix"), 1, GL_FALSE,
                                  &frame.view[0][0]);
        glProgramUniform1f(p, program.uniform("u_opacity"), opacity);
        const glm::vec3 wire(0.9f, 0.9f, 0.9f);
        glProgramUniform3fv(p, program.uniform("u_wire_color"), 1, &wire[0]);

        glEnable(GL_DEPTH_TEST);
        glDepthFunc(view == Wireframe ? GL_LEQUAL : GL_LESS);
        if (view == Wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glUseProgram(p);
        lights_.bind();
        glBindVertexArray(frame.gpu->vertex_array());
        drawer_.sort(*frame.gpu, frame.view);
        const auto& draws = frame.gpu->draws();
        for (int index : drawer_.order())
            SceneDrawer::draw(*frame.gpu, draws[std::size_t(index)], program, view != Wireframe);
        glBindVertexArray(0);
        lights_.unbind();
        glUseProgram(0);
    }

    void draw_texture(graph::PassContext& ctx, graph::FrameData& frame, int view, int light,
                      float opacity) {
        GLuint texture = 0, shadow_array = 0;
        int layer = 0;
        if (view == Nonfinite) {
            if (const graph::TextureView* hdr = ctx.input("hdr")) texture = hdr->texture;
        } else if (light >= 0 && frame.scene) {
            // The 2D map of scene light `light`, if this frame's ShadowDepth passes made one (a
            // point light's cube is not shown).
            gather_shadow_views(ShadowInputs::of(ctx), frame.scene->lights.size(),
                                frame.frame_index, shadow_views_);
            if (std::size_t(light) < shadow_views_.size()) {
                const ShadowView& sv = shadow_views_[std::size_t(light)];
                if (sv.valid && !sv.map.desc.cube) {
                    shadow_array = sv.map.texture;
                    layer = std::max(sv.map.layer, 0);
                }
            }
        }
        const GLuint p = fullscreen_.id();
        glProgramUniform1i(p, fullscreen_.uniform("u_view"), view);
        glProgramUniform1f(p, fullscreen_.uniform("u_opacity"), opacity);
        glProgramUniform1i(p, fullscreen_.uniform("u_has_source"), texture || shadow_array ? 1 : 0);
        glProgramUniform1i(p, fullscreen_.uniform("u_layer"), layer);
        glUseProgram(p);
        glBindTextureUnit(kSourceUnit, texture);
        glBindTextureUnit(kShadowSourceUnit, shadow_array);
        for (GLuint u : {kSourceUnit, kShadowSourceUnit})
            glBindSampler(u, raw_sampler_.id());
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        for (GLuint u : {kSourceUnit, kShadowSourceUnit}) {
            glBindSampler(u, 0);
            glBindTextureUnit(u, 0);
        }
        glUseProgram(0);
    }

    BoundProgram scene_, scene_layers_, fullscreen_;
    LightBlock lights_;
    std::vector<ShadowView> shadow_views_;  // the shadow_map view's, rebuilt per frame
    SceneDrawer drawer_;
    gl::VertexArray vao_;
    gl::Sampler raw_sampler_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_DebugView() {
    using namespace graph;
    PassType t;
    t.name = "DebugView";
    t.help = "Replaces (opacity 1) or overlays the LDR output with a diagnostic view: material "
             "channels, normals, depth, wireframe, shadow maps and masks, lighting only, NaN/Inf";
    t.slots.push_back(sampled_input("hdr", SlotKind::Color, SampleReq::Single, false,
                                    "the NaN/Inf view shows black",
                                    "linear HDR colour (for the nonfinite view)"));
    for (SlotDecl& s :
         shadow_receiver_inputs("the ShadowDepth maps (shadow_map and shadow_mask views)",
                                "the PointShadowDepth cubes (shadow_mask and lighting views)"))
        t.slots.push_back(std::move(s));
    SlotDecl ldr = color_output("ldr", OutputInit::Preserve,
                                "the display image to replace or draw over (RGBA8)");
    ldr.samples = SampleReq::Single;
    ldr.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA8;
        return d;
    };
    t.slots.push_back(std::move(ldr));
    SlotDecl depth =
        depth_output("depth", OutputInit::Clear,
                     "depth for the scene views (optional: the pass keeps its own without it)");
    depth.samples = SampleReq::Single;
    depth.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        return d;
    };
    t.slots.push_back(std::move(depth));
    ScratchDecl own_depth;
    own_depth.name = "depth";
    own_depth.format = Format::Depth32F;
    own_depth.relative_to = "ldr";
    own_depth.unless_bound = "depth";
    own_depth.attach = true;
    own_depth.help = "the scene views' depth buffer when no `depth` output is bound";
    t.scratch.push_back(std::move(own_depth));
    t.params.push_back(
        param_enum("view", "normal", kViewNames,
                   "albedo, metallic, roughness, normal (world, 0-1), ao, emissive, depth "
                   "(linear near..far), wireframe, shadow_map, shadow_mask, lighting (white "
                   "albedo), nonfinite (NaN magenta, +Inf yellow, -Inf cyan), clearcoat, "
                   "clearcoat_roughness, sheen_color (sRGB), sheen_roughness, specular (the "
                   "dielectric's F0 x specular weight as shaded, sRGB), ior ((ior - 1) / 2), "
                   "transmission, thickness (t / (t + 1): thin-walled black), iridescence "
                   "(the film's weight), iridescence_thickness (nm / 1200, as the "
                   "Khronos renderer shows it), anisotropy (strength, grey), "
                   "anisotropy_direction (the world direction of the stretch, x 0.5 + 0.5)"));
    t.params.push_back(
        param_int("light", 0, 0, 1023, "scene light for shadow_map and shadow_mask"));
    t.params.push_back(param_float("opacity", 1.0f, 0.0, 1.0,
                                   "1 replaces the image; less blends the view over it"));
    t.params.push_back(param_color("clear_color", glm::vec3(0.0f),
                                   "background of the replaced image (display values)"));
    t.create = [] { return std::make_unique<DebugViewPass>(); };
    for (graph::ScratchDecl& d : light_block_scratch())
        t.scratch.push_back(std::move(d));
    return t;
}

std::vector<gl::ProgramDesc> programs_DebugView() {
    return {scene_program(), scene_program(true), fullscreen_program()};
}

}  // namespace facet::passes
