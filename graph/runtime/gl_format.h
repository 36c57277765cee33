#pragma once
// graph::Format → GL: internal format, pixel-transfer format/type, and texture creation for a
// resolved description (2D, 2D multisample, 2D array, 2D multisample array).
#include <string_view>

#include "core/gl/objects.h"
#include "graph/resource.h"

namespace facet::graph {

struct GlFormat {
    GLenum internal_format = 0;  // GL_RGBA16F, GL_DEPTH_COMPONENT32F, ...
    GLenum pixel_format = 0;     // GL_RGBA, GL_RG, GL_RED, GL_DEPTH_COMPONENT (readback/clear)
    GLenum pixel_type = 0;       // GL_UNSIGNED_BYTE for 8-bit formats, GL_FLOAT otherwise
    int channels = 4;
};
GlFormat gl_format(Format f);

// GL_TEXTURE_2D, GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_2D_ARRAY or GL_TEXTURE_2D_MULTISAMPLE_ARRAY.
GLenum texture_target(const ResolvedDesc& d);

// Immutable storage with d.mips levels; single-sample textures get linear filtering (trilinear
// with mips) and clamp-to-edge. Labelled `label`.
gl::Texture create_texture(const ResolvedDesc& d, std::string_view label);

}  // namespace facet::graph
