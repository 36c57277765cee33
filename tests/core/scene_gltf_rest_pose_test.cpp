// glTF rest pose at import: morph targets at the default weights (node weights override the
// mesh's) and skins (each vertex under its joints' world * inverse bind matrices; the skinned
// node's own transform ignored). Synthetic files written here with hand-computed results, and
// the shared Khronos models against bounds from an independent decode (a short python script
// with struct, the same formulas: MorphPrimitivesTest, RiggedSimple, SimpleSkin, CesiumMan, Fox).
#include <doctest/doctest.h>

#include <cmath>

#include "core/scene/import.h"
#include "tests/core/gltf_test_writer.h"
#include "tests/core/scene_test_util.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
using nlohmann::json;

namespace {

const MeshInstance* instance_of(const Scene& s, const std::string& node) {
    for (const auto& i : s.instances)
        if (i.node_name == node) return &i;
    return nullptr;
}

// The vertex of `m` nearest to `p` (positions in mesh space), and its distance.
const Vertex& nearest(const MeshData& m, glm::vec3 p, float& dist) {
    std::size_t best = 0;
    dist = 1e30f;
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        if (float d = glm::length(m.vertices[i].position - p); d < dist) {
            dist = d;
            best = i;
        }
    return m.vertices[best];
}

void check_vec(glm::vec3 a, glm::vec3 b, double tol) {
    for (int k = 0; k < 3; ++k)
        CHECK_ABS(a[k], b[k], tol);
}

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

}  // namespace

TEST_CASE("glTF morph targets: default weights applied, node weights override, frame kept valid") {
    test::GltfWriter w;
    const int pos = w.floats(kTriangle, "VEC3", 3);
    const int nrm = w.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);
    const int tan = w.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4", 4);
    const int d0 = w.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);  // lift every vertex
    const int n0 = w.floats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3", 3);  // tilt the normals
    const int d1 = w.floats({0, 0, 0, 2, 0, 0, 0, 0, 0}, "VEC3", 3);  // stretch vertex 1
    w.doc["meshes"] = {
        {{"weights", {0.5, 0.25}},
         {"primitives",
          {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TANGENT", tan}}},
            {"targets", {{{"POSITION", d0}, {"NORMAL", n0}}, {{"POSITION", d1}}}}}}}}};
    w.doc["nodes"] = {{{"name", "mesh weights"}, {"mesh", 0}},
                      {{"name", "node weights"},
                       {"mesh", 0},
                       {"weights", {0.0, 1.0}},
                       {"translation", {5, 0, 0}}}};
    w.doc["scenes"] = {{{"nodes", {0, 1}}}};
    const auto path = w.write(test::temp_dir("gltf_morph"), "morph.gltf");
    const Scene s = import_scene(path);
    REQUIRE(s.meshes.size() == 2);  // one per set of weights
    CHECK(test::bad_frames(s) == 0);

    const MeshInstance* a = instance_of(s, "mesh weights");
    const MeshInstance* b = instance_of(s, "node weights");
    REQUIRE(a);
    REQUIRE(b);
    const MeshData& ma = s.meshes[std::size_t(a->mesh)];
    float d = 0;
    // 0.5 * (0, 0, 1) everywhere, plus 0.25 * (2, 0, 0) on vertex 1.
    for (glm::vec3 p : {glm::vec3(0, 0, 0.5f), glm::vec3(1.5f, 0, 0.5f), glm::vec3(0, 1, 0.5f)}) {
        const Vertex& v = nearest(ma, p, d);
        CHECK(d < 1e-6f);
        // normal (0, 0, 1) + 0.5 * (1, 0, 0), normalized; the tangent re-orthogonalized to it.
        check_vec(v.normal, glm::normalize(glm::vec3(0.5f, 0, 1)), 1e-6);
        check_vec(glm::vec3(v.tangent), glm::normalize(glm::vec3(1, 0, -0.5f)), 1e-6);
        CHECK(v.tangent.w == 1.0f);
    }
    const MeshData& mb = s.meshes[std::size_t(b->mesh)];
    nearest(mb, {3, 0, 0}, d);  // weights (0, 1): only target 1
    CHECK(d < 1e-6f);
    nearest(mb, {0, 1, 0}, d);
    CHECK(d < 1e-6f);
    check_vec(mb.vertices[0].normal, {0, 0, 1}, 1e-6);
    CHECK(b->transform[3][0] == 5.0f);  // unskinned: the node transform is kept per instance
    // Supported, so no warning about it.
    for (const auto& f : s.features)
        if (f.kind == "morph targets") CHECK(f.support == Support::Supported);
    CHECK(s.warnings.empty());
}

