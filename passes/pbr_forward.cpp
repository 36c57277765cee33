// PBRForward: the scene with the glTF metallic-roughness BRDF under every light (directional,
// point, spot; any number), shadowed by the maps of the ShadowDepth and PointShadowDepth
// instances, into whatever sample count its target has.
#include <algorithm>
#include <cmath>

#include "passes/forward_layers.h"
#include "passes/forward_variant.h"
#include "passes/ibl_common.h"
#include "passes/light_block.h"
#include "passes/pass_common.h"
#include "passes/scene_draw.h"
#include "passes/sheen_lut.h"
#include "passes/sheen_sets.h"

namespace facet::passes {
namespace {

ShadowSettings shadow_settings(const graph::PassType& type, const graph::ParamSet& params) {
    ShadowSettings shadows;
    shadows.filter = ShadowFilter(enum_index(type, params, "shadow_filter"));
    shadows.radius = params.get_int("pcf_radius");
    shadows.poisson_samples = params.get_int("poisson_samples");
    return shadows;
}
bool binds_ibl(const graph::CompiledPass& pass) {
    int bound = 0;
    for (const auto& b : pass.inputs)
        if ((b.slot == "irradiance" || b.slot == "prefiltered" || b.slot == "brdf_lut") &&
            !b.resources.empty())
            ++bound;
    return bound == 3;
}

class PbrForwardPass final : public graph::Pass {
public:
    void prepare(const graph::PrepareContext& ctx) override {
        warn_unpaired_shadow_inputs(ctx.pass);
        watched_.clear();
        programs_.clear();  // a reload: the shaders may have changed
        where_ = pass_label(ctx.pass);
        const graph::SlotBinding* vis = ctx.pass.input("visibility");
        use_visibility_ = vis && !vis->fallback && !vis->resources.empty();
        const graph::SlotBinding* ao = ctx.pass.input("ao");
        use_ao_ = ao && !ao->fallback && !ao->resources.empty();
        const graph::SlotBinding* sc = ctx.pass.input("scene_color");
        opaque_only_ = enum_index(*ctx.pass.type, ctx.pass.params, "draws") == 1;
        use_scene_color_ = !opaque_only_ && sc && !sc->fallback && !sc->resources.empty();
        if (use_scene_color_ && !scene_sampler_) {
            // Trilinear over the chain (inputs come with one level's filtering: never change
            // their texture parameters, the memory plan shares them).
            scene_sampler_ = gl::Sampler("PBRForward/scene colour");
            glSamplerParameteri(scene_sampler_.id(), GL_TEXTURE_MIN_FILTER,
                                GL_LINEAR_MIPMAP_LINEAR);
            glSamplerParameteri(scene_sampler_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glSamplerParameteri(scene_sampler_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glSamplerParameteri(scene_sampler_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        lights_.create("PBRForward/lights");
        sheen_lut_filled_ = false;  // a new plan: its scratch is a new texture
        const graph::SlotBinding* sheen = ctx.pass.input("sheen_prefiltered");
        use_sheen_cube_ = sheen && !sheen->fallback && !sheen->resources.empty();
        // Build the variant the first frame most likely needs now, so that a shader error shows
        // at prepare and the first frame finds it: every light has a map while there are maps.
        ForwardVariant guess = likely_variant(ctx);
        guess.ibl = binds_ibl(ctx.pass);
        guess.sheen_cube = use_sheen_cube_;
        guess.visibility = use_visibility_;
        guess.ao = use_ao_;
        guess.shadows = shadow_settings(*ctx.pass.type, ctx.pass.params);
        programs_.get(forward_program_desc(guess), where_, watched_, forward_interface());
        if (ctx.scene)
            for (const ForwardVariant& v :
                 ForwardLayers::scene_variants(*ctx.scene, guess, use_scene_color_))
                programs_.get(forward_program_desc(v), where_, watched_, forward_interface());
    }

    void execute(graph::PassContext& ctx) override {
        graph::FrameData& frame = ctx.frame();
        if (!frame.scene || !frame.gpu) return;
        const graph::PassType& type = *ctx.pass().type;
        const auto& params = ctx.params();
        const ShadowSettings shadows = shadow_settings(type, params);
        lights_.update(ctx, frame, ShadowInputs::of(ctx), shadows, params.get_float("ambient"));
        const graph::TextureView* visibility = ctx.input("visibility");

        // Image-based lighting when all three IBL inputs are there (else the constant ambient).
        const graph::TextureView* irradiance_in = ctx.input("irradiance");
        const graph::TextureView* prefiltered_in = ctx.input("prefiltered");
        const graph::TextureView* lut_in = ctx.input("brdf_lut");
        const GLuint irradiance = cube_of(irradiance_in);
        const GLuint prefiltered = cube_of(prefiltered_in);
        const bool ibl = irradiance && prefiltered && lut_in && lut_in->texture;
        // The sheen's own environment (SheenPrefilter), read by the sheen draws only.
        // (Decided here, from what is bound, not at prepare: prepare only guesses the variants.)
        const graph::TextureView* sheen_in = ctx.input("sheen_prefiltered");
        const GLuint sheen_cube = ibl ? cube_of(sheen_in) : 0;

        ForwardVariant variant = forward_variant(lights_, shadows, ibl, use_visibility_);
        const graph::TextureView* ao = ctx.input("ao");
        variant.ao = ao != nullptr;
        variant.sheen_cube = sheen_cube != 0;
        const BoundProgram& frame_program =
            programs_.get(forward_program_desc(variant), where_, watched_, forward_interface());
        const GLuint p = frame_program.id();
        const glm::mat4 view_proj = frame.projection * frame.view;
        const glm::vec3 eye = camera_position(frame.view);
        // The per-program uniforms, for the frame's variant and each layered one a draw picks
        // (locations the program looked up after link: no GL query here).
        auto set_uniforms = [&](const BoundProgram& prog, const ForwardVariant& v) {
            const GLuint id = prog.id();
            if (ibl) {
                const float angle = glm::radians(params.get_float("ibl_rotation"));
                glProgramUniform1f(id, prog.uniform("u_ibl_intensity"),
                                   params.get_float("ibl_intensity"));
                glProgramUniform2f(id, prog.uniform("u_ibl_rotation"), std::cos(angle),
                                   std::sin(angle));
                glProgramUniform1f(id, prog.uniform("u_ibl_levels"),
                                   float(std::max(1, prefiltered_in->desc.mips)));
                if (v.sheen && v.sheen_cube)
                    glProgramUniform1f(id, prog.uniform("u_sheen_levels"),
                                       float(std::max(1, sheen_in->desc.mips)));
            }
            glProgramUniformMatrix4fv(id, prog.view_proj(), 1, GL_FALSE, &view_proj[0][0]);
            glProgramUniform3fv(id, prog.uniform("u_camera_pos"), 1, &eye[0]);
        };
        set_uniforms(frame_program, variant);
        const graph::TextureView* scene_color =
            use_scene_color_ ? ctx.input("scene_color") : nullptr;
        // The sheen albedo table: plan scratch that exists only for a scene with sheen, filled
        // once per plan.
        const graph::TextureView* sheen_lut = ctx.scratch("sheen_lut");
        if (sheen_lut && !sheen_lut_filled_) {
            ForwardLayers::fill_sheen_lut(sheen_lut->texture);
            sheen_lut_filled_ = true;
        }
        layers_.begin_frame(*frame.scene, scene_color != nullptr,
                            sheen_lut ? sheen_lut->texture : 0);
        if (scene_color) {
            glBindTextureUnit(kSceneColorUnit, scene_color->texture);
            glBindSampler(kSceneColorUnit, scene_sampler_.id());
        }
        if (ibl) {
            glBindTextureUnit(kIblIrradianceUnit, irradiance);
            glBindTextureUnit(kIblPrefilteredUnit, prefiltered);
            glBindTextureUnit(kIblBrdfLutUnit, lut_in->texture);
            for (GLuint u : {kIblIrradianceUnit, kIblPrefilteredUnit, kIblBrdfLutUnit})
                glBindSampler(u, 0);
        }
        if (sheen_cube) {
            glBindTextureUnit(kSheenCubeUnit, sheen_cube);
            glBindSampler(kSheenCubeUnit, 0);
        }
        if (use_visibility_)
            glBindTextureUnit(kVisibilityUnit, visibility ? visibility->texture : 0);
        if (ao) {
            glBindTextureUnit(kAoUnit, ao->texture);
            glBindSampler(kAoUnit, 0);
        }

        reset_gl_state();
        if (const float a = params.get_float("clear_alpha"); a < 1.0f) {
            // The executor clears with alpha 1; a following Skybox that draws "under" needs the
            // background's alpha to be 0, so blended surfaces keep their coverage in alpha.
            const glm::vec3 c = params.get_vec3("clear_color");
            const float value[4] = {c.r, c.g, c.b, a};
            glClearBufferfv(GL_COLOR, 0, value);
        }
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glUseProgram(p);
        lights_.bind();
        glBindVertexArray(frame.gpu->vertex_array());
        drawer_.sort(*frame.gpu, frame.view);
        const auto& draws = frame.gpu->draws();
        bool blending = false;
        const bool blend_depth_write = params.get_bool("blend_depth_write");
        for (int index : drawer_.order()) {
            const DrawItem& item = draws[std::size_t(index)];
            // "opaque": the scene that transmissive draws refract, without them.
            if (opaque_only_ && item.material >= 0 &&
                std::size_t(item.material) < frame.scene->materials.size() &&
                ForwardLayers::transmits(frame.scene->materials[std::size_t(item.material)]))
                continue;
            if (item.alpha_mode == AlphaMode::Blend && !blending) {
                // Straight alpha over what is behind; coverage accumulates in the alpha channel.
                glEnable(GL_BLEND);
                glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                    GL_ONE_MINUS_SRC_ALPHA);
                glDepthMask(blend_depth_write ? GL_TRUE : GL_FALSE);
                blending = true;
            }
            // A material with layered lobes draws with its variant (ForwardLayers); others with p.
            const BoundProgram& prog =
                layers_.program(item.material, variant, frame_program,
                                [&](const ForwardVariant& v) -> const BoundProgram& {
                                    const BoundProgram& layered =
                                        programs_.get(forward_program_desc(v), where_, watched_,
                                                      forward_interface());
                                    set_uniforms(layered, v);
                                    return layered;
                                });
            SceneDrawer::draw(*frame.gpu, item, prog);
        }
        layers_.end_frame();
        if (scene_color) {
            glBindTextureUnit(kSceneColorUnit, 0);
            glBindSampler(kSceneColorUnit, 0);
        }
        glBindVertexArray(0);
        lights_.unbind();
        if (use_visibility_) glBindTextureUnit(kVisibilityUnit, 0);
        if (ao) glBindTextureUnit(kAoUnit, 0);
        if (ibl)
            for (GLuint u : {kIblIrradianceUnit, kIblPrefilteredUnit, kIblBrdfLutUnit})
                glBindTextureUnit(u, 0);
        if (sheen_cube) glBindTextureUnit(kSheenCubeUnit, 0);
        glUseProgram(0);
        reset_gl_state();
    }

    std::vector<std::filesystem::path> watched_files() const override { return watched_; }

private:
    ProgramCache programs_;
    std::string where_;
    LightBlock lights_;
    SceneDrawer drawer_;
    bool use_visibility_ = false;
    bool use_ao_ = false;
    bool use_scene_color_ = false;
    bool opaque_only_ = false;
    gl::Sampler scene_sampler_;
    bool use_sheen_cube_ = false;
    bool sheen_lut_filled_ = false;
    ForwardLayers layers_;
    std::vector<std::filesystem::path> watched_;
};

}  // namespace

graph::PassType declare_PBRForward() {
    using namespace graph;
    PassType t;
    t.name = "PBRForward";
    t.help = "glTF 2.0 metallic-roughness shading of the scene under every light (directional, "
             "point, spot), with shadow maps, alpha mask/blend and double-sided materials";
    for (SlotDecl& s : shadow_receiver_inputs())
        t.slots.push_back(std::move(s));
    // Exact visibility (ReferenceShadow, pipelines/reference.json) replaces the shadow maps.
    t.slots.push_back(sampled_input(
        "visibility", SlotKind::Color, SampleReq::Single, false, "the shadow maps",
        "per-sample light visibility, the size of color (RGBA8 x 2 layers: light i in "
        "channel i % 4 of layer i / 4); replaces shadow_maps"));
    SlotDecl color =
        color_output("color", OutputInit::Clear, "linear HDR radiance (any sample count)");
    color.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        return d;
    };
    color.desc_overridable = true;  // the file may size it (the reference renders at {"scale": 4})
    t.slots.push_back(std::move(color));
    SlotDecl depth = depth_output("depth", OutputInit::Clear, "depth (same sample count as color)");
    depth.default_desc = [](const ParamSet&) {
        ResourceDesc d;
        d.format = Format::Depth32F;
        return d;
    };
    depth.desc_overridable = true;
    t.slots.push_back(std::move(depth));
    // Image-based lighting (all three, or the constant `ambient` applies).
    t.slots.push_back(
        cube_input("irradiance", "constant ambient", "DiffuseIrradiance cube (6 layers)"));
    t.slots.push_back(cube_input("prefiltered", "constant ambient",
                                 "SpecularPrefilter cube, one roughness per mip level"));
    t.slots.push_back(sampled_input("brdf_lut", SlotKind::Color, SampleReq::Single, false,
                                    "constant ambient", "BRDFLut split-sum table"));
    // KHR_materials_sheen's environment (SheenPrefilter): read by sheen draws with IBL only.
    t.slots.push_back(cube_input("sheen_prefiltered",
                                 "the GGX prefiltered cube at the sheen roughness",
                                 "SheenPrefilter cube, one sheen roughness per mip level: the "
                                 "sheen's Charlie-filtered environment"));
    // Screen-space AO (SSAO → AOBlur): multiplies the ambient / IBL term only, never direct light.
    t.slots.push_back(
        sampled_input("ao", SlotKind::Color, SampleReq::Single, false, "no AO",
                      "ambient visibility, one texel per pixel of color (R8: AOBlur's dst)"));
    // KHR_materials_transmission: the opaque scene, rendered first (this pass type with draws =
    // "opaque") into a mip chain (GenerateMips), that transmissive draws refract.
    t.slots.push_back(sampled_input(
        "scene_color", SlotKind::Color, SampleReq::Single, false, "transmission shades as opaque",
        "the opaque scene with its mip chain (a PBRForward with draws = "
        "opaque, then GenerateMips), sampled by transmissive draws"));
    // KHR_materials_sheen's directional albedo E(n·v, roughness) (passes/sheen_lut.h): the base
    // layer's attenuation under a sheen, and the sheen's IBL factor.
    ScratchDecl lut;
    lut.name = "sheen_lut";
    lut.format = Format::R32F;
    lut.width = lut.height = sheen::kLutSize;
    lut.persistent = true;
    lut.only_with_set = kSheenSceneSet;
    lut.help = "the sheen albedo table (r32f, n·v × sheen roughness), filled once per plan; "
               "only for a scene with a sheen material";
    t.scratch.push_back(std::move(lut));
    t.params.push_back(
        param_enum("draws", "all", {"all", "opaque"},
                   "all = every draw; opaque = all but the transmissive ones (the scene "
                   "they refract; scene_color is not read)"));
    t.params.push_back(param_float("ambient", 0.03f, 0.0, 10.0,
                                   "constant ambient: ambient × albedo × AO (0 turns it off)"));
    t.params.push_back(param_enum(
        "shadow_filter", "pcf", {"hard", "pcf", "poisson"},
        "hard = one texel; pcf = (2r+1)² bilinear taps; poisson = rotated Poisson disk"));
    t.params.push_back(
        param_int("pcf_radius", 1, 0, 8,
                  "PCF kernel radius r in texels (also the Poisson disk radius, at least 1)"));
    t.params.push_back(param_int("poisson_samples", 16, 1, 64, "Poisson disk taps"));
    t.params.push_back(param_color("clear_color", glm::vec3(0.03f), "background (linear HDR)"));
    t.params.push_back(param_float("clear_alpha", 1.0f, 0.0, 1.0,
                                   "alpha of the background; 0 (with clear_color 0) lets a Skybox "
                                   "with under = true draw behind alpha-blended surfaces"));
    t.params.push_back(param_bool("blend_depth_write", true,
                                  "alpha-blended surfaces write depth, so the nearer layer of one "
                                  "blended mesh hides its farther one (the Khronos glTF Sample "
                                  "Renderer and three.js do so); false blends every layer"));
    t.params.push_back(param_float("ibl_intensity", 1.0f, 0.0, 1000.0,
                                   "image-based lighting multiplier (with the IBL inputs)"));
    t.params.push_back(
        param_float("ibl_rotation", 0.0f, -360.0, 360.0,
                    "environment rotation about +Y in degrees (match Skybox's rotation)"));
    t.create = [] { return std::make_unique<PbrForwardPass>(); };
    for (graph::ScratchDecl& d : light_block_scratch())
        t.scratch.push_back(std::move(d));
    return t;
}

// The variants the default pipelines use (shadowed directional lights, each filter), every
// light group with and without IBL, and the visibility one.
std::vector<gl::ProgramDesc> programs_PBRForward() {
    std::vector<gl::ProgramDesc> all;
    for (ShadowFilter f : {ShadowFilter::Hard, ShadowFilter::Pcf, ShadowFilter::Poisson}) {
        ForwardVariant v;
        v.map_lights = v.cube_lights = true;
        v.shadows = {f, 1, 16};
        all.push_back(forward_program_desc(v));
    }
    for (bool ibl : {false, true}) {
        ForwardVariant v;
        v.ibl = ibl;
        v.map_lights = v.cube_lights = v.plain_lights = true;
        all.push_back(forward_program_desc(v));
        ForwardVariant none;
        none.ibl = ibl;
        all.push_back(forward_program_desc(none));
        v.ao = true;
        all.push_back(forward_program_desc(v));
    }
    ForwardVariant vis;
    vis.visibility = true;
    vis.plain_lights = true;
    all.push_back(forward_program_desc(vis));
    // The layered lobes (KHR_materials_ior / _specular, _clearcoat, _sheen), all together and
    // each alone, with and without IBL.
    for (bool ibl : {false, true})
        for (int lobes : {7, 1, 2, 4}) {
            ForwardVariant v;
            v.ibl = ibl;
            v.map_lights = v.cube_lights = v.plain_lights = true;
            v.specular_ext = (lobes & 1) != 0;
            v.clearcoat = (lobes & 2) != 0;
            v.sheen = (lobes & 4) != 0;
            all.push_back(forward_program_desc(v));
        }
    // The sheen with SheenPrefilter's cube (the shipped IBL pipelines' sheen draws).
    {
        ForwardVariant v;
        v.ibl = true;
        v.map_lights = v.cube_lights = v.plain_lights = true;
        v.sheen = v.sheen_cube = true;
        all.push_back(forward_program_desc(v));
    }
    // KHR_materials_iridescence, _transmission / _volume and _anisotropy, each alone and with
    // the ior / specular lobe, with and without IBL.
    for (bool ForwardVariant::*lobe :
         {&ForwardVariant::iridescence, &ForwardVariant::transmission, &ForwardVariant::anisotropy})
        for (bool ibl : {false, true})
            for (bool spec : {false, true}) {
                ForwardVariant v;
                v.ibl = ibl;
                v.map_lights = v.cube_lights = v.plain_lights = true;
                v.specular_ext = spec;
                v.*lobe = true;
                all.push_back(forward_program_desc(v));
            }
    // Anisotropy over transmission (its reflection lobe is stretched too).
    for (bool ibl : {false, true}) {
        ForwardVariant v;
        v.ibl = ibl;
        v.map_lights = v.cube_lights = v.plain_lights = true;
        v.transmission = v.anisotropy = true;
        all.push_back(forward_program_desc(v));
    }
    return all;
}

}  // namespace facet::passes
