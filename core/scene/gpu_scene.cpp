// Scene upload: one interleaved vertex buffer (plus one of vertex colours for the meshes that
// have them) and one 32-bit index buffer for all meshes,
// immutable mipmapped textures (sRGB formats for colour), and all materials in one UBO.
#include "core/scene/gpu_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <tuple>

#include "core/gl/debug.h"
#include "core/log.h"

namespace facet {
namespace {

constexpr GLenum kMaxAnisotropy = 0x84FE;     // GL_TEXTURE_MAX_ANISOTROPY(_EXT)
constexpr GLenum kMaxMaxAnisotropy = 0x84FF;  // GL_MAX_TEXTURE_MAX_ANISOTROPY(_EXT)

bool has_extension(const char* name) {
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
        const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e && std::strcmp(e, name) == 0) return true;
    }
    return false;
}

int mip_levels(int w, int h) {
    int levels = 1;
    for (int m = std::max(w, h); m > 1; m >>= 1)
        ++levels;
    return levels;
}

void set_uv_xform(glm::vec4* xform, int slot, const TextureSlot& ts) {
    const glm::mat3& m = ts.uv_transform;  // column-major: m[col][row]
    xform[2 * slot] = glm::vec4(m[0][0], m[1][0], m[2][0], 0.0f);
    xform[2 * slot + 1] = glm::vec4(m[0][1], m[1][1], m[2][1], 0.0f);
}

// The layer slots in unit order (kFirstLayerUnit + i; common/layers.glsl agrees).
std::array<const TextureSlot*, kLayerUnitCount> layer_slots(const Material& m) {
    return {&m.specular_texture,
            &m.specular_color_texture,
            &m.clearcoat_texture,
            &m.clearcoat_roughness_texture,
            &m.clearcoat_normal_texture,
            &m.sheen_color_texture,
            &m.sheen_roughness_texture,
            &m.transmission_texture,
            &m.thickness_texture,
            &m.iridescence_texture,
            &m.iridescence_thickness_texture,
            &m.anisotropy_texture};
}

