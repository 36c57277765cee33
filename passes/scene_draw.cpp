#include "passes/scene_draw.h"

#include <algorithm>

namespace facet::passes {

void SceneDrawer::sort(const GpuScene& gpu, const glm::mat4& view) {
    const auto& draws = gpu.draws();
    order_.clear();
    blend_.clear();
    order_.reserve(draws.size());
    for (int i = 0; i < int(draws.size()); ++i) {
        const DrawItem& d = draws[std::size_t(i)];
        if (d.alpha_mode != AlphaMode::Blend) {
            order_.push_back(i);
            continue;
        }
        // View space looks down -z: the farthest centroid has the most negative z.
        const float z = (view * glm::vec4(d.world_centroid, 1.0f)).z;
        blend_.emplace_back(z, i);
    }
    // Farthest first; ties keep the draw-list order (stable, so frames do not flicker).
    std::stable_sort(blend_.begin(), blend_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [dist, i] : blend_)
        order_.push_back(i);
}

void SceneDrawer::draw(const GpuScene& gpu, const DrawItem& item, const BoundProgram& program,
                       bool cull_backfaces) {
    glProgramUniformMatrix4fv(program.id(), program.model(), 1, GL_FALSE, &item.model[0][0]);
    glProgramUniformMatrix3fv(program.id(), program.normal_matrix(), 1, GL_FALSE,
                              &item.normal_matrix[0][0]);
    gpu.bind_material(item.material);
    if (cull_backfaces && !item.double_sided)
        glEnable(GL_CULL_FACE);
    else
        glDisable(GL_CULL_FACE);
    gpu.draw(item);
}

}  // namespace facet::passes
