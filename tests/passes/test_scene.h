#pragma once
// Scenes built in code for the pass tests (plane + box, a sphere, a quad of flat material),
// a frame around them, and a manual chain of real passes (ShadowDepth × shadow lights →
// PBRForward → optional MSAAResolve) run through PassHarness, so the passes' pixels can be
// checked against analytic expectations without the compiler or executor.
#include <memory>
#include <optional>
#include <vector>

#include "core/scene/gpu_scene.h"
#include "core/scene/scene.h"
#include "graph/pass.h"
#include "passes/shadow_view.h"
#include "tests/passes/pass_harness.h"

namespace facet::test {

MeshData make_box(glm::vec3 half_extent);
MeshData make_quad(float width, float height);  // in the XY plane, facing +Z

// Adds mesh + material + instance; returns the instance index.
int add_object(Scene& scene, MeshData mesh, const Material& material, const glm::mat4& transform);
Material flat_material(glm::vec3 base, float metallic, float roughness);

// A 10 × 10 ground plane at y = 0 with a unit box standing on it at the origin (y in [0, 1]).
Scene plane_and_box_scene(const std::vector<DirectionalLight>& lights, bool with_box = true);

// A camera looking at `target` from `eye`, near/far given.
Camera look_camera(glm::vec3 eye, glm::vec3 target, float znear = 0.1f, float zfar = 50.0f,
                   float yfov_deg = 45.0f);

// A scene on the GPU and the FrameData passes read.
struct TestFrame {
    Scene scene;
    std::unique_ptr<GpuScene> gpu;
    graph::FrameData frame;
    graph::Extent size;
    glm::mat4 view_proj() const { return frame.projection * frame.view; }
};
std::unique_ptr<TestFrame> make_frame(Scene scene, const Camera& camera, graph::Extent size);

// The world-space ray through the centre of pixel (x, y) (GL rows: y = 0 is the bottom row).
struct Ray {
    glm::vec3 origin, dir;
};
Ray pixel_ray(const TestFrame& f, int x, int y);
// World point → pixel (GL rows), nullopt when off screen.
std::optional<glm::ivec2> project(const TestFrame& f, glm::vec3 world);

// Runs the passes of forward.json by hand. The outputs stay owned by this object.
struct ForwardOptions {
    bool shadows = true;  // false: ShadowDepth not run (as if disabled)
    int samples = 1;
    graph::Format format = graph::Format::RGBA32F;
    std::vector<std::pair<std::string, graph::ParamValue>> shadow_params, forward_params,
        point_shadow_params;
};
class ForwardRun {
public:
    ForwardRun(TestFrame& frame, const ForwardOptions& options);
    // Single-sample HDR result (resolved when samples > 1), RGBA float rows bottom-up.
    const std::vector<float>& pixels() const { return pixels_; }
    glm::vec4 pixel(int x, int y) const;
    const graph::TextureView& hdr() const;    // the single-sample colour texture
    const graph::TextureView& depth() const;  // the forward pass's depth (samples as its colour)
    std::vector<graph::TextureView> shadow_maps() const;
    // What each shadow pass instance wrote into its `view` buffer, in run order.
    std::vector<passes::ShadowViewRecord> shadow_records() const;
    // Their `view` buffers, in the order of shadow_maps() (what a receiver's shadow_views gets).
    std::vector<graph::BufferView> shadow_views() const;

private:
    std::vector<TestTexture> arrays_;  // the layered shadow textures (2D array, cube array)
    std::vector<std::unique_ptr<PassHarness>> shadow_, forward_, resolve_;
    std::vector<float> pixels_;
    int width_ = 0;
};

}  // namespace facet::test