gl::Texture upload_texture(const TextureData& td, std::size_t index, float anisotropy) {
    const Image& img = td.image;
    std::string label = log::format("Scene/texture{} {}", index, td.source);
    if (label.size() > 200) label = label.substr(0, 200);
    gl::Texture tex(GL_TEXTURE_2D, label);
    if (img.empty() || img.channels < 1 || img.channels > 4) return tex;
    // Pixels released after an earlier upload (GpuScene(scene, ReleasePixels)) read as absent.
    const std::size_t values = img.pixel_count() * std::size_t(img.channels);
    if ((img.is_float ? img.f32.size() : img.u8.size()) < values) return tex;

    GLenum internal = GL_RGBA8, format = GL_RGBA, type = GL_UNSIGNED_BYTE;
    const void* pixels = nullptr;
    std::vector<std::uint8_t> expanded;
    bool gray = false;
    if (img.is_float) {
        static const GLenum kFloat[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
        static const GLenum kFmt[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
        internal = kFloat[img.channels - 1];
        format = kFmt[img.channels - 1];
        type = GL_FLOAT;
        pixels = img.f32.data();
        gray = img.channels <= 2;
    } else if (td.srgb && img.channels <= 2) {
        // There is no core 1- or 2-channel sRGB format: expand grey (+alpha) to RGB(A).
        const int out_c = img.channels == 1 ? 3 : 4;
        expanded.resize(img.pixel_count() * std::size_t(out_c));
        for (std::size_t i = 0; i < img.pixel_count(); ++i) {
            const std::uint8_t g = img.u8[i * std::size_t(img.channels)];
            expanded[i * std::size_t(out_c)] = expanded[i * std::size_t(out_c) + 1] =
                expanded[i * std::size_t(out_c) + 2] = g;
            if (out_c == 4) expanded[i * 4 + 3] = img.u8[i * 2 + 1];
        }
        internal = out_c == 3 ? GL_SRGB8 : GL_SRGB8_ALPHA8;
        format = out_c == 3 ? GL_RGB : GL_RGBA;
        pixels = expanded.data();
    } else {
        static const GLenum kLin[] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
        static const GLenum kSrgb[] = {GL_R8, GL_RG8, GL_SRGB8, GL_SRGB8_ALPHA8};
        static const GLenum kFmt[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
        internal = td.srgb ? kSrgb[img.channels - 1] : kLin[img.channels - 1];
        format = kFmt[img.channels - 1];
        pixels = img.u8.data();
        gray = img.channels <= 2;
    }
    glTextureStorage2D(tex.id(), mip_levels(img.width, img.height), internal, img.width,
                       img.height);
    GLint old_align = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &old_align);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(tex.id(), 0, 0, 0, img.width, img.height, format, type, pixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, old_align);
    glGenerateTextureMipmap(tex.id());
    if (gray) {
        // Grey maps read the same value from any channel (a grey image used as a packed map,
        // or sampled .rgb), alpha from the second channel if present.
        const GLint swizzle[4] = {GL_RED, GL_RED, GL_RED, img.channels == 2 ? GL_GREEN : GL_ONE};
        glTextureParameteriv(tex.id(), GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (anisotropy > 1.0f) glTextureParameterf(tex.id(), kMaxAnisotropy, anisotropy);
    return tex;
}

gl::Texture solid_texture(const char* label, const std::uint8_t rgba[4]) {
    gl::Texture tex(GL_TEXTURE_2D, label);
    glTextureStorage2D(tex.id(), 1, GL_RGBA8, 1, 1);
    glTextureSubImage2D(tex.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return tex;
}

struct SamplerKeyLess {
    static auto tie(const std::pair<int, TextureSampler>& k) {
        return std::tuple{k.first, k.second.wrap_s, k.second.wrap_t, k.second.mag_filter,
                          k.second.min_filter};
    }
    bool operator()(const std::pair<int, TextureSampler>& a,
                    const std::pair<int, TextureSampler>& b) const {
        return tie(a) < tie(b);
    }
};

GLenum gl_wrap(TextureWrap w) {
    switch (w) {
    case TextureWrap::ClampToEdge:
        return GL_CLAMP_TO_EDGE;
    case TextureWrap::MirroredRepeat:
        return GL_MIRRORED_REPEAT;
    case TextureWrap::Repeat:
        break;
    }
    return GL_REPEAT;
}

GLenum gl_filter(TextureFilter f, GLenum fallback) {
    switch (f) {
    case TextureFilter::Nearest:
        return GL_NEAREST;
    case TextureFilter::Linear:
        return GL_LINEAR;
    case TextureFilter::NearestMipmapNearest:
        return GL_NEAREST_MIPMAP_NEAREST;
    case TextureFilter::LinearMipmapNearest:
        return GL_LINEAR_MIPMAP_NEAREST;
    case TextureFilter::NearestMipmapLinear:
        return GL_NEAREST_MIPMAP_LINEAR;
    case TextureFilter::LinearMipmapLinear:
        return GL_LINEAR_MIPMAP_LINEAR;
    case TextureFilter::Default:
        break;
    }
    return fallback;
}

const char* wrap_name(TextureWrap w) {
    return w == TextureWrap::ClampToEdge      ? "clamp"
           : w == TextureWrap::MirroredRepeat ? "mirror"
                                              : "repeat";
}

std::string describe_sampler(const TextureSampler& s) {
    std::string out = log::format("{} {}", wrap_name(s.wrap_s), wrap_name(s.wrap_t));
    if (s.mag_filter == TextureFilter::Nearest) out += " nearest";
    return out;
}

// Wrap modes, filters and anisotropy (sampler_anisotropy) of a slot's sampler.
void apply_sampler(GLuint tex, const TextureSampler& s, float anisotropy) {
    glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GLint(gl_wrap(s.wrap_s)));
    glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GLint(gl_wrap(s.wrap_t)));
    glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GLint(gl_filter(s.mag_filter, GL_LINEAR)));
    glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER,
                        GLint(gl_filter(s.min_filter, GL_LINEAR_MIPMAP_LINEAR)));
    if (anisotropy > 1.0f)
        glTextureParameterf(tex, kMaxAnisotropy, sampler_anisotropy(s, anisotropy));
}

int alpha_rank(AlphaMode m) {
    return m == AlphaMode::Opaque ? 0 : m == AlphaMode::Mask ? 1 : 2;
}

// Texture unit 1 reads the packed metallic-roughness map, or the specular-glossiness map of a
// specular-glossiness material (which has no metallic-roughness map): the units 0-6 stay as
// they are, and unit 7 is PBRForward's (its visibility array).
const TextureSlot& unit1_slot(const Material& m) {
    return m.shading == ShadingModel::SpecularGlossiness ? m.specular_glossiness
                                                         : m.metallic_roughness;
}

void sort_draws(std::vector<DrawItem>& draws) {
    std::stable_sort(draws.begin(), draws.end(), [](const DrawItem& a, const DrawItem& b) {
        const int ra = alpha_rank(a.alpha_mode), rb = alpha_rank(b.alpha_mode);
        if (ra != rb) return ra < rb;
        return ra < 2 && a.material < b.material;  // blended items keep scene order
    });
}

}  // namespace

