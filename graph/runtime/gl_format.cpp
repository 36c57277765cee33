#include "graph/runtime/gl_format.h"

#include <algorithm>

namespace facet::graph {

GlFormat gl_format(Format f) {
    switch (f) {
    case Format::RGBA8:
        return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4};
    case Format::SRGBA8:
        return {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE, 4};
    case Format::RGBA16F:
        return {GL_RGBA16F, GL_RGBA, GL_FLOAT, 4};
    case Format::RGBA32F:
        return {GL_RGBA32F, GL_RGBA, GL_FLOAT, 4};
    case Format::RG16F:
        return {GL_RG16F, GL_RG, GL_FLOAT, 2};
    case Format::R32F:
        return {GL_R32F, GL_RED, GL_FLOAT, 1};
    case Format::R8:
        return {GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1};
    case Format::Depth32F:
        return {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 1};
    case Format::Depth24:
        return {GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, 1};
    }
    return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4};
}

GLenum texture_target(const ResolvedDesc& d) {
    if (d.samples > 1)
        return d.layers > 1 ? GL_TEXTURE_2D_MULTISAMPLE_ARRAY : GL_TEXTURE_2D_MULTISAMPLE;
    if (d.cube) return d.array || d.layers > 6 ? GL_TEXTURE_CUBE_MAP_ARRAY : GL_TEXTURE_CUBE_MAP;
    return d.layers > 1 || d.array ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
}

gl::Texture create_texture(const ResolvedDesc& d, std::string_view label) {
    const GLenum target = texture_target(d);
    gl::Texture tex(target, label);
    const GLenum internal = gl_format(d.format).internal_format;
    switch (target) {
    case GL_TEXTURE_2D:
    case GL_TEXTURE_CUBE_MAP:
        glTextureStorage2D(tex.id(), std::max(1, d.mips), internal, d.width, d.height);
        break;
    case GL_TEXTURE_2D_ARRAY:
    case GL_TEXTURE_CUBE_MAP_ARRAY:
        glTextureStorage3D(tex.id(), std::max(1, d.mips), internal, d.width, d.height, d.layers);
        break;
    case GL_TEXTURE_2D_MULTISAMPLE:
        glTextureStorage2DMultisample(tex.id(), d.samples, internal, d.width, d.height, GL_TRUE);
        break;
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
        glTextureStorage3DMultisample(tex.id(), d.samples, internal, d.width, d.height, d.layers,
                                      GL_TRUE);
        break;
    }
    if (d.samples == 1) {
        glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER,
                            d.mips > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        if (d.cube) glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    }
    return tex;
}

}  // namespace facet::graph
