// The built-in scene. No files: geometry with analytic normals and tangents.
#include "core/scene/default_scene.h"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace facet {
namespace {
// Handedness from the analytic tangent and bitangent (B along the image's "up", i.e. -v).
float handedness(glm::vec3 n, glm::vec3 t, glm::vec3 b) {
    return glm::dot(glm::cross(n, t), b) < 0.0f ? -1.0f : 1.0f;
}
}  // namespace

MeshData make_uv_sphere(float radius, int segments, int rings) {
    MeshData m;
    m.name = "sphere";
    const float pi = glm::pi<float>();
    for (int r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings);
        const float theta = v * pi;  // 0 at the north pole
        for (int s = 0; s <= segments; ++s) {
            const float u = float(s) / float(segments);
            const float phi = u * 2.0f * pi;
            // Counter-clockwise seen from above, so u increases eastwards seen from outside.
            const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                              std::sin(theta) * std::cos(phi));
            Vertex vx;
            vx.position = n * radius;
            vx.normal = n;
            vx.uv0 = vx.uv1 = glm::vec2(u, v);
            const glm::vec3 t(std::cos(phi), 0.0f, -std::sin(phi));  // d/dphi, never degenerate
            // -v direction (towards the north pole): -d/dtheta.
            const glm::vec3 b = -glm::vec3(std::cos(theta) * std::sin(phi), -std::sin(theta),
                                           std::cos(theta) * std::cos(phi));
            vx.tangent = glm::vec4(t, handedness(n, t, b));
            m.vertices.push_back(vx);
        }
    }
    const int row = segments + 1;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = std::uint32_t(r * row + s), b = a + 1,
                                c = std::uint32_t((r + 1) * row + s), d = c + 1;
            // Outward-facing, counter-clockwise.
            if (r != 0) m.indices.insert(m.indices.end(), {a, c, b});
            if (r != rings - 1) m.indices.insert(m.indices.end(), {b, c, d});
        }
    m.local_bounds = compute_bounds(m.vertices);
    return m;
}

MeshData make_ground_plane(float size_x, float size_z, float uv_scale) {
    MeshData m;
    m.name = "ground";
    const float hx = size_x * 0.5f, hz = size_z * 0.5f;
    const glm::vec3 n(0, 1, 0), t(1, 0, 0);
    const glm::vec3 b(0, 0, -1);  // v grows with z, so "up" in the image is -z
    const glm::vec2 corners[4] = {{-hx, -hz}, {hx, -hz}, {hx, hz}, {-hx, hz}};
    for (const auto& c : corners) {
        Vertex v;
        v.position = glm::vec3(c.x, 0.0f, c.y);
        v.normal = n;
        v.uv0 = v.uv1 = glm::vec2((c.x + hx) / size_x, (c.y + hz) / size_z) * uv_scale;
        v.tangent = glm::vec4(t, handedness(n, t, b));
        m.vertices.push_back(v);
    }
    m.indices = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from above
    m.local_bounds = compute_bounds(m.vertices);
    return m;
}

Scene make_default_scene() {
    Scene scene;
    scene.source = "<built-in>";
    // A material belongs to a mesh, so each sphere gets its own (identical) mesh: 12 small
    // meshes cost less than complicating the contract with per-instance materials.
    const MeshData sphere = make_uv_sphere(1.0f, 48, 24);

    const int n = kDefaultSceneSpheresPerRow;
    const float r = kDefaultSceneSphereRadius, spacing = 1.0f;
    const glm::vec3 row_color[2] = {{0.8f, 0.18f, 0.12f}, {0.95f, 0.78f, 0.45f}};
    const float row_z[2] = {0.7f, -0.7f};
    const char* row_name[2] = {"dielectric", "metal"};
    for (int row = 0; row < 2; ++row)
        for (int i = 0; i < n; ++i) {
            Material mat;
            const float rough = float(i) / float(n - 1);
            mat.name =
                std::string(row_name[row]) + "_r" + std::to_string(int(std::lround(rough * 100)));
            mat.base_color_factor = glm::vec4(row_color[row], 1.0f);
            mat.metallic_factor = row == 0 ? 0.0f : 1.0f;
            mat.roughness_factor = rough;
            scene.materials.push_back(mat);

            MeshData mesh = sphere;
            mesh.name = "sphere_" + mat.name;
            mesh.material = int(scene.materials.size()) - 1;
            scene.meshes.push_back(std::move(mesh));

            MeshInstance inst;
            inst.mesh = int(scene.meshes.size()) - 1;
            const float x = (float(i) - float(n - 1) * 0.5f) * spacing;
            inst.transform = glm::scale(
                glm::translate(glm::mat4(1.0f), glm::vec3(x, r, row_z[row])), glm::vec3(r));
            inst.node_name = mat.name;
            scene.instances.push_back(inst);
        }
    Material ground;
    ground.name = "ground";
    ground.base_color_factor = glm::vec4(0.55f, 0.55f, 0.55f, 1.0f);
    ground.metallic_factor = 0.0f;
    ground.roughness_factor = 0.85f;
    scene.materials.push_back(ground);
    MeshData plane = make_ground_plane(10.0f, 7.0f, 1.0f);
    plane.material = int(scene.materials.size()) - 1;
    scene.meshes.push_back(std::move(plane));
    MeshInstance ground_inst;
    ground_inst.mesh = int(scene.meshes.size()) - 1;
    ground_inst.node_name = "ground";
    scene.instances.push_back(ground_inst);

    scene.lights = default_lights();
    scene.update_bounds();

    Camera cam;
    cam.name = "default";
    cam.position = glm::vec3(0.0f, 2.4f, 6.2f);
    cam.target = glm::vec3(0.0f, 0.35f, 0.0f);
    cam.yfov = glm::radians(40.0f);
    cam.znear = 0.1f;
    cam.zfar = 30.0f;
    scene.cameras.push_back(cam);
    return scene;
}

}  // namespace facet