float anisotropy_limit() {
    const char* env = std::getenv("FACET_MAX_ANISOTROPY");
    if (!env || !*env) return 16.0f;
    char* end = nullptr;
    const float v = std::strtof(env, &end);
    if (end == env || *end != '\0' || !(v >= 1.0f && v <= 16.0f)) {
        static bool warned = false;
        if (!warned)
            log::warn("FACET_MAX_ANISOTROPY={}: expected a number from 1 to 16; using 16", env);
        warned = true;
        return 16.0f;
    }
    return v;
}

float sampler_anisotropy(const TextureSampler& s, float max_anisotropy) {
    const GLenum mag = gl_filter(s.mag_filter, GL_LINEAR);
    const GLenum min = gl_filter(s.min_filter, GL_LINEAR_MIPMAP_LINEAR);
    const bool footprint =
        mag == GL_LINEAR && (min == GL_LINEAR_MIPMAP_LINEAR || min == GL_NEAREST_MIPMAP_LINEAR ||
                             min == GL_LINEAR_MIPMAP_NEAREST);
    return footprint ? std::max(max_anisotropy, 1.0f) : 1.0f;
}

GpuMaterial make_gpu_material(const Material& m) {
    GpuMaterial g{};
    g.base_color_factor = m.base_color_factor;
    g.emissive = glm::vec4(m.emissive_factor * m.emissive_strength, m.emissive_strength);
    g.params =
        glm::vec4(m.metallic_factor, m.roughness_factor, m.normal_scale, m.occlusion_strength);
    g.alpha = glm::vec4(float(alpha_rank(m.alpha_mode)), m.alpha_cutoff,
                        m.double_sided ? 1.0f : 0.0f, float(int(m.shading)));
    g.specular_glossiness = glm::vec4(m.specular_factor, m.glossiness_factor);
    const TextureSlot* slots[7] = {&m.base_color, &unit1_slot(m), &m.metallic, &m.roughness,
                                   &m.normal,     &m.occlusion,   &m.emissive};
    for (int i = 0; i < 7; ++i) {
        const int has = slots[i]->valid() ? 1 : 0;
        const float uv = float(std::clamp(slots[i]->uv_set, 0, 1));
        if (i < 4) {
            g.has0[i] = has;
            g.uv_sets0[i] = uv;
        } else {
            g.has1[i - 4] = has;
            g.uv_sets1[i - 4] = uv;
        }
        set_uv_xform(g.uv_xform, i, *slots[i]);
    }
    g.channels = glm::ivec4(std::clamp(m.metallic_channel, 0, 3),
                            std::clamp(m.roughness_channel, 0, 3), 0, 0);
    g.layer_specular = glm::vec4(m.specular_color, m.specular_strength);
    g.layer_clearcoat =
        glm::vec4(m.clearcoat_factor, m.clearcoat_roughness, m.clearcoat_normal_scale, m.ior);
    g.layer_sheen = glm::vec4(m.sheen_color, m.sheen_roughness);
    const auto layers = layer_slots(m);
    for (int i = 0; i < int(layers.size()); ++i) {
        const int has = layers[std::size_t(i)]->valid() ? 1 : 0;
        const float uv = float(std::clamp(layers[std::size_t(i)]->uv_set, 0, 1));
        if (i < 4) {
            g.has2[i] = has;
            g.uv_sets2[i] = uv;
        } else if (i < 8) {
            g.has3[i - 4] = has;
            g.uv_sets3[i - 4] = uv;
        } else {
            g.has4[i - 8] = has;
            g.uv_sets4[i - 8] = uv;
        }
        // Slots 7 (transmission), 8 (thickness), 9 and 10 (iridescence) and 11 (anisotropy)
        // continue in layer_uv_xform2.
        if (i < 7)
            set_uv_xform(g.layer_uv_xform, i, *layers[std::size_t(i)]);
        else
            set_uv_xform(g.layer_uv_xform2, i - 7, *layers[std::size_t(i)]);
    }
    // Slot 7 sits in has3.w / uv_sets3.w (the loop above put it there).
    g.layer_transmission =
        glm::vec4(m.transmission_factor, m.thickness_factor,
                  std::isfinite(m.attenuation_distance) ? m.attenuation_distance : 0.0f, 0.0f);
    g.layer_attenuation = glm::vec4(m.attenuation_color, 0.0f);
    g.layer_iridescence = glm::vec4(m.iridescence_factor, m.iridescence_ior,
                                    m.iridescence_thickness_min, m.iridescence_thickness_max);
    g.layer_anisotropy = glm::vec4(m.anisotropy_strength, std::cos(m.anisotropy_rotation),
                                   std::sin(m.anisotropy_rotation), 0.0f);
    return g;
}

