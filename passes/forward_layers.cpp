#include "passes/forward_layers.h"

#include <algorithm>

#include "core/log.h"
#include "passes/fullscreen_draw.h"
#include "passes/sheen_lut.h"

namespace facet::passes {

std::uint8_t ForwardLayers::lobe_bits(const Material& m, bool transmission) {
    return std::uint8_t((m.uses_specular_ext() ? kSpecular : 0) |
                        (m.uses_clearcoat() ? kClearcoat : 0) | (m.uses_sheen() ? kSheen : 0) |
                        (transmission && m.uses_transmission() ? kTransmission : 0) |
                        (m.uses_iridescence() ? kIridescence : 0) |
                        (m.uses_anisotropy() ? kAnisotropy : 0));
}

ForwardVariant ForwardLayers::with_lobes(ForwardVariant v, std::uint8_t bits) {
    v.specular_ext = (bits & kSpecular) != 0;
    v.clearcoat = (bits & kClearcoat) != 0;
    v.sheen = (bits & kSheen) != 0;
    v.transmission = (bits & kTransmission) != 0;
    v.iridescence = (bits & kIridescence) != 0;
    v.anisotropy = (bits & kAnisotropy) != 0;
    return v;
}

void ForwardLayers::begin_frame(const Scene& scene, bool transmission, GLuint sheen_lut) {
    sheen_lut_ = sheen_lut;
    lobes_.resize(scene.materials.size());
    any_ = false;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        lobes_[i] = lobe_bits(scene.materials[i], transmission);
        any_ = any_ || lobes_[i] != 0;
    }
    ready_.clear();
    current_ = 0;  // unknown: the first layered draw's program() makes its choice current
}

void ForwardLayers::end_frame() {
    if (lut_bound_) {
        glBindTextureUnit(kSheenLutUnit, 0);
        glBindSampler(kSheenLutUnit, 0);
    }
    lut_bound_ = false;
    ready_.clear();
    current_ = 0;
}

void ForwardLayers::fill_sheen_lut(GLuint lut) {
    // Integrated once per process (sheen::albedo_table), uploaded once per plan.
    const std::vector<float>& table = sheen::albedo_table();
    glTextureSubImage2D(lut, 0, 0, 0, sheen::kLutSize, sheen::kLutSize, GL_RED, GL_FLOAT,
                        table.data());
}

void ForwardLayers::bind_sheen_lut() {
    if (lut_bound_) return;
    if (!sheen_lut_ && !lut_missing_reported_) {
        // Only when the plan was compiled for a scene without sheen (sheen_scene empty) and a
        // sheen draw came anyway: the base under the sheen is then not attenuated.
        log::warn("PBRForward: a sheen material draws without the sheen albedo table (the plan "
                  "was compiled for a scene without sheen): the base layer is not attenuated");
        lut_missing_reported_ = true;
    }
    if (!lut_sampler_) lut_sampler_ = make_clamp_sampler("PBRForward/sheen albedo LUT", GL_LINEAR);
    glBindTextureUnit(kSheenLutUnit, sheen_lut_);
    glBindSampler(kSheenLutUnit, lut_sampler_.id());
    lut_bound_ = true;
}

std::vector<ForwardVariant>
ForwardLayers::scene_variants(const Scene& scene, const ForwardVariant& v, bool transmission) {
    std::vector<std::uint8_t> seen;
    std::vector<ForwardVariant> out;
    for (const Material& m : scene.materials) {
        const std::uint8_t bits = lobe_bits(m, transmission);
        if (!bits || std::find(seen.begin(), seen.end(), bits) != seen.end()) continue;
        seen.push_back(bits);
        out.push_back(with_lobes(v, bits));
    }
    return out;
}

}  // namespace facet::passes
