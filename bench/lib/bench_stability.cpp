#include "bench/lib/bench_stability.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "bench/lib/bench_measure.h"
#include "core/raytrace/ray_scene.h"
#include "core/scene/default_scene.h"
#include "passes/shadow_fit.h"

namespace facet::app::bench {

namespace {

constexpr int kGroundInstance = 0;
// The occluder is a thin wall: a shadow map stores its lit face, so a thick box would hide any
// depth bias behind its own thickness; 0.02 units is ~2.5 texels of a 1024² map here.
constexpr float kWallThickness = 0.02f;

// An axis-aligned box [-x/2, x/2] × [0, h] × [-z/2, z/2] with outward normals, 24 vertices.
MeshData make_box(float x, float h, float z) {
    MeshData m;
    m.name = "box";
    const glm::vec3 lo(-0.5f * x, 0.0f, -0.5f * z), hi(0.5f * x, h, 0.5f * z);
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                           {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                           {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    const glm::vec3 c = (lo + hi) * 0.5f, half = (hi - lo) * 0.5f;
    for (const Face& f : faces) {
        const auto base = std::uint32_t(m.vertices.size());
        const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
            Vertex vx;
            vx.position = c + (f.n + f.u * su[k] + f.v * sv[k]) * half;
            vx.normal = f.n;
            vx.uv0 = vx.uv1 = glm::vec2(su[k] * 0.5f + 0.5f, 0.5f - sv[k] * 0.5f);
            vx.tangent = glm::vec4(f.u, 1.0f);
            m.vertices.push_back(vx);
        }
        // u × v = n: counter-clockwise seen from outside.
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    m.local_bounds = compute_bounds(m.vertices);
    return m;
}

Camera top_down(glm::vec3 target, float height) {
    Camera c;
    c.name = "top";
    c.position = target + glm::vec3(0, height, 0);
    c.target = target;
    c.up = glm::vec3(0, 0, -1);  // never parallel to the view direction
    c.yfov = glm::radians(10.0f);
    c.znear = height * 0.5f;
    c.zfar = height * 1.5f;
    return c;
}

// World hit of each pixel's centre ray (rows top to bottom, as read back): instance and point.
struct PixelHit {
    int instance = -1;
    glm::vec3 p{0.0f};
};
std::vector<PixelHit> primary_hits(const rt::RayScene& rs, const Camera& cam, int size) {
    const glm::mat4 inv = glm::inverse(cam.projection(1.0f) * cam.view());
    std::vector<PixelHit> out(std::size_t(size) * std::size_t(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float nx = (float(x) + 0.5f) / float(size) * 2.0f - 1.0f;
            const float ny = 1.0f - (float(y) + 0.5f) / float(size) * 2.0f;
            glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f),
                      b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
            const glm::vec3 o = glm::vec3(a) / a.w, e = glm::vec3(b) / b.w;
            if (auto h = rs.intersect({o, e - o, 0.0f, 1.0f})) {
                PixelHit& ph = out[std::size_t(y) * std::size_t(size) + std::size_t(x)];
                ph.instance = h->instance;
                ph.p = o + (e - o) * h->t;
            }
        }
    return out;
}

}  // namespace

std::vector<BiasSetting> bias_settings() {
    return {default_bias(),
            {"none", 0.0f, 0.0f, 0.0f},
            {"constant_only", 0.5f, 0.0f, 0.0f},
            {"no_normal", 0.5f, 1.5f, 0.0f},
            {"large", 4.0f, 4.0f, 4.0f}};
}

BiasSetting default_bias() {
    return {"default", 0.5f, 1.5f, 1.0f};
}

Scene contact_scene(float elevation_deg, float height) {
    Scene s;
    s.source = "<contact>";
    Material ground;
    ground.name = "ground";
    ground.base_color_factor = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
    ground.metallic_factor = 0.0f;
    ground.roughness_factor = 0.9f;
    s.materials.push_back(ground);
    Material box = ground;
    box.name = "box";
    s.materials.push_back(box);
    MeshData plane = make_ground_plane(8.0f, 8.0f, 1.0f);
    plane.material = 0;
    s.meshes.push_back(plane);
    MeshData b = make_box(kWallThickness, height, 1.0f);
    b.material = 1;
    s.meshes.push_back(b);
    MeshInstance gi;
    gi.mesh = 0;
    s.instances.push_back(gi);  // kGroundInstance
    MeshInstance bi;
    bi.mesh = 1;
    s.instances.push_back(bi);
    s.lights.push_back(light_from_angles(90.0f, elevation_deg, 3.0f));  // from +x, travelling −x
    s.update_bounds();
    return s;
}

AcneLeak measure_acne_leak(float elevation_deg, const BiasSetting& bias, int size, int shadow_res,
                           const std::string& filter) {
    const float height = 1.0f;
    Scene scene = contact_scene(elevation_deg, height);
    const rt::RayScene rs(scene);
    const float cam_h = 10.0f;
    const Camera acne_cam = top_down({3.0f, 0.0f, 0.0f}, cam_h),
                 leak_cam = top_down({-0.5f * kWallThickness, 0.0f, 0.0f}, cam_h);
    Renderer r(scene, acne_cam);
    const graph::Extent ext{size, size};
    SweepPoint p{shadow_res, filter, 1};
    graph::PipelineDesc desc = with_mask(point_desc(p), p);
    set(desc, "shadow.bias_constant=" + std::to_string(bias.constant));
    set(desc, "shadow.bias_slope=" + std::to_string(bias.slope));
    set(desc, "shadow.bias_normal=" + std::to_string(bias.normal));

    AcneLeak out;
    out.elevation_deg = elevation_deg;
    out.texel_world =
        passes::fit_directional_shadow(scene.bounds, scene.lights[0].direction, shadow_res)
            .texel_world;

    // Acne: the lit patch on the +x side.
    r.use(desc, ext);
    r.render();
    {
        const Image vis = r.read_visibility("bench_mask", 1)[0];
        const auto hits = primary_hits(rs, acne_cam, size);
        for (std::size_t i = 0; i < hits.size(); ++i) {
            if (hits[i].instance != kGroundInstance) continue;
            ++out.patch_pixels;
            if (vis.f32[i] < 254.5f / 255.0f) ++out.acne_pixels;
        }
        out.acne_fraction =
            out.patch_pixels ? double(out.acne_pixels) / double(out.patch_pixels) : 0.0;
    }

    // Leak: beside the wall's shadowed (−x) contact edge, within half the exact shadow's length
    // (so the shadow's far end, blurred by the filter, is not counted) and at most 0.3 units.
    r.camera() = leak_cam;
    r.render();
    const Image vis = r.read_visibility("bench_mask", 1)[0];
    const Image exact = reference_visibility(r, ext)[0];
    const auto hits = primary_hits(rs, leak_cam, size);
    const float shadow_len = height / std::tan(glm::radians(std::max(elevation_deg, 0.01f)));
    const float band = std::min(0.3f, 0.5f * shadow_len);
    const float half_z = 0.4f;  // away from the box's side edges
    int leak = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const PixelHit& h = hits[i];
        if (h.instance != kGroundInstance) continue;
        const float edge = -0.5f * kWallThickness;
        if (h.p.x > edge || h.p.x < edge - band || std::abs(h.p.z) > half_z) continue;
        if (!metrics::lit(exact, i) && metrics::lit(vis, i)) ++leak;
    }
    const double pixel = 2.0 * double(cam_h) * std::tan(double(leak_cam.yfov) * 0.5) / double(size);
    const double leak_width = double(leak) * pixel * pixel / (2.0 * double(half_z));
    out.leak_texels = out.texel_world > 0.0 ? leak_width / out.texel_world : 0.0;
    return out;
}

}  // namespace facet::app::bench