std::vector<bool> cpu_textures(const Scene& scene) {
    std::vector<bool> keep(scene.textures.size(), false);
    for (const Material& m : scene.materials)
        if (m.alpha_mode == AlphaMode::Mask && m.base_color.texture >= 0 &&
            std::size_t(m.base_color.texture) < keep.size())
            keep[std::size_t(m.base_color.texture)] = true;
    return keep;
}

GpuScene::GpuScene(const Scene& scene) {
    upload(scene, nullptr);
}

GpuScene::GpuScene(Scene& scene, ReleasePixels) {
    upload(scene, &scene);
}

void GpuScene::upload(const Scene& scene, Scene* release) {
    gl::DebugGroup group("GpuScene upload");
    // Geometry: meshes back to back; indices stay mesh-local, base_vertex offsets them.
    // Meshes with vertex colours come first, so their vertices are 0..colored_vertices-1 and a
    // colour buffer of just those vertices lines up with base_vertex (one binding for all).
    auto has_colors = [&](std::size_t i) {
        const MeshData& m = scene.meshes[i];
        return !m.colors.empty() && m.colors.size() == m.vertices.size();
    };
    std::vector<GLint> base_vertex(scene.meshes.size());
    std::vector<GLsizeiptr> index_offset(scene.meshes.size());
    std::size_t nv = 0, ni = 0, colored_vertices = 0;
    for (const bool colored : {true, false}) {
        for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
            if (has_colors(i) != colored) continue;
            base_vertex[i] = GLint(nv);
            nv += scene.meshes[i].vertices.size();
        }
        if (colored) colored_vertices = nv;
    }
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        index_offset[i] = GLsizeiptr(ni * sizeof(std::uint32_t));
        ni += scene.meshes[i].indices.size();
    }
    vertices_ =
        gl::Buffer("Scene/vertices", GLsizeiptr(std::max<std::size_t>(nv, 1) * sizeof(Vertex)),
                   nullptr, GL_DYNAMIC_STORAGE_BIT);
    colors_ = gl::Buffer("Scene/vertex colors",
                         GLsizeiptr(std::max<std::size_t>(colored_vertices, 1) * sizeof(glm::vec4)),
                         nullptr, GL_DYNAMIC_STORAGE_BIT);
    indices_ = gl::Buffer("Scene/indices",
                          GLsizeiptr(std::max<std::size_t>(ni, 1) * sizeof(std::uint32_t)), nullptr,
                          GL_DYNAMIC_STORAGE_BIT);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const MeshData& m = scene.meshes[i];
        if (!m.vertices.empty())
            glNamedBufferSubData(vertices_.id(),
                                 GLintptr(base_vertex[i]) * GLintptr(sizeof(Vertex)),
                                 GLsizeiptr(m.vertices.size() * sizeof(Vertex)), m.vertices.data());
        if (has_colors(i))
            glNamedBufferSubData(colors_.id(),
                                 GLintptr(base_vertex[i]) * GLintptr(sizeof(glm::vec4)),
                                 GLsizeiptr(m.colors.size() * sizeof(glm::vec4)), m.colors.data());
        if (!m.indices.empty())
            glNamedBufferSubData(indices_.id(), index_offset[i],
                                 GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)),
                                 m.indices.data());
    }
    vao_ = gl::VertexArray("Scene/vao");
    const GLuint vao = vao_.id();
    glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, indices_.id());
    struct Attr {
        GLuint location;
        GLint size;
        std::size_t offset;
    };
    const Attr attrs[] = {{0, 3, offsetof(Vertex, position)},
                          {1, 3, offsetof(Vertex, normal)},
                          {2, 2, offsetof(Vertex, uv0)},
                          {3, 2, offsetof(Vertex, uv1)},
                          {4, 4, offsetof(Vertex, tangent)}};
    for (const auto& a : attrs) {
        glEnableVertexArrayAttrib(vao, a.location);
        glVertexArrayAttribFormat(vao, a.location, a.size, GL_FLOAT, GL_FALSE, GLuint(a.offset));
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
    // Enabled per draw (GpuScene::draw) for meshes that have colours.
    glVertexArrayVertexBuffer(vao, 1, colors_.id(), 0, sizeof(glm::vec4));
    glVertexArrayAttribFormat(vao, kColorAttribLocation, 4, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, kColorAttribLocation, 1);
    glDisableVertexArrayAttrib(vao, kColorAttribLocation);

    // Textures.
    if (has_extension("GL_ARB_texture_filter_anisotropic") ||
        has_extension("GL_EXT_texture_filter_anisotropic")) {
        GLfloat max_aniso = 1.0f;
        glGetFloatv(kMaxMaxAnisotropy, &max_aniso);
        anisotropy_ = std::min(std::clamp(max_aniso, 1.0f, 16.0f), anisotropy_limit());
    }
    applied_anisotropy_ = anisotropy_;
    textures_.reserve(scene.textures.size());
    const std::vector<bool> keep = release ? cpu_textures(scene) : std::vector<bool>();
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        textures_.push_back(upload_texture(scene.textures[i], i, anisotropy_));
        if (release && !keep[i]) {
            // The GL copy is complete (glTextureSubImage2D copies before it returns): the decoded
            // pixels can go now, before the next map is uploaded.
            Image& img = release->textures[i].image;
            std::vector<std::uint8_t>().swap(img.u8);
            std::vector<float>().swap(img.f32);
        }
    }
    const std::uint8_t white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
    white_ = solid_texture("Scene/fallback white", white);
    flat_normal_ = solid_texture("Scene/fallback flat normal", flat);

    // Materials: one UBO, each at a multiple of the offset alignment.
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &ubo_align_);
    ubo_align_ = std::max<GLint>(ubo_align_, 16);
    const GLint stride =
        GLint((sizeof(GpuMaterial) + std::size_t(ubo_align_) - 1) / std::size_t(ubo_align_)) *
        ubo_align_;
    ubo_align_ = stride;
    // A slot with its own sampler reads through a view of the texture with that state.
    std::map<std::pair<int, TextureSampler>, std::size_t, SamplerKeyLess> view_index;
    auto slot_texture = [&](const TextureSlot& ts, auto& index) -> GLuint {
        if (ts.texture < 0 || std::size_t(ts.texture) >= textures_.size() ||
            !textures_[std::size_t(ts.texture)])
            return 0;
        const gl::Texture& base = textures_[std::size_t(ts.texture)];
        if (ts.sampler.is_default()) return base.id();
        const auto key = std::pair{ts.texture, ts.sampler};
        auto it = index.find(key);
        if (it == index.end()) {
            gl::Texture view =
                gl::Texture::view_of(base, log::format("Scene/texture {} ({})", ts.texture,
                                                       describe_sampler(ts.sampler)));
            apply_sampler(view.id(), ts.sampler, anisotropy_);
            it = index.emplace(key, sampler_views_.size()).first;
            sampler_views_.push_back(std::move(view));
            sampler_view_samplers_.push_back(ts.sampler);
        }
        return sampler_views_[it->second].id();
    };
    std::vector<Material> mats = scene.materials;
    if (mats.empty()) mats.push_back(Material{"default"});
    std::vector<std::uint8_t> ubo(mats.size() * std::size_t(stride), 0);
    for (std::size_t i = 0; i < mats.size(); ++i) {
        Material m = mats[i];
        // A slot pointing at a texture that failed to upload reads as absent.
        for (TextureSlot* ts : {&m.base_color,
                                &m.metallic_roughness,
                                &m.metallic,
                                &m.roughness,
                                &m.normal,
                                &m.occlusion,
                                &m.emissive,
                                &m.specular_glossiness,
                                &m.specular_texture,
                                &m.specular_color_texture,
                                &m.clearcoat_texture,
                                &m.clearcoat_roughness_texture,
                                &m.clearcoat_normal_texture,
                                &m.sheen_color_texture,
                                &m.sheen_roughness_texture,
                                &m.transmission_texture,
                                &m.thickness_texture,
                                &m.iridescence_texture,
                                &m.iridescence_thickness_texture,
                                &m.anisotropy_texture})
            if (ts->texture >= int(textures_.size())) ts->texture = -1;
        const GpuMaterial g = make_gpu_material(m);
        materials_.push_back(g);
        std::memcpy(ubo.data() + i * std::size_t(stride), &g, sizeof(g));
        std::vector<GLuint>& units = material_textures_.emplace_back();
        const Material& cm = m;  // one element type for the list below
        for (const TextureSlot* ts : {&cm.base_color, &unit1_slot(cm), &cm.metallic, &cm.roughness,
                                      &cm.normal, &cm.occlusion, &cm.emissive})
            units.push_back(slot_texture(*ts, view_index));
        std::vector<GLuint>& layer_units = layer_textures_.emplace_back();
        bool any_layer = false;
        for (const TextureSlot* ts : layer_slots(cm))
            any_layer = any_layer || ts->valid();
        if (any_layer)
            for (const TextureSlot* ts : layer_slots(cm))
                layer_units.push_back(slot_texture(*ts, view_index));
    }
    // Dynamic storage: the panel edits factors in place (update_material).
    material_ubo_ =
        gl::Buffer("Scene/materials", GLsizeiptr(ubo.size()), ubo.data(), GL_DYNAMIC_STORAGE_BIT);
    for (const Material& m : mats)
        material_alpha_.emplace_back(m.alpha_mode, m.double_sided);
    for (const MeshData& m : scene.meshes) {
        mesh_material_.push_back(std::clamp(m.material, 0, int(mats.size()) - 1));
        mesh_variant_materials_.push_back(m.variant_materials);
    }

    // Draw list.
    for (const auto& inst : scene.instances) {
        if (inst.mesh < 0 || std::size_t(inst.mesh) >= scene.meshes.size()) continue;
        const MeshData& mesh = scene.meshes[std::size_t(inst.mesh)];
        if (mesh.indices.empty()) continue;
        DrawItem d;
        d.instance = int(&inst - scene.instances.data());
        d.mesh = inst.mesh;
        d.material = std::clamp(mesh.material, 0, int(mats.size()) - 1);
        d.model = inst.transform;
        const glm::mat3 m3(inst.transform);
        const float det = glm::determinant(m3);
        d.normal_matrix = std::abs(det) > 0.0f && std::isfinite(det)
                              ? glm::transpose(glm::inverse(m3))
                              : glm::mat3(1.0f);
        d.mirrored = det < 0.0f;
        d.vertex_colors = has_colors(std::size_t(inst.mesh));
        d.index_count = GLsizei(mesh.indices.size());
        d.index_offset_bytes = index_offset[std::size_t(inst.mesh)];
        d.base_vertex = base_vertex[std::size_t(inst.mesh)];
        const Material& mat = mats[std::size_t(d.material)];
        d.alpha_mode = mat.alpha_mode;
        d.double_sided = mat.double_sided;
        d.world_bounds = scene.instance_bounds(inst);
        d.world_centroid = glm::vec3(inst.transform * glm::vec4(mesh_centroid(mesh), 1.0f));
        draws_.push_back(d);
    }
    sort_draws(draws_);
    if (scene.variant >= 0) select_variant(scene.variant);
}

