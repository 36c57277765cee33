#include "tests/passes/test_scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/default_scene.h"
#include "passes/shadow_sets.h"

namespace facet::test {

MeshData make_box(glm::vec3 h) {
    MeshData m;
    m.name = "box";
    // Each face: normal, tangent (along +u), and the two in-plane axes.
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                           {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                           {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    for (const Face& f : faces) {
        const auto base = std::uint32_t(m.vertices.size());
        const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            Vertex vx;
            vx.position = (f.n + f.u * c.x + f.v * c.y) * h;
            vx.normal = f.n;
            vx.uv0 = vx.uv1 = glm::vec2(c.x * 0.5f + 0.5f, 0.5f - c.y * 0.5f);
            vx.tangent = glm::vec4(f.u, 1.0f);  // B = N × T = v (image up)
            m.vertices.push_back(vx);
        }
        // u × v = n, so (0,1,2) is counter-clockwise seen from outside.
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
            m.indices.push_back(base + i);
    }
    m.local_bounds = compute_bounds(m.vertices);
    return m;
}

MeshData make_quad(float w, float hgt) {
    MeshData m;
    m.name = "quad";
    const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        Vertex vx;
        vx.position = glm::vec3(c.x * w * 0.5f, c.y * hgt * 0.5f, 0.0f);
        vx.normal = {0, 0, 1};
        vx.uv0 = vx.uv1 = glm::vec2(c.x * 0.5f + 0.5f, 0.5f - c.y * 0.5f);
        vx.tangent = {1, 0, 0, 1};
        m.vertices.push_back(vx);
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    m.local_bounds = compute_bounds(m.vertices);
    return m;
}

int add_object(Scene& scene, MeshData mesh, const Material& material, const glm::mat4& transform) {
    scene.materials.push_back(material);
    mesh.material = int(scene.materials.size()) - 1;
    if (!mesh.local_bounds.valid()) mesh.local_bounds = compute_bounds(mesh.vertices);
    scene.meshes.push_back(std::move(mesh));
    MeshInstance inst;
    inst.mesh = int(scene.meshes.size()) - 1;
    inst.transform = transform;
    scene.instances.push_back(inst);
    scene.update_bounds();
    return int(scene.instances.size()) - 1;
}

Material flat_material(glm::vec3 base, float metallic, float roughness) {
    Material m;
    m.name = "flat";
    m.base_color_factor = glm::vec4(base, 1.0f);
    m.metallic_factor = metallic;
    m.roughness_factor = roughness;
    return m;
}

Scene plane_and_box_scene(const std::vector<DirectionalLight>& lights, bool with_box) {
    Scene s;
    s.source = "<test plane+box>";
    add_object(s, make_ground_plane(10.0f, 10.0f, 1.0f), flat_material(glm::vec3(0.7f), 0.0f, 0.8f),
               glm::mat4(1.0f));
    if (with_box)
        add_object(s, make_box(glm::vec3(0.5f)),
                   flat_material(glm::vec3(0.5f, 0.4f, 0.3f), 0.0f, 0.6f),
                   glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.5f, 0)));
    s.lights = lights;
    s.update_bounds();
    return s;
}

Camera look_camera(glm::vec3 eye, glm::vec3 target, float znear, float zfar, float yfov_deg) {
    Camera c;
    c.position = eye;
    c.target = target;
    c.znear = znear;
    c.zfar = zfar;
    c.yfov = glm::radians(yfov_deg);
    return c;
}

std::unique_ptr<TestFrame> make_frame(Scene scene, const Camera& camera, graph::Extent size) {
    auto f = std::make_unique<TestFrame>();
    f->scene = std::move(scene);
    f->scene.update_bounds();
    f->gpu = std::make_unique<GpuScene>(f->scene);
    f->size = size;
    f->frame.scene = &f->scene;
    f->frame.gpu = f->gpu.get();
    f->frame.camera = camera;
    f->frame.view = camera.view();
    f->frame.projection = camera.projection(float(size.width) / float(size.height));
    f->frame.screen = size;
    f->frame.unjittered_projection = f->frame.projection;
    return f;
}

Ray pixel_ray(const TestFrame& f, int x, int y) {
    const glm::mat4 inv = glm::inverse(f.view_proj());
    const float nx = (float(x) + 0.5f) / float(f.size.width) * 2.0f - 1.0f;
    const float ny = (float(y) + 0.5f) / float(f.size.height) * 2.0f - 1.0f;
    glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    a /= a.w;
    b /= b.w;
    return {glm::vec3(a), glm::normalize(glm::vec3(b - a))};
}

std::optional<glm::ivec2> project(const TestFrame& f, glm::vec3 world) {
    const glm::vec4 c = f.view_proj() * glm::vec4(world, 1.0f);
    if (c.w <= 0.0f) return std::nullopt;
    const glm::vec3 ndc = glm::vec3(c) / c.w;
    const int x = int(std::floor((ndc.x * 0.5f + 0.5f) * float(f.size.width)));
    const int y = int(std::floor((ndc.y * 0.5f + 0.5f) * float(f.size.height)));
    if (x < 0 || y < 0 || x >= f.size.width || y >= f.size.height) return std::nullopt;
    return glm::ivec2(x, y);
}

