#include "graph/runtime/resource_pool.h"

#include <cstring>

#include "core/gl/debug.h"
#include "core/log.h"
#include "graph/runtime/gl_format.h"

namespace facet::graph {

std::string physical_label(const CompiledGraph& plan, int physical) {
    std::string label;
    for (int r : plan.physical[std::size_t(physical)].resources) {
        if (!label.empty()) label += " / ";
        label += r >= 0 && std::size_t(r) < plan.resources.size()
                     ? plan.resources[std::size_t(r)].name
                     : "?";
    }
    return label.empty() ? "physical " + std::to_string(physical) : label;
}

void ResourcePool::create_buffer(Entry& e, const std::string& label) {
    // Persistent and coherent: CPU writes are visible to the next reader (CPU or GPU) without a
    // flush, and the mapping lives as long as the buffer (deleting it unmaps).
    constexpr GLbitfield flags =
        GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    const auto bytes = GLsizeiptr(e.desc.buffer_bytes);
    e.buffer = gl::Buffer(label, bytes, nullptr, flags | GL_DYNAMIC_STORAGE_BIT);
    e.mapped = static_cast<std::byte*>(glMapNamedBufferRange(e.buffer.id(), 0, bytes, flags));
    if (e.mapped) std::memset(e.mapped, 0, std::size_t(bytes));
    log::debug("executor: buffer '{}' {}", label, describe(e.desc));
}

ResourcePool::Stats ResourcePool::realize(const CompiledGraph& plan) {
    Stats stats;
    std::vector<Entry> old = std::move(entries_);
    entries_.clear();
    entries_.resize(plan.physical.size());
    std::vector<bool> taken(old.size(), false);
    auto take = [&](std::size_t j) -> Entry& {
        taken[j] = true;
        return old[j];
    };
    for (std::size_t i = 0; i < plan.physical.size(); ++i) {
        const PhysicalTexture& p = plan.physical[i];
        const std::string label = physical_label(plan, int(i));
        Entry* found = nullptr;
        if (p.persistent) {
            // Contents matter: only the same resources in the same description carry over.
            for (std::size_t j = 0; j < old.size() && !found; ++j)
                if (!taken[j] && old[j].persistent && old[j].desc == p.desc &&
                    old[j].label == label)
                    found = &take(j);
        } else {
            if (i < old.size() && !taken[i] && !old[i].persistent && old[i].desc == p.desc)
                found = &take(i);
            for (std::size_t j = 0; j < old.size() && !found; ++j)
                if (!taken[j] && !old[j].persistent && old[j].desc == p.desc) found = &take(j);
        }
        Entry& e = entries_[i];
        e.desc = p.desc;
        e.persistent = p.persistent;
        e.label = label;
        if (p.desc.buffer) {
            if (found) {
                e.buffer = std::move(found->buffer);
                e.mapped = found->mapped;
                if (found->label != label) gl::label(GL_BUFFER, e.buffer.id(), label);
                ++stats.reused;
            } else {
                create_buffer(e, label);
                ++stats.created;
            }
            continue;
        }
        if (found) {
            e.texture = std::move(found->texture);
            if (found->label != label) gl::label(GL_TEXTURE, e.texture.id(), label);
            ++stats.reused;
        } else {
            e.texture = create_texture(p.desc, label);
            ++stats.created;
            log::debug("executor: texture '{}' {}", label, describe(p.desc));
        }
    }
    return stats;  // textures left in `old` are deleted here
}

}  // namespace facet::graph
