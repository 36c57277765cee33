#include "graph/runtime/gl_limits.h"

#include <algorithm>

#include "core/gl/gl.h"

namespace facet::graph {

namespace {

int get_int(GLenum name) {
    GLint v = 0;
    glGetIntegerv(name, &v);
    return int(v);
}

GlLimits query() {
    GlLimits l;
    l.max_texture_size = get_int(GL_MAX_TEXTURE_SIZE);
    l.max_array_layers = get_int(GL_MAX_ARRAY_TEXTURE_LAYERS);
    const int samples = get_int(GL_MAX_SAMPLES);
    l.max_color_samples = std::min(samples, get_int(GL_MAX_COLOR_TEXTURE_SAMPLES));
    l.max_depth_samples = std::min(samples, get_int(GL_MAX_DEPTH_TEXTURE_SAMPLES));
    return l;
}

}  // namespace

const GlLimits& gl_limits() {
    static const GlLimits limits = query();
    return limits;
}

std::string check_gl_limits(const ResolvedDesc& d, const std::string& label, const GlLimits& l) {
    if (d.buffer) return "";  // a buffer's bytes are bounded by the compiler (kMaxBufferBytes)
    const std::string name = "resource '" + label + "'";
    if (d.width > l.max_texture_size || d.height > l.max_texture_size)
        return name + " is " + std::to_string(d.width) + "x" + std::to_string(d.height) +
               ", larger than this GL's GL_MAX_TEXTURE_SIZE (" +
               std::to_string(l.max_texture_size) + ")";
    if (d.layers > 1 && d.layers > l.max_array_layers)
        return name + " has " + std::to_string(d.layers) +
               " layers, more than this GL's GL_MAX_ARRAY_TEXTURE_LAYERS (" +
               std::to_string(l.max_array_layers) + ")";
    if (d.samples > 1) {
        const bool depth = is_depth(d.format);
        const int max = depth ? l.max_depth_samples : l.max_color_samples;
        if (d.samples > max)
            return name + " has " + std::to_string(d.samples) + " samples, more than this GL's " +
                   (depth ? "GL_MAX_DEPTH_TEXTURE_SAMPLES" : "GL_MAX_COLOR_TEXTURE_SAMPLES") +
                   " (" + std::to_string(max) + ")";
    }
    return {};
}

}  // namespace facet::graph
