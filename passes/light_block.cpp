#include "passes/light_block.h"

#include <algorithm>

#include "core/log.h"

namespace facet::passes {

void LightBlock::create(std::string_view label) {
    if (!buffer_)
        buffer_ = gl::Buffer(label, sizeof(LightBlockStd140), nullptr, GL_DYNAMIC_STORAGE_BIT);
    if (!compare_sampler_) {
        compare_sampler_ = gl::Sampler("shadow/compare");
        const GLuint s = compare_sampler_.id();
        glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        const float white[4] = {1, 1, 1, 1};  // outside the map: far, so lit
        glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, white);
        glSamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
}

void LightBlock::update(const graph::FrameData& frame, const std::vector<graph::TextureView>& maps,
                        const ShadowSettings& shadows, float ambient, bool shadows_enabled) {
    data_ = {};
    textures_.fill(0);
    const std::size_t scene_lights = frame.scene ? frame.scene->lights.size() : 0;
    const int count = int(std::min<std::size_t>(scene_lights, kMaxLights));
    if (scene_lights > std::size_t(kMaxLights)) {
        static bool warned = false;
        if (!warned) log::warn("scene has {} lights; only the first {} are shaded", scene_lights, kMaxLights);
        warned = true;
    }
    data_.config = glm::ivec4(count, int(shadows.filter), shadows.radius, shadows.poisson_samples);
    data_.ambient = glm::vec4(ambient, 0, 0, 0);
    // [0,1] texture space from clip space.
    const glm::mat4 bias(0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0.5f, 1.0f);
    for (int i = 0; i < count; ++i) {
        const DirectionalLight& l = frame.scene->lights[std::size_t(i)];
        LightDataStd140& d = data_.lights[i];
        const glm::vec3 dir = glm::dot(l.direction, l.direction) > 0.0f ? glm::normalize(l.direction)
                                                                         : glm::vec3(0, -1, 0);
        d.direction = glm::vec4(dir, 0.0f);
        d.radiance = glm::vec4(l.color * l.intensity, 0.0f);
        if (!shadows_enabled || std::size_t(i) >= frame.shadows.size()) continue;
        const graph::ShadowView& sv = frame.shadows[std::size_t(i)];
        if (!sv.valid || !sv.map.texture) continue;
        const bool bound = std::any_of(maps.begin(), maps.end(), [&](const graph::TextureView& m) {
            return m.texture == sv.map.texture;
        });
        if (!bound) continue;
        d.radiance.a = 1.0f;
        d.shadow_matrix = bias * sv.light_view_proj;
        d.shadow_params = glm::vec4(sv.texel_world, sv.depth_range > 0.0f ? 1.0f / sv.depth_range : 0.0f,
                                    sv.bias_constant, sv.bias_normal);
        textures_[std::size_t(i)] = sv.map.texture;
    }
    glNamedBufferSubData(buffer_.id(), 0, sizeof data_, &data_);
}

void LightBlock::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, buffer_.id());
    for (int i = 0; i < kMaxLights; ++i) {
        glBindTextureUnit(kShadowMapUnit + GLuint(i), textures_[std::size_t(i)]);
        glBindSampler(kShadowMapUnit + GLuint(i), compare_sampler_.id());
    }
}

void LightBlock::unbind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, 0);
    for (int i = 0; i < kMaxLights; ++i) {
        glBindTextureUnit(kShadowMapUnit + GLuint(i), 0);
        glBindSampler(kShadowMapUnit + GLuint(i), 0);
    }
}

}  // namespace facet::passes