TEST_CASE("glTF skins: vertices under world(joint) * inverseBind, blended; the node's transform "
          "ignored") {
    test::GltfWriter w;
    const int pos = w.floats(kTriangle, "VEC3", 3);
    const int nrm = w.floats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3", 3);
    const std::vector<std::uint8_t> joints = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
    const int jnt = w.accessor(w.view(joints), 5121, "VEC4", 3);
    const int wts = w.floats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, "VEC4", 4);
    // Bind pose: joint 0 at (0, 1, 0), joint 1 at (1, 1, 0), neither rotated.
    const int ibm = w.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,  -1, 0, 1,   //
                              1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -1, 0, 1},  //
                             "MAT4", 16);
    const float h = std::sqrt(0.5f);
    w.doc["meshes"] = {
        {{"primitives",
          {{{"attributes",
             {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wts}}}}}}}};
    // Rest pose: joint 1 turned 90 degrees about +Z around its bind position.
    w.doc["nodes"] = {{{"name", "skinned"}, {"mesh", 0}, {"skin", 0}, {"translation", {10, 0, 0}}},
                      {{"name", "j0"}, {"translation", {0, 1, 0}}, {"children", {2}}},
                      {{"name", "j1"}, {"translation", {1, 0, 0}}, {"rotation", {0, 0, h, h}}}};
    w.doc["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", ibm}}};
    w.doc["scenes"] = {{{"nodes", {0, 1}}}};
    const auto path = w.write(test::temp_dir("gltf_skin"), "skin.gltf");
    const Scene s = import_scene(path);
    REQUIRE(s.instances.size() == 1);
    CHECK(s.instances[0].transform == glm::mat4(1.0f));  // world space already
    const MeshData& m = s.meshes[std::size_t(s.instances[0].mesh)];
    float d = 0;
    // v0 on joint 0 (identity in the rest pose), v1 on joint 1 (turned about (1, 1)), v2 halfway.
    const Vertex& v0 = nearest(m, {0, 0, 0}, d);
    CHECK(d < 1e-6f);
    check_vec(v0.normal, {1, 0, 0}, 1e-6);
    const Vertex& v1 = nearest(m, {2, 1, 0}, d);
    CHECK(d < 1e-6f);
    check_vec(v1.normal, {0, 1, 0}, 1e-6);
    // 0.5 * (0, 1, 0) + 0.5 * (1, 0, 0); the normal under the blend's inverse transpose.
    const Vertex& v2 = nearest(m, {0.5f, 0.5f, 0}, d);
    CHECK(d < 1e-6f);
    check_vec(v2.normal, {h, h, 0}, 1e-6);
    CHECK(test::bad_frames(s) == 0);
    CHECK(s.warnings.empty());
}

TEST_CASE("glTF skins: a joint that mirrors keeps the triangles facing out") {
    test::GltfWriter w;
    const int pos = w.floats(kTriangle, "VEC3", 3);
    const int nrm = w.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3);
    const int jnt = w.accessor(w.view(std::vector<std::uint8_t>(12, 0)), 5121, "VEC4", 3);
    const int wts = w.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4", 4);
    const int idx = w.indices({0, 1, 2});
    w.doc["meshes"] = {
        {{"primitives",
          {{{"attributes",
             {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wts}}},
            {"indices", idx}}}}}};
    w.doc["nodes"] = {{{"mesh", 0}, {"skin", 0}}, {{"name", "mirror"}, {"scale", {1, 1, -1}}}};
    w.doc["skins"] = {{{"joints", {1}}}};
    w.doc["scenes"] = {{{"nodes", {0, 1}}}};
    const Scene s = import_scene(w.write(test::temp_dir("gltf_skin_mirror"), "mirror.gltf"));
    const MeshData& m = s.meshes.at(0);
    REQUIRE(m.indices.size() == 3);
    // The mirrored normal is (0, 0, -1); the winding must turn so that the face's geometric
    // normal (counter-clockwise) agrees with it.
    const glm::vec3 a = m.vertices[m.indices[0]].position, b = m.vertices[m.indices[1]].position,
                    c = m.vertices[m.indices[2]].position;
    const glm::vec3 face = glm::cross(b - a, c - a);
    check_vec(m.vertices[0].normal, {0, 0, -1}, 1e-6);
    CHECK(glm::dot(face, m.vertices[0].normal) > 0.0f);
}

TEST_CASE("shared models: the rest pose bounds match an independent decode") {
    struct Case {
        const char* rel;
        glm::vec3 min, max;
    };
    // From the python reference decode (struct; morph weights, skins, node transforms).
    const Case cases[] = {
        {"gltf_khronos_more/MorphPrimitivesTest/MorphPrimitivesTest.gltf",
         {-0.5f, 0.0f, -0.5f},
         {0.5f, 0.1f, 0.5f}},
        {"gltf_khronos_more/RiggedSimple/RiggedSimple.gltf",
         {-1.0f, -4.575077f, -1.0f},
         {1.0f, 4.575078f, 1.0f}},
        {"gltf_khronos_more/SimpleSkin/SimpleSkin.gltf", {-0.5f, 0.0f, 0.0f}, {0.5f, 2.0f, 0.0f}},
        {"gltf_khronos_more/CesiumMan/CesiumMan.gltf",
         {-0.569137f, 0.0f, -0.131f},
         {0.569137f, 1.50655f, 0.180954f}},
        {"gltf_khronos_more/Fox/Fox.gltf",
         {-12.592719f, -0.121744f, -88.095006f},
         {12.592717f, 78.907198f, 66.62486f}},
    };
    for (const auto& c : cases) {
        CAPTURE(c.rel);
        const auto p = test::asset_or_skip(c.rel);
        if (p.empty()) continue;
        const Scene s = import_scene(p);
        const double tol = 2e-5 * glm::length(c.max - c.min);  // the reference printed 6 decimals
        check_vec(s.bounds.min, c.min, tol);
        check_vec(s.bounds.max, c.max, tol);
        CHECK(test::bad_frames(s) == 0);
    }
}
