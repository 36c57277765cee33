#pragma once
// Drawing the scene's draw list with materials: the per-draw uniforms of shaders/common/
// scene.vert, culling for single- and double-sided materials, and the order opaque → mask →
// blend with blended draws sorted back to front from the camera (no allocation per frame once the
// vectors have grown to the draw count).
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/gpu_scene.h"
#include "graph/pass.h"
#include "passes/bound_program.h"

namespace facet::passes {

class SceneDrawer {
public:
    // Order for this frame: opaque and mask draws as GpuScene lists them, then blended ones
    // back to front: by the view-space depth of their centroid (DrawItem::world_centroid), as
    // the Khronos glTF Sample Renderer orders them, so overlapping blended primitives composite
    // the same way.
    void sort(const GpuScene& gpu, const glm::mat4& view);
    const std::vector<int>& order() const { return order_; }

    // Per-draw: model and normal matrices (scene.vert's, at the locations `program` looked up
    // after link), material binding, face culling. `cull_backfaces` false disables culling for
    // everything (wireframe views).
    static void draw(const GpuScene& gpu, const DrawItem& item, const BoundProgram& program,
                     bool cull_backfaces = true);

private:
    std::vector<int> order_;
    std::vector<std::pair<float, int>> blend_;
};

}  // namespace facet::passes
