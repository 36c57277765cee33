#pragma once
// Counts live GL objects by asking GL itself (glIs* over the name space), independent of
// Facet's own bookkeeping: a leaked texture, framebuffer, buffer, program or query shows up here
// even if no pool knows about it. Mesa hands out the lowest free names again, so in a steady
// state the counts stay exactly the same.
#include <cstdio>
#include <string>

#include <glad/gl.h>

namespace facet::test {

struct GlCensus {
    int textures = 0, framebuffers = 0, renderbuffers = 0, buffers = 0, vertex_arrays = 0,
        programs = 0, shaders = 0, queries = 0, samplers = 0;
    int total() const {
        return textures + framebuffers + renderbuffers + buffers + vertex_arrays + programs +
               shaders + queries + samplers;
    }
    bool operator==(const GlCensus&) const = default;
    std::string text() const {
        char s[256];
        std::snprintf(s, sizeof s,
                      "textures %d, framebuffers %d, renderbuffers %d, buffers %d, vertex arrays "
                      "%d, programs %d, shaders %d, queries %d, samplers %d",
                      textures, framebuffers, renderbuffers, buffers, vertex_arrays, programs,
                      shaders, queries, samplers);
        return s;
    }
};

// Names 1..max_name of each kind (the current context must be the one that made them).
inline GlCensus gl_census(unsigned max_name = 16384) {
    GlCensus c;
    for (GLuint n = 1; n <= max_name; ++n) {
        c.textures += glIsTexture(n) ? 1 : 0;
        c.framebuffers += glIsFramebuffer(n) ? 1 : 0;
        c.renderbuffers += glIsRenderbuffer(n) ? 1 : 0;
        c.buffers += glIsBuffer(n) ? 1 : 0;
        c.vertex_arrays += glIsVertexArray(n) ? 1 : 0;
        c.programs += glIsProgram(n) ? 1 : 0;
        c.shaders += glIsShader(n) ? 1 : 0;
        c.queries += glIsQuery(n) ? 1 : 0;
        c.samplers += glIsSampler(n) ? 1 : 0;
    }
    return c;
}

}  // namespace facet::test
