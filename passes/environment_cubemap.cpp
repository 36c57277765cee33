// EnvironmentCubemap: an equirectangular Radiance .hdr (or, with `file` = "", a procedural one)
// → a persistent 6-layer cube resource, once (or loaded from the disk cache). A file is resampled
// into the faces on the CPU (passes/equirect_cube.h) and uploaded into the output: the decoded
// image never becomes a GL texture outside the plan. The procedural ones are computed by
// ibl/environment.comp.
#include <cmath>
#include <stdexcept>

#include "core/gl/program_uniforms.h"
#include "core/image/image.h"
#include "passes/equirect_cube.h"
#include "passes/ibl_common.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

gl::ProgramDesc environment_program() {
    return {"EnvironmentCubemap/environment", {{GL_COMPUTE_SHADER, "ibl/environment.comp"}}, {}};
}

class EnvironmentCubemapPass final : public IblBakePass {
public:
    EnvironmentCubemapPass() : IblBakePass("environment", {}) {}

private:
    void prepare_programs(const graph::PrepareContext& ctx) override {
        const gl::ProgramDesc desc = environment_program();
        program_ = build_pass_program(ctx, desc, watched_);
        uniforms_ = gl::ProgramUniforms(program_.id(), desc.label);
        uniforms_.bind_units({{"u_out", kOutImageUnit}});
        // Hash the file here: a missing file fails the plan (last good pipeline stays), and a
        // cache hit never decodes the image.
        file_ = ctx.pass.params.get_string("file");
        file_hash_ = file_.empty() ? std::string() : file_hash_hex(file_);
        // Watched like a shader: saving a new version of the .hdr re-bakes (the viewer).
        if (!file_.empty()) watched_.push_back(file_);
    }

    std::string source_key(const graph::PassContext& ctx) const override {
        return file_.empty() ? "procedural:" + ctx.params().get_enum("procedural")
                             : "hdr:" + file_hash_;
    }

    void bake(graph::PassContext& ctx, const graph::TextureView& out) override {
        const auto& params = ctx.params();
        const int size = out.desc.width;
        const float intensity = params.get_float("intensity");
        if (!file_.empty()) {
            const Image img = load_image(file_, 4);
            if (!img.is_float)
                throw std::runtime_error(file_ + ": not a float (Radiance .hdr) image");
            // Four faces span the equirect's width: the mip with about one texel per texel.
            const EquirectSampler sampler(img, equirect_lod(img.width, size));
            for (int face = 0; face < 6; ++face) {
                const std::vector<float> texels = equirect_face(sampler, face, size, intensity);
                glTextureSubImage3D(out.texture, 0, 0, 0, face, size, size, 1, GL_RGBA, GL_FLOAT,
                                    texels.data());
            }
        } else {
            const GLuint p = program_.id();
            // The shader's modes, the procedural enum in its order (sky, uniform, neutral).
            const int mode = enum_index(*ctx.pass().type, params, "procedural");
            glUseProgram(p);
            glProgramUniform1i(p, uniforms_.location("u_size"), size);
            glProgramUniform1i(p, uniforms_.location("u_mode"), mode);
            glProgramUniform1f(p, uniforms_.location("u_intensity"), intensity);
            glBindImageTexture(kOutImageUnit, out.texture, 0, GL_TRUE, 0, GL_WRITE_ONLY,
                               GL_RGBA16F);
            glDispatchCompute(GLuint((size + 7) / 8), GLuint((size + 7) / 8), 6);
            glMemoryBarrier(GL_ALL_BARRIER_BITS);
            glBindImageTexture(kOutImageUnit, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glUseProgram(0);
        }
        // The rest of the resource's chain (filtered importance sampling and the irradiance
        // read it), face by face: the box filter of each layer.
        if (out.levels > 1) glGenerateTextureMipmap(out.texture);
    }

    // The unit the bake binds its output image to (the shader's image is set to it after link).
    static constexpr GLuint kOutImageUnit = 0;
    gl::Program program_;
    gl::ProgramUniforms uniforms_;
    std::string file_, file_hash_;
};

}  // namespace

graph::PassType declare_EnvironmentCubemap() {
    using namespace graph;
    PassType t;
    t.name = "EnvironmentCubemap";
    t.help = "an equirectangular .hdr (or a procedural sky) as a persistent cube map (6 layers), "
             "computed once and cached on disk";
    SlotDecl out =
        color_output("environment", OutputInit::Overwrite,
                     "radiance cube: rgba16f, size × size × 6 layers (+X −X +Y −Y +Z −Z), "
                     "full mip chain");
    out.persistent = true;
    out.samples = SampleReq::Single;
    out.default_desc = [](const ParamSet& p) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        d.size = SizeSpec{SizeSpec::Kind::Fixed, p.get_int("size"), p.get_int("size"), 1.0};
        d.layers = 6;
        d.mips = kFullMipChain;
        return d;
    };
    t.slots.push_back(std::move(out));
    ParamDecl file;
    file.name = "file";
    file.type = ParamType::String;
    file.default_value = std::string();
    file.help = "equirectangular Radiance .hdr; \"\" = the procedural environment";
    t.params.push_back(std::move(file));
    t.params.push_back(param_enum("procedural", "sky", {"sky", "uniform", "neutral"},
                                  "without a file: sky = a sky gradient with a soft sun; uniform = "
                                  "constant white (the furnace test); neutral = a grey studio with "
                                  "two soft boxes (the default for models without lights)"));
    t.params.push_back(
        param_int("size", 256, 8, 2048, "cube face edge in texels (256 matches a 1k equirect)"));
    t.params.push_back(param_float("intensity", 1.0f, 0.0, 1000.0, "radiance multiplier"));
    t.params.push_back(param_no_cache());
    t.create = [] { return std::make_unique<EnvironmentCubemapPass>(); };
    return t;
}

std::vector<gl::ProgramDesc> programs_EnvironmentCubemap() {
    return {environment_program()};
}

}  // namespace facet::passes
