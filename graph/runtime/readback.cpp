#include "graph/runtime/readback.h"

#include <algorithm>
#include <stdexcept>

#include "core/gl/objects.h"
#include "graph/runtime/gl_format.h"

namespace facet::graph {
namespace {

// Keeps GL_PACK_ALIGNMENT at 1 (rows of r8 data need not be 4-byte aligned) while reading.
struct PackAlignment {
    GLint saved = 4;
    PackAlignment() {
        glGetIntegerv(GL_PACK_ALIGNMENT, &saved);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
    }
    ~PackAlignment() { glPixelStorei(GL_PACK_ALIGNMENT, saved); }
};

Image make_image(int w, int h, int channels, bool is_float) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = channels;
    img.is_float = is_float;
    const std::size_t n = img.pixel_count() * std::size_t(channels);
    if (is_float)
        img.f32.assign(n, 0.0f);
    else
        img.u8.assign(n, 0);
    return img;
}

// Resolves `layer` of a multisampled texture into a new single-sample 2D texture.
gl::Texture resolve(const TextureView& view, int layer) {
    ResolvedDesc d = view.desc;
    d.samples = 1;
    d.layers = 1;
    gl::Texture out = create_texture(d, "readback/resolve");
    gl::Framebuffer src("readback/resolve src"), dst("readback/resolve dst");
    const bool depth = is_depth(d.format);
    const GLenum point = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
    if (view.desc.layers > 1)
        glNamedFramebufferTextureLayer(src.id(), point, view.texture, 0, layer);
    else
        glNamedFramebufferTexture(src.id(), point, view.texture, 0);
    glNamedFramebufferTexture(dst.id(), point, out.id(), 0);
    if (!depth) {
        glNamedFramebufferReadBuffer(src.id(), GL_COLOR_ATTACHMENT0);
        glNamedFramebufferDrawBuffer(dst.id(), GL_COLOR_ATTACHMENT0);
    } else {
        glNamedFramebufferReadBuffer(src.id(), GL_NONE);
        glNamedFramebufferDrawBuffer(dst.id(), GL_NONE);
    }
    // A raw copy: no sRGB conversion on the way.
    const GLboolean srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glBlitNamedFramebuffer(src.id(), dst.id(), 0, 0, d.width, d.height, 0, 0, d.width, d.height,
                           depth ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (srgb) glEnable(GL_FRAMEBUFFER_SRGB);
    return out;
}

}  // namespace

Image read_texture_raw(const TextureView& view, int layer) {
    const ResolvedDesc& d = view.desc;
    if (layer < 0 || layer >= d.layers)
        throw std::out_of_range("read back: layer " + std::to_string(layer) +
                                " of a texture with " + std::to_string(d.layers) + " layers");
    PackAlignment pack;
    const GlFormat f = gl_format(d.format);
    const bool depth = is_depth(d.format);
    const bool u8 = f.pixel_type == GL_UNSIGNED_BYTE;

    if (view.texture == 0) {  // the default framebuffer
        Image img = make_image(d.width, d.height, 4, false);
        GLint read_fb = 0;
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_UNSIGNED_BYTE, img.u8.data());
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fb));
        flip_vertical(img);
        return img;
    }

    GLuint tex = view.texture;
    int z = layer + std::max(view.layer, 0);  // an array element's layers start at view.layer
    gl::Texture resolved;
    if (d.samples > 1) {
        resolved = resolve(view, layer);
        tex = resolved.id();
        z = 0;
    }
    const int channels = depth ? 1 : 4;
    Image img = make_image(d.width, d.height, channels, !u8 || depth);
    const GLenum format = depth ? GL_DEPTH_COMPONENT : GL_RGBA;
    const GLenum type = img.is_float ? GL_FLOAT : GL_UNSIGNED_BYTE;
    const std::size_t bytes = img.is_float ? img.f32.size() * sizeof(float) : img.u8.size();
    void* data =
        img.is_float ? static_cast<void*>(img.f32.data()) : static_cast<void*>(img.u8.data());
    // A mip level reads at its own size (d is that level's description).
    glGetTextureSubImage(tex, d.samples > 1 ? 0 : view.level, 0, 0, z, d.width, d.height, 1, format,
                         type, GLsizei(bytes), data);
    flip_vertical(img);
    return img;
}

Image to_float_rgba(const Image& raw) {
    if (raw.is_float && raw.channels == 4) return raw;
    Image out = make_image(raw.width, raw.height, 4, true);
    for (std::size_t i = 0; i < raw.pixel_count(); ++i) {
        float* o = &out.f32[i * 4];
        if (raw.is_float) {  // depth
            const float v = raw.f32[i * std::size_t(raw.channels)];
            o[0] = o[1] = o[2] = v;
            o[3] = 1.0f;
        } else {
            for (std::size_t c = 0; c < 4; ++c)
                o[c] = c < std::size_t(raw.channels)
                           ? float(raw.u8[i * std::size_t(raw.channels) + c]) / 255.0f
                           : (c == 3 ? 1.0f : 0.0f);
        }
    }
    return out;
}

}  // namespace facet::graph
