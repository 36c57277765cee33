#pragma once
// Move-only RAII owners for GL objects. Every one is labelled (glObjectLabel) so a RenderDoc
// capture names it, and counted so tests can prove that a steady-state frame allocates nothing.
#include <cstdint>
#include <string_view>
#include <utility>

#include "core/gl/gl.h"

namespace facet::gl {

struct LiveCounts {
    std::int64_t textures = 0, framebuffers = 0, buffers = 0, programs = 0, vertex_arrays = 0,
                 samplers = 0, queries = 0;
    // Total creations ever (a steady frame must not increase these either).
    std::int64_t created = 0;
    bool operator==(const LiveCounts&) const = default;
};
LiveCounts live_counts();

namespace detail {
enum class Kind { Texture, Framebuffer, Buffer, Program, VertexArray, Sampler, Query };
void on_create(Kind kind);
void on_destroy(Kind kind);
}  // namespace detail

// A GL name plus its deleter. `Kind` selects the create/delete calls.
template <detail::Kind K> class Object {
public:
    Object() = default;
    ~Object() { reset(); }
    Object(Object&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Object& operator=(Object&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset();

protected:
    explicit Object(GLuint id) : id_(id) {
        if (id_) detail::on_create(K);
    }
    GLuint id_ = 0;
};

class Texture : public Object<detail::Kind::Texture> {
public:
    Texture() = default;
    // glCreateTextures(target) + label. Storage is up to the caller (glTextureStorage*).
    Texture(GLenum target, std::string_view label);
    GLenum target() const { return target_; }
    // A view of all levels of an immutable 2D texture, sharing its storage and swizzle but with
    // its own sampling state (glTextureView): one image sampled two ways costs no second copy.
    static Texture view_of(const Texture& source, std::string_view label);
    // A view of levels [first_level, first_level + levels) and every layer of an immutable
    // texture of `target` (its level 0 is `first_level` of the source): sampling reads exactly
    // those levels, whatever the source's other levels hold.
    static Texture levels_of(GLuint source, GLenum target, GLenum internal_format, int first_level,
                             int levels, int layers, std::string_view label);

private:
    Texture(GLuint id, GLenum target) : Object(id), target_(target) {}
    GLenum target_ = 0;
};

class Framebuffer : public Object<detail::Kind::Framebuffer> {
public:
    Framebuffer() = default;
    explicit Framebuffer(std::string_view label);
};

class Buffer : public Object<detail::Kind::Buffer> {
public:
    Buffer() = default;
    explicit Buffer(std::string_view label);
    // Immutable storage (glNamedBufferStorage).
    Buffer(std::string_view label, GLsizeiptr bytes, const void* data, GLbitfield flags = 0);
};

class VertexArray : public Object<detail::Kind::VertexArray> {
public:
    VertexArray() = default;
    explicit VertexArray(std::string_view label);
};

class Sampler : public Object<detail::Kind::Sampler> {
public:
    Sampler() = default;
    explicit Sampler(std::string_view label);
};

class Query : public Object<detail::Kind::Query> {
public:
    Query() = default;
    Query(GLenum target, std::string_view label);
};

// A linked program; created by core/gl/shader.h.
class Program : public Object<detail::Kind::Program> {
public:
    Program() = default;
    static Program adopt(GLuint id) { return Program(id); }

private:
    explicit Program(GLuint id) : Object(id) {}
};

}  // namespace facet::gl