void GpuScene::cap_anisotropy(float cap) {
    const float a = std::clamp(cap, 1.0f, anisotropy_);
    if (a == applied_anisotropy_ || anisotropy_ <= 1.0f) return;
    applied_anisotropy_ = a;
    // The same parameters the upload set (upload_texture, apply_sampler), at the capped value.
    for (const auto& t : textures_)
        if (t) glTextureParameterf(t.id(), kMaxAnisotropy, a);
    for (std::size_t i = 0; i < sampler_views_.size(); ++i)
        glTextureParameterf(sampler_views_[i].id(), kMaxAnisotropy,
                            std::max(1.0f, sampler_anisotropy(sampler_view_samplers_[i], a)));
}

void GpuScene::select_variant(int variant) {
    // Back to scene order first, so blended items keep it whatever the previous variant was.
    std::stable_sort(draws_.begin(), draws_.end(),
                     [](const DrawItem& a, const DrawItem& b) { return a.instance < b.instance; });
    for (DrawItem& d : draws_) {
        const std::vector<int>& vm = mesh_variant_materials_[std::size_t(d.mesh)];
        int mat = mesh_material_[std::size_t(d.mesh)];
        if (variant >= 0 && std::size_t(variant) < vm.size() && vm[std::size_t(variant)] >= 0 &&
            std::size_t(vm[std::size_t(variant)]) < material_alpha_.size())
            mat = vm[std::size_t(variant)];
        d.material = mat;
        d.alpha_mode = material_alpha_[std::size_t(mat)].first;
        d.double_sided = material_alpha_[std::size_t(mat)].second;
    }
    sort_draws(draws_);
    variant_ = variant;
}