ForwardRun::ForwardRun(TestFrame& tf, const ForwardOptions& o) {
    graph::FrameData& frame = tf.frame;
    std::vector<graph::TextureView> maps, cubes;
    std::vector<graph::BufferView> map_views, cube_views;
    if (o.shadows) {
        // As the executor realizes `shadow_map[]` and `shadow_cube[]`: one layered texture each,
        // an instance per layer (a cube per point light).
        // Each instance's record (`shadow_view[]`) goes with its map.
        const auto run_set = [&](const std::vector<int>& lights, const char* type, bool cube,
                                 std::vector<graph::TextureView>& views,
                                 std::vector<graph::BufferView>& records) {
            if (lights.empty()) return;
            std::vector<std::unique_ptr<PassHarness>> hs;
            for (std::size_t i = 0; i < lights.size(); ++i) {
                auto h = std::make_unique<PassHarness>(type, std::string(type) + "[" +
                                                                 std::to_string(i) + "]");
                for (const auto& [k, v] : (cube ? o.point_shadow_params : o.shadow_params))
                    h->set(k, v);
                h->set_light(lights[i], int(i));
                hs.push_back(std::move(h));
            }
            const int res = hs.front()->pass().params.get_int("resolution");
            const int per = cube ? 6 : 1;
            graph::ResolvedDesc d{graph::Format::Depth32F,  res,  res, 1,
                                  per * int(lights.size()), cube, true};
            arrays_.push_back(make_texture(d, std::string("test/") + type));
            for (std::size_t i = 0; i < lights.size(); ++i) {
                graph::TextureView v = arrays_.back().view;
                v.desc.layers = per;
                v.desc.array = false;
                v.layer = int(i) * per;
                views.push_back(hs[i]->output_layer("depth", v));
                records.push_back(hs[i]->buffer_output("view"));
                hs[i]->run(frame);
                shadow_.push_back(std::move(hs[i]));
            }
        };
        run_set(passes::map_shadow_lights(&tf.scene), "ShadowDepth", false, maps, map_views);
        run_set(passes::cube_shadow_lights(&tf.scene), "PointShadowDepth", true, cubes, cube_views);
    }
    auto fw = std::make_unique<PassHarness>("PBRForward", "forward");
    for (const auto& [k, v] : o.forward_params)
        fw->set(k, v);
    fw->input_array("shadow_maps", maps);
    fw->input_array("shadow_cubes", cubes);
    fw->input_buffers("shadow_views", map_views);
    fw->input_buffers("shadow_cube_views", cube_views);
    const int w = tf.size.width, h = tf.size.height;
    const auto& color = fw->output("color", {o.format, w, h, o.samples, 1});
    const auto& depth = fw->output("depth", {graph::Format::Depth32F, w, h, o.samples, 1});
    fw->run(frame);
    graph::TextureView result = color;
    if (o.samples > 1) {
        auto rs = std::make_unique<PassHarness>("MSAAResolve", "resolve");
        rs->input("src", color);
        rs->input("depth_src", depth);
        result = rs->output("dst", {o.format, w, h, 1, 1});
        rs->run(frame);
        resolve_.push_back(std::move(rs));
    }
    forward_.push_back(std::move(fw));
    pixels_ = read_rgba(result);
    width_ = w;
}

glm::vec4 ForwardRun::pixel(int x, int y) const {
    const std::size_t i = (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 4;
    return {pixels_[i], pixels_[i + 1], pixels_[i + 2], pixels_[i + 3]};
}

const graph::TextureView& ForwardRun::hdr() const {
    return resolve_.empty() ? *forward_[0]->output(std::string_view("color"))
                            : *resolve_[0]->output(std::string_view("dst"));
}

const graph::TextureView& ForwardRun::depth() const {
    return *forward_[0]->output(std::string_view("depth"));
}

std::vector<graph::TextureView> ForwardRun::shadow_maps() const {
    std::vector<graph::TextureView> v;
    for (const auto& s : shadow_)
        v.push_back(*s->output(std::string_view("depth")));
    return v;
}

std::vector<graph::BufferView> ForwardRun::shadow_views() const {
    std::vector<graph::BufferView> v;
    for (const auto& s : shadow_)
        if (const graph::BufferView* b = s->output_buffer("view")) v.push_back(*b);
    return v;
}

std::vector<passes::ShadowViewRecord> ForwardRun::shadow_records() const {
    std::vector<passes::ShadowViewRecord> v;
    for (const auto& s : shadow_)
        if (const graph::BufferView* b = s->output_buffer("view"))
            if (const auto* r = b->as<passes::ShadowViewRecord>()) v.push_back(*r);
    return v;
}

}  // namespace facet::test
