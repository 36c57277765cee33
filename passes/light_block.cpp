#include "passes/light_block.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/log.h"
#include "passes/shadow_sets.h"

namespace facet::passes {
namespace {

// [0,1] texture space from clip space.
const glm::mat4 kClipToTexture(0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0.5f, 1.0f);

bool uses_texture(const std::vector<graph::TextureView>& views, GLuint texture) {
    return texture != 0 &&
           std::any_of(views.begin(), views.end(),
                       [&](const graph::TextureView& v) { return v.texture == texture; });
}

}  // namespace

LightDataStd430 light_record(const Light& l, int scene_index) {
    LightDataStd430 d{};
    const glm::vec3 dir = glm::dot(l.direction, l.direction) > 0.0f ? glm::normalize(l.direction)
                                                                    : glm::vec3(0, -1, 0);
    const float kind = l.type == LightType::Directional ? 0.0f
                       : l.type == LightType::Point     ? 1.0f
                                                        : 2.0f;
    d.position_range = glm::vec4(l.position, std::max(l.range, 0.0f));
    d.direction_type = glm::vec4(dir, kind);
    d.radiance = glm::vec4(l.color * std::max(l.intensity, 0.0f), float(scene_index));
    if (l.type == LightType::Spot) {
        // KHR_lights_punctual: saturate(cos · scale + offset)² with scale = 1 / (cos inner - cos
        // outer) (at least 1e-3 apart) and offset = -cos outer · scale.
        const float cos_outer = std::cos(l.outer_cone_angle);
        const float cos_inner = std::cos(l.inner_cone_angle);
        const float scale = 1.0f / std::max(cos_inner - cos_outer, 1e-3f);
        d.cone = glm::vec4(scale, -cos_outer * scale, 0.0f, 0.0f);
    }
    return d;
}

std::vector<int> light_records(const Scene* scene) {
    std::vector<int> out;
    if (!scene) return out;
    for (std::size_t i = 0; i < scene->lights.size(); ++i) {
        const Light& l = scene->lights[i];
        // update() adds cascade records only for a caster's cascaded 2D maps.
        const int records = l.casts_shadow ? cascade_count(l) : 1;
        out.insert(out.end(), std::size_t(records), int(i));
    }
    return out;
}

graph::RepeatSet light_records_set() {
    return {kLightRecordsSet,
            "the records of the receivers' light buffers: one per scene light, a directional light "
            "that casts shadows once per cascade (nothing repeats over it: it sizes the buffer)",
            light_records};
}

std::vector<graph::ScratchDecl> light_block_scratch() {
    graph::ScratchDecl block;
    block.name = "light_block";
    block.buffer = true;
    block.bytes = sizeof(LightBlockStd140);
    block.help = "the lights' std140 block (counts, shadow filter, ambient)";
    graph::ScratchDecl lights;
    lights.name = "lights";
    lights.buffer = true;
    lights.bytes_per_element = sizeof(LightDataStd430);
    lights.per_element_of = kLightRecordsSet;
    lights.min_elements = kMinLightRecords;
    lights.help = "the std430 light records, one per element of \"light_records\"";
    return {block, lights};
}

void LightBlock::create(std::string_view label) {
    label_ = std::string(label);
    if (!compare_sampler_) {
        compare_sampler_ = gl::Sampler("shadow/compare");
        const GLuint s = compare_sampler_.id();
        glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
        const float white[4] = {1, 1, 1, 1};  // outside the map: far, so lit
        glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, white);
        glSamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
}

void LightBlock::fit(std::size_t capacity, int& with_map, int& with_cube, int& plain) {
    const std::size_t wanted = lights_.size();
    const std::size_t lights = std::size_t(with_map + with_cube + plain);
    if (lights_.size() > lights) {
        // Cascade records go first: their lights keep cascade 0's map.
        lights_.resize(lights);
        for (LightDataStd430& d : lights_)
            d.cascade = glm::vec4(0.0f);
    }
    if (lights_.size() > capacity) {
        // The groups lie in the order map, cube, plain: the first `capacity` records stay.
        int left = int(capacity);
        with_map = std::min(with_map, left);
        left -= with_map;
        with_cube = std::min(with_cube, left);
        left -= with_cube;
        plain = std::min(plain, left);
        lights_.resize(capacity);
    }
    if (!warned_capacity_) {
        warned_capacity_ = true;
        log::error("{}: the plan's light buffer holds {} records, the scene needs {}: lights "
                   "left out (the plan was compiled for a scene with fewer lights; recompile)",
                   label_, capacity, wanted);
    }
}

void LightBlock::update(const graph::PassContext& ctx, const graph::FrameData& frame,
                        const ShadowInputs& in, const ShadowSettings& shadows, float ambient,
                        bool shadows_enabled) {
    const graph::BufferView* block = ctx.scratch_buffer("light_block");
    const graph::BufferView* records = ctx.scratch_buffer("lights");
    if (!block || !records || !block->buffer || !records->buffer ||
        block->bytes < sizeof(LightBlockStd140))
        throw std::logic_error(label_ + ": no light_block / lights scratch buffers");
    block_buffer_ = block->buffer;
    light_buffer_ = records->buffer;
    const std::vector<graph::TextureView>& maps = in.maps;
    const std::vector<graph::TextureView>& cubes = in.cubes;
    gather_shadow_views(in, frame.scene ? frame.scene->lights.size() : 0, frame.frame_index,
                        shadows_);
    lights_.clear();
    map_texture_ = maps.empty() ? 0 : maps.front().texture;
    cube_texture_ = cubes.empty() ? 0 : cubes.front().texture;
    std::vector<LightDataStd430> with_map, with_cube, plain;
    cascade_records_.clear();
    int most_cascades = 1;
    // Cascades 1.. of `d`'s light as records of their own (cascade.y, their first index, is
    // relative to cascade_records_ until the groups are laid out below).
    const auto add_cascades = [&](LightDataStd430& d, const ShadowView& sv,
                                  const std::vector<graph::TextureView>& views) {
        for (const auto& c : sv.cascades)
            if (!c.map.texture || c.map.layer < 0 || !uses_texture(views, c.map.texture))
                return;  // stale: one map
        const int count = int(std::min<std::size_t>(sv.cascades.size(), 4));
        d.cascade = glm::vec4(float(count), float(cascade_records_.size()), 0.0f, 0.0f);
        for (int k = 0; k < count; ++k)
            d.cascade_far[k] = sv.cascades[std::size_t(k)].split_far;
        for (int k = 1; k < count; ++k) {
            const auto& c = sv.cascades[std::size_t(k)];
            LightDataStd430 e = d;
            e.cascade = glm::vec4(0.0f);
            e.shadow_matrix = kClipToTexture * c.light_view_proj;
            e.shadow_params.x = c.texel_world;
            e.cone.z = float(c.map.layer);
            cascade_records_.push_back(e);
        }
        most_cascades = std::max(most_cascades, count);
    };
    const std::size_t count = frame.scene ? frame.scene->lights.size() : 0;
    for (std::size_t i = 0; i < count; ++i) {
        const Light& l = frame.scene->lights[i];
        LightDataStd430 d = light_record(l, int(i));
        const ShadowView* sv =
            shadows_enabled && i < shadows_.size() && shadows_[i].valid ? &shadows_[i] : nullptr;
        const bool cube = l.type == LightType::Point;
        if (sv && sv->map.texture && sv->map.layer >= 0 &&
            uses_texture(cube ? cubes : maps, sv->map.texture) && sv->map.desc.cube == cube) {
            d.cone.z = float(cube ? sv->map.layer / 6 : sv->map.layer);
            d.cone.w = sv->near;
            d.shadow_matrix = kClipToTexture * sv->light_view_proj;
            d.shadow_params =
                glm::vec4(sv->texel_world, sv->depth_range > 0.0f ? 1.0f / sv->depth_range : 0.0f,
                          sv->bias_constant, sv->bias_normal);
            if (!cube && sv->cascades.size() > 1) add_cascades(d, *sv, maps);
            (cube ? with_cube : with_map).push_back(d);
        } else {
            plain.push_back(d);
        }
    }
    lights_.reserve(count + cascade_records_.size());
    for (const auto* group : {&with_map, &with_cube, &plain})
        lights_.insert(lights_.end(), group->begin(), group->end());
    const float first_extra = float(lights_.size());
    for (LightDataStd430& d : lights_)
        if (d.cascade.x > 1.0f) d.cascade.y += first_extra;
    lights_.insert(lights_.end(), cascade_records_.begin(), cascade_records_.end());
    int n_map = int(with_map.size()), n_cube = int(with_cube.size()), n_plain = int(plain.size());
    const std::size_t capacity = std::size_t(records->bytes / sizeof(LightDataStd430));
    if (lights_.size() > capacity) fit(capacity, n_map, n_cube, n_plain);
    if (most_cascades > 1 && lights_.size() == std::size_t(n_map + n_cube + n_plain))
        most_cascades = 1;  // fit() dropped the cascades
    block_.config = glm::ivec4(n_map, n_cube, n_plain, n_map + n_cube + n_plain);
    block_.shadow_config =
        glm::ivec4(int(shadows.filter), shadows.radius, shadows.poisson_samples, most_cascades);
    block_.ambient = glm::vec4(ambient, 0, 0, 0);
    // View depth = -(view · p).z: minus the view matrix's third row.
    const glm::mat4& v = frame.view;
    block_.view_depth = -glm::vec4(v[0][2], v[1][2], v[2][2], v[3][2]);
    // Through GL rather than the mapping: the last frame's draws may still read the buffers,
    // and glNamedBufferSubData orders the update after them (allowed on a persistent mapping;
    // the pool creates buffers with GL_DYNAMIC_STORAGE_BIT).
    glNamedBufferSubData(block_buffer_, 0, sizeof block_, &block_);
    if (!lights_.empty())
        glNamedBufferSubData(light_buffer_, 0, GLsizeiptr(lights_.size() * sizeof(LightDataStd430)),
                             lights_.data());
}

void LightBlock::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, block_buffer_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLightBufferBinding, light_buffer_);
    glBindTextureUnit(kShadowMapUnit, map_texture_);
    glBindTextureUnit(kShadowCubeUnit, cube_texture_);
    glBindSampler(kShadowMapUnit, compare_sampler_.id());
    glBindSampler(kShadowCubeUnit, compare_sampler_.id());
}

void LightBlock::unbind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, kLightBlockBinding, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLightBufferBinding, 0);
    for (GLuint unit : {kShadowMapUnit, kShadowCubeUnit}) {
        glBindTextureUnit(unit, 0);
        glBindSampler(unit, 0);
    }
}

}  // namespace facet::passes