void GpuScene::update_material(int index, const Material& material) {
    if (index < 0 || std::size_t(index) >= materials_.size()) return;
    GpuMaterial g = make_gpu_material(material);
    // The presence flags stay those of the upload (a slot whose texture failed reads as absent).
    const GpuMaterial& old = materials_[std::size_t(index)];
    g.has0 = old.has0;
    g.has1 = old.has1;
    g.has2 = old.has2;
    g.has3 = old.has3;
    g.has4 = old.has4;
    materials_[std::size_t(index)] = g;
    glNamedBufferSubData(material_ubo_.id(), GLintptr(index) * ubo_align_, sizeof(GpuMaterial), &g);
}

void GpuScene::bind_material(int material) const {
    if (materials_.empty()) return;
    const std::size_t i = std::size_t(std::clamp(material, 0, int(materials_.size()) - 1));
    glBindBufferRange(GL_UNIFORM_BUFFER, kMaterialUboBinding, material_ubo_.id(),
                      GLintptr(i) * ubo_align_, sizeof(GpuMaterial));
    const auto& tex = material_textures_[i];
    for (GLuint unit = 0; unit < tex.size(); ++unit) {
        const GLuint id = tex[unit]             ? tex[unit]
                          : unit == kUnitNormal ? flat_normal_.id()
                                                : white_.id();
        glBindTextureUnit(unit, id);
    }
    // Layer maps only where the material has some: the other draws' programs read none.
    const auto& layers = layer_textures_[i];
    for (std::size_t k = 0; k < layers.size(); ++k) {
        const GLuint unit = kFirstLayerUnit + GLuint(k);
        glBindTextureUnit(unit, layers[k] ? layers[k] : k == 4 ? flat_normal_.id() : white_.id());
    }
}

void GpuScene::draw(const DrawItem& item) const {
    // A mirroring transform (negative determinant, e.g. a node scaled by -1 on one axis) turns
    // counter-clockwise triangles clockwise on screen: without this their front faces would be
    // culled as back faces (NegativeScaleTest), and gl_FrontFacing would lie to double-sided
    // materials. Every pass draws through here, so none of them can forget it.
    glFrontFace(item.mirrored ? GL_CW : GL_CCW);
    // Without an array the attribute reads the current generic value, which is context state
    // (anyone may have changed it since): set white each time, so colourless meshes multiply by 1.
    if (item.vertex_colors) {
        glEnableVertexArrayAttrib(vao_.id(), kColorAttribLocation);
    } else {
        glDisableVertexArrayAttrib(vao_.id(), kColorAttribLocation);
        glVertexAttrib4f(kColorAttribLocation, 1.0f, 1.0f, 1.0f, 1.0f);
    }
    glDrawElementsBaseVertex(GL_TRIANGLES, item.index_count, GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(item.index_offset_bytes),
                             item.base_vertex);
}

}  // namespace facet
