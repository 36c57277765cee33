// Bad meshes must not poison the frame: triangles whose uvs coincide (no tangent frame), zero-
// length normals and tangents, a zero-area triangle, with a normal map so the tangent frame is
// used. The real-time frame and the reference stay finite; the tone-mapped output is clean.
#include <doctest/doctest.h>

#include "core/raytrace/ray_scene.h"
#include "core/scene/default_scene.h"
#include "tests/stability/stability_util.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
using namespace facet::app::bench;

namespace {
Scene bad_mesh_scene() {
    Scene s = make_default_scene();
    MeshData m;
    m.name = "bad";
    // A 2 x 2 grid of quads above the ground: every uv the same, every other normal zero.
    for (int z = 0; z < 3; ++z)
        for (int x = 0; x < 3; ++x) {
            Vertex v;
            v.position = glm::vec3(float(x) * 0.5f - 0.5f, 1.2f + 0.1f * float(x * z),
                                   float(z) * 0.5f - 0.5f);
            v.normal = (x + z) % 2 ? glm::vec3(0.0f) : glm::vec3(0, 1, 0);
            v.tangent = (x + z) % 2 ? glm::vec4(0.0f) : glm::vec4(1, 0, 0, 1);
            v.uv0 = v.uv1 = glm::vec2(0.25f);
            m.vertices.push_back(v);
        }
    for (std::uint32_t z = 0; z < 2; ++z)
        for (std::uint32_t x = 0; x < 2; ++x) {
            const std::uint32_t a = z * 3 + x, b = a + 1, c = a + 3, d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    m.indices.insert(m.indices.end(), {4, 4, 4});  // zero area
    m.local_bounds = compute_bounds(m.vertices);
    // A flat normal map (so the shader builds a tangent frame from the degenerate data).
    TextureData nt;
    nt.source = "<flat normal>";
    nt.image.width = nt.image.height = 2;
    nt.image.channels = 4;
    nt.image.u8.assign(16, 0);
    for (int i = 0; i < 4; ++i) {
        nt.image.u8[std::size_t(i * 4)] = 128;
        nt.image.u8[std::size_t(i * 4 + 1)] = 128;
        nt.image.u8[std::size_t(i * 4 + 2)] = 255;
        nt.image.u8[std::size_t(i * 4 + 3)] = 255;
    }
    s.textures.push_back(nt);
    Material mat;
    mat.name = "bad";
    mat.double_sided = true;
    mat.normal.texture = int(s.textures.size()) - 1;
    s.materials.push_back(mat);
    m.material = int(s.materials.size()) - 1;
    s.meshes.push_back(m);
    MeshInstance inst;
    inst.mesh = int(s.meshes.size()) - 1;
    s.instances.push_back(inst);
    s.update_bounds();
    return s;
}
}  // namespace

TEST_CASE("degenerate uvs, zero normals and tangents, zero-area triangles: finite output") {
    test::GlErrorGuard guard;
    Scene scene = bad_mesh_scene();
    Camera cam = orbit_camera(scene.bounds, 20.0f, 35.0f, 2.0f);
    Renderer r(scene, cam);
    const graph::Extent size{96, 54};
    const Image hdr = stability::render_default(r, size);
    CHECK(stability::all_finite(hdr));
    const Image ldr = r.read("ldr");
    CHECK(stability::all_finite(ldr));
    const Reference ref = render_reference(r, size);
    CHECK(stability::all_finite(ref.hdr));
    // The tone mapper counted no non-finite input: the shading itself stayed finite.
    const auto e = metrics::rmse_rgb(hdr, ref.hdr);
    CHECK(e.nonfinite == 0);
    // Embree ignores the zero-area triangle and still hits the grid.
    rt::RayScene rs(scene);
    auto hit = rs.intersect({{0.0f, 5.0f, 0.0f}, {0, -1, 0}});
    REQUIRE(hit);
    CHECK(hit->instance == int(scene.instances.size()) - 1);
}
