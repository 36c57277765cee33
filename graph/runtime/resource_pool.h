#pragma once
// The GL textures (and buffers) behind a plan's PhysicalTextures. realize() keeps every texture
// whose description survives a recompile or resize (persistent ones only for the same resources, so
// their contents carry over) and creates only the rest.
#include <cstddef>
#include <string>
#include <vector>

#include "core/gl/objects.h"
#include "graph/plan.h"

namespace facet::graph {

class ResourcePool {
public:
    struct Stats {
        int created = 0, reused = 0;
    };
    // Textures for plan.physical[i], labelled with the names of the resources sharing them.
    Stats realize(const CompiledGraph& plan);
    GLuint texture(int physical) const { return entries_[std::size_t(physical)].texture.id(); }
    GLenum target(int physical) const { return entries_[std::size_t(physical)].texture.target(); }
    // A buffer physical (desc.buffer): its GL buffer and persistent coherent CPU mapping.
    GLuint buffer(int physical) const { return entries_[std::size_t(physical)].buffer.id(); }
    std::byte* mapped(int physical) const { return entries_[std::size_t(physical)].mapped; }
    std::size_t size() const { return entries_.size(); }
    void clear() { entries_.clear(); }

private:
    struct Entry {
        ResolvedDesc desc;
        bool persistent = false;
        std::string label;
        gl::Texture texture;
        gl::Buffer buffer;  // desc.buffer: instead of the texture
        std::byte* mapped = nullptr;
    };
    static void create_buffer(Entry& e, const std::string& label);
    std::vector<Entry> entries_;
};

// "hdr / ldr": the label of a physical texture.
std::string physical_label(const CompiledGraph& plan, int physical);

}  // namespace facet::graph
