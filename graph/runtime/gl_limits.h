#pragma once
// The GL implementation's limits on textures, checked before a plan's textures are created: the
// compiler's own bounds (16384 per side, 1/2/4/8 samples, 2048 layers) are the same for every
// machine, but a driver may allow less (llvmpipe: 4 samples). A texture over the limit would be
// a GL error and a black frame; refusing it names the resource and the limit instead.
#include <stdexcept>
#include <string>

#include "graph/resource.h"

namespace facet::graph {

// What Executor::set_plan throws for such a texture: bad input (exit 2), not a runtime failure.
struct GlLimitError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct GlLimits {
    int max_texture_size = 0;   // GL_MAX_TEXTURE_SIZE (width and height)
    int max_array_layers = 0;   // GL_MAX_ARRAY_TEXTURE_LAYERS
    int max_color_samples = 0;  // min(GL_MAX_SAMPLES, GL_MAX_COLOR_TEXTURE_SAMPLES)
    int max_depth_samples = 0;  // min(GL_MAX_SAMPLES, GL_MAX_DEPTH_TEXTURE_SAMPLES)
};

// Queried from the current context once and cached (limits do not change within a process).
const GlLimits& gl_limits();

// "" when a texture of `d` fits `limits`; otherwise why not, naming `label`, e.g.
// "resource 'hdr' is 20000x720, larger than this GL's GL_MAX_TEXTURE_SIZE (16384)".
std::string check_gl_limits(const ResolvedDesc& d, const std::string& label,
                            const GlLimits& limits);

}  // namespace facet::graph
