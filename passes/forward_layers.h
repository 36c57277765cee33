#pragma once
// PBRForward's per-draw choice of the layered glTF lobes (KHR_materials_ior / _specular,
// _clearcoat, _sheen, _transmission, _iridescence, _anisotropy: passes/forward_variant.h). A frame
// whose materials use none of them draws everything with the frame's program, exactly as before; a
// draw whose material uses some takes the variant with those lobes, built once (ProgramCache) and
// set up once per frame.
#include <cstdint>
#include <vector>

#include "core/gl/objects.h"
#include "core/scene/scene.h"
#include "passes/forward_variant.h"

namespace facet::passes {

// The units after the layer maps (20-31) and PBRForward's ao (35); a unit may go up to
// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (≥ 80 in GL 4.5), and no variant samples more than
// GL_MAX_TEXTURE_IMAGE_UNITS of them at once. The shaders name the samplers only: PBRForward's
// ProgramInterface points them here.
// The sheen table (common/sheen.glsl u_sheen_lut).
inline constexpr GLuint kSheenLutUnit = 32;
// The scene colour refracting draws sample (common/transmission.glsl u_scene_color).
inline constexpr GLuint kSceneColorUnit = 33;
// SheenPrefilter's Charlie cube (common/sheen.glsl u_sheen_prefiltered, FACET_SHEEN_CUBE).
inline constexpr GLuint kSheenCubeUnit = 34;

class ForwardLayers {
public:
    // Which lobes each material needs (the panel may have changed a factor since last frame).
    // `transmission`: the pass has the opaque scene to refract (its scene_color input); without
    // it a transmissive material shades as opaque.
    // `sheen_lut`: the pass's sheen albedo table (its `sheen_lut` scratch, filled by
    // fill_sheen_lut), null when the plan has none (a scene without sheen).
    void begin_frame(const Scene& scene, bool transmission, GLuint sheen_lut);
    // Uploads the sheen albedo table (passes/sheen_lut.h) into `lut` (R32F, kLutSize²).
    static void fill_sheen_lut(GLuint lut);
    // The program for a draw of `material`: `base` (the frame's variant `v`) without lobes, else
    // `build(v with the lobes)`, called once per frame and lobe set (it links and sets uniforms).
    // Makes the result current (glUseProgram) when it changes.
    template <class Build>
    const BoundProgram& program(int material, const ForwardVariant& v, const BoundProgram& base,
                                Build&& build) {
        if (!any_) return base;  // the pass made it current: no state change at all
        const std::uint8_t bits = material >= 0 && std::size_t(material) < lobes_.size()
                                      ? lobes_[std::size_t(material)]
                                      : 0;
        const BoundProgram* chosen = &base;
        if (bits) {
            chosen = nullptr;
            for (const auto& [b, prog] : ready_)
                if (b == bits) chosen = prog;
            if (!chosen) {
                chosen = &build(with_lobes(v, bits));
                ready_.emplace_back(bits, chosen);
            }
            if (bits & kSheen) bind_sheen_lut();
        }
        if (chosen->id() != current_) {
            glUseProgram(chosen->id());
            current_ = chosen->id();
        }
        return *chosen;
    }
    // Unbinds what begin_frame / program bound.
    void end_frame();

    // Every lobe combination the scene's materials use (prepare() builds them, so that a shader
    // error shows there).
    static std::vector<ForwardVariant> scene_variants(const Scene& scene, const ForwardVariant& v,
                                                      bool transmission);
    // Whether material `m` refracts (PBRForward's "opaque" mode skips those draws).
    static bool transmits(const Material& m) { return m.uses_transmission(); }

private:
    static constexpr std::uint8_t kSpecular = 1, kClearcoat = 2, kSheen = 4, kTransmission = 8,
                                  kIridescence = 16, kAnisotropy = 32;
    static std::uint8_t lobe_bits(const Material& m, bool transmission);
    static ForwardVariant with_lobes(ForwardVariant v, std::uint8_t bits);
    void bind_sheen_lut();

    std::vector<std::uint8_t> lobes_;  // per scene material
    bool any_ = false;
    bool lut_bound_ = false;
    bool lut_missing_reported_ = false;
    GLuint current_ = 0;
    std::vector<std::pair<std::uint8_t, const BoundProgram*>> ready_;  // this frame's layered ones
    GLuint sheen_lut_ = 0;     // the plan's texture (PBRForward's scratch), not owned
    gl::Sampler lut_sampler_;  // bilinear, clamped: the table's ends are its grid's ends
};

}  // namespace facet::passes
