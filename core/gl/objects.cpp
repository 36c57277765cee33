#include "core/gl/objects.h"

#include <algorithm>

#include "core/gl/debug.h"

namespace facet::gl {
namespace {
LiveCounts g_counts;

std::int64_t& counter(detail::Kind kind) {
    switch (kind) {
    case detail::Kind::Texture:
        return g_counts.textures;
    case detail::Kind::Framebuffer:
        return g_counts.framebuffers;
    case detail::Kind::Buffer:
        return g_counts.buffers;
    case detail::Kind::Program:
        return g_counts.programs;
    case detail::Kind::VertexArray:
        return g_counts.vertex_arrays;
    case detail::Kind::Sampler:
        return g_counts.samplers;
    case detail::Kind::Query:
        return g_counts.queries;
    }
    return g_counts.textures;
}
}  // namespace

LiveCounts live_counts() {
    return g_counts;
}

namespace detail {
void on_create(Kind kind) {
    ++counter(kind);
    ++g_counts.created;
}
void on_destroy(Kind kind) {
    --counter(kind);
}
}  // namespace detail

template <detail::Kind K> void Object<K>::reset() {
    if (!id_) return;
    switch (K) {
    case detail::Kind::Texture:
        glDeleteTextures(1, &id_);
        break;
    case detail::Kind::Framebuffer:
        glDeleteFramebuffers(1, &id_);
        break;
    case detail::Kind::Buffer:
        glDeleteBuffers(1, &id_);
        break;
    case detail::Kind::Program:
        glDeleteProgram(id_);
        break;
    case detail::Kind::VertexArray:
        glDeleteVertexArrays(1, &id_);
        break;
    case detail::Kind::Sampler:
        glDeleteSamplers(1, &id_);
        break;
    case detail::Kind::Query:
        glDeleteQueries(1, &id_);
        break;
    }
    detail::on_destroy(K);
    id_ = 0;
}

template class Object<detail::Kind::Texture>;
template class Object<detail::Kind::Framebuffer>;
template class Object<detail::Kind::Buffer>;
template class Object<detail::Kind::Program>;
template class Object<detail::Kind::VertexArray>;
template class Object<detail::Kind::Sampler>;
template class Object<detail::Kind::Query>;

namespace {
GLuint create_texture(GLenum target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return id;
}
GLuint create_framebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return id;
}
GLuint create_buffer() {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    return id;
}
GLuint create_vertex_array() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return id;
}
GLuint create_sampler() {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    return id;
}
GLuint create_query(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return id;
}
}  // namespace

Texture::Texture(GLenum target, std::string_view text)
    : Object(create_texture(target)), target_(target) {
    label(GL_TEXTURE, id_, text);
}
Texture Texture::view_of(const Texture& source, std::string_view text) {
    GLint internal = 0, levels = 0;
    glGetTextureLevelParameteriv(source.id(), 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
    glGetTextureParameteriv(source.id(), GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    GLint swizzle[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    glGetTextureParameteriv(source.id(), GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    GLuint id = 0;
    glGenTextures(1, &id);  // a view needs a name that was never bound
    glTextureView(id, GL_TEXTURE_2D, source.id(), GLenum(internal), 0, GLuint(std::max(levels, 1)),
                  0, 1);
    glTextureParameteriv(id, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    Texture view(id, GL_TEXTURE_2D);
    label(GL_TEXTURE, id, text);
    return view;
}
Texture Texture::levels_of(GLuint source, GLenum target, GLenum internal_format, int first_level,
                           int levels, int layers, std::string_view text) {
    GLuint id = 0;
    glGenTextures(1, &id);  // a view needs a name that was never bound
    glTextureView(id, target, source, internal_format, GLuint(first_level), GLuint(levels), 0,
                  GLuint(std::max(layers, 1)));
    Texture view(id, target);
    label(GL_TEXTURE, id, text);
    return view;
}
Framebuffer::Framebuffer(std::string_view text) : Object(create_framebuffer()) {
    label(GL_FRAMEBUFFER, id_, text);
}
Buffer::Buffer(std::string_view text) : Object(create_buffer()) {
    label(GL_BUFFER, id_, text);
}
Buffer::Buffer(std::string_view text, GLsizeiptr bytes, const void* data, GLbitfield flags)
    : Buffer(text) {
    glNamedBufferStorage(id_, bytes, data, flags);
}
VertexArray::VertexArray(std::string_view text) : Object(create_vertex_array()) {
    label(GL_VERTEX_ARRAY, id_, text);
}
Sampler::Sampler(std::string_view text) : Object(create_sampler()) {
    label(GL_SAMPLER, id_, text);
}
Query::Query(GLenum target, std::string_view text) : Object(create_query(target)) {
    label(GL_QUERY, id_, text);
}

}  // namespace facet::gl
