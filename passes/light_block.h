#pragma once
// The directional lights of a frame as shaders/common/lights.glsl declares them (std140,
// binding 3), plus the shadow maps bound to units 8.. with a comparison sampler. Shared by
// PBRForward and DebugView. Built once per frame into a buffer created at prepare time.
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/objects.h"
#include "graph/pass.h"

namespace facet::passes {

inline constexpr int kMaxLights = 8;        // FACET_MAX_LIGHTS
inline constexpr GLuint kLightBlockBinding = 3;
inline constexpr GLuint kShadowMapUnit = graph::PassContext::kFirstInputUnit;  // u_shadow_maps[0]

enum class ShadowFilter { Hard = 0, Pcf = 1, Poisson = 2 };

struct LightDataStd140 {
    glm::vec4 direction;
    glm::vec4 radiance;
    glm::mat4 shadow_matrix;
    glm::vec4 shadow_params;
};
struct LightBlockStd140 {
    glm::ivec4 config;  // count, filter, radius, poisson samples
    glm::vec4 ambient;
    LightDataStd140 lights[kMaxLights];
};
static_assert(sizeof(LightDataStd140) == 112);
static_assert(sizeof(LightBlockStd140) == 32 + 112 * kMaxLights);

struct ShadowSettings {
    ShadowFilter filter = ShadowFilter::Pcf;
    int radius = 1;
    int poisson_samples = 16;
};

class LightBlock {
public:
    // GL objects (buffer, comparison sampler). Call from prepare().
    void create(std::string_view label);
    // Fills the block from the scene's lights and the frame's shadow views. A light uses its
    // shadow map only when the map is one of `maps` (the pass's `shadow_maps` input): a disabled
    // or culled ShadowDepth leaves stale ShadowViews behind that must not be used.
    void update(const graph::FrameData& frame, const std::vector<graph::TextureView>& maps,
                const ShadowSettings& shadows, float ambient, bool shadows_enabled = true);
    // Binds the block and the shadow maps (with the comparison sampler) for drawing.
    void bind() const;
    void unbind() const;
    const LightBlockStd140& data() const { return data_; }
    // Texture of the shadow map used for light i (0 if none).
    GLuint shadow_texture(int i) const { return textures_[std::size_t(i)]; }

private:
    gl::Buffer buffer_;
    gl::Sampler compare_sampler_;
    LightBlockStd140 data_{};
    std::array<GLuint, kMaxLights> textures_{};
};

}  // namespace facet::passes
