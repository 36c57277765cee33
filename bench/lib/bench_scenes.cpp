// The benchmark's scenes, sweep points and the Pareto front.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "app/paths.h"
#include "app/scene_loader.h"
#include "bench/lib/bench.h"
#include "core/gl/gl.h"
#include "core/log.h"
#include "core/scene/default_scene.h"

namespace facet::app::bench {

BenchScene builtin_scene() {
    BenchScene s;
    s.name = "builtin";
    s.scene = make_default_scene();
    s.camera = choose_camera(s.scene, SceneSetup{}, 16.0f / 9.0f);
    return s;
}

std::filesystem::path default_assets_dir() {
    if (const char* env = std::getenv("FACET_ASSETS"); env && *env) return env;
    return facet_root() / ".." / "shared" / "assets";
}

std::vector<BenchScene> asset_scenes(const std::filesystem::path& dir) {
    const std::pair<const char*, const char*> files[] = {
        {"damaged_helmet", "damaged_helmet/glTF-Binary/DamagedHelmet.glb"},
        {"sci_fi_case", "sketchfab_sci_fi_case/sci_fi_case.glb"},
    };
    std::vector<BenchScene> out;
    for (const auto& [name, rel] : files) {
        const auto path = dir / rel;
        if (!std::filesystem::exists(path)) {
            log::info("bench: {} not found, skipping {}", path.string(), name);
            continue;
        }
        SceneSetup setup;
        setup.path = path.string();
        BenchScene s;
        s.name = name;
        s.scene =
            load_scene(setup);  // the same import and default lights as `facet render --scene`
        // The view the recorded sweeps (docs/bench) were measured from, pinned: the old
        // default orbit of a file without a camera (from the front, 10° up, the bounding
        // sphere filling 1/1.1 of the height), not today's framing view.
        s.camera = s.scene.uses_default_camera ? orbit_camera(s.scene.bounds, 0.0f, 10.0f,
                                                              1.1f / std::sin(glm::radians(22.5f)))
                                               : choose_camera(s.scene, setup, 16.0f / 9.0f);
        out.push_back(std::move(s));
    }
    return out;
}

int actual_samples(int requested) {
    if (requested <= 1) return 1;
    GLint count = 0;
    glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, GL_RGBA16F, GL_NUM_SAMPLE_COUNTS, 1, &count);
    std::vector<GLint> counts(std::size_t(std::max(count, 0)));
    if (count > 0)
        glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, GL_RGBA16F, GL_SAMPLES, count,
                              counts.data());
    int best = 0;
    for (GLint c : counts)  // listed in descending order; take the smallest ≥ requested
        if (c >= requested && (best == 0 || c < best)) best = c;
    return best ? best : requested;
}

SweepPoint default_point() {
    return {2048, "pcf3", 4};
}

std::vector<SweepPoint> full_sweep() {
    std::vector<SweepPoint> v;
    for (int res : {512, 1024, 2048, 4096})
        for (const char* f : {"hard", "pcf3", "pcf5", "poisson16"})
            for (int msaa : {1, 2, 4})
                v.push_back({res, f, msaa});
    return v;
}

std::vector<SweepPoint> quick_sweep() {
    return {default_point(), {1024, "hard", 1}, {4096, "pcf5", 4}, {512, "poisson16", 2}};
}

std::vector<std::string> point_sets(const SweepPoint& p) {
    std::vector<std::string> s = {"shadow.resolution=" + std::to_string(p.shadow_res)};
    if (p.filter == "hard") {
        s.push_back("forward.shadow_filter=hard");
    } else if (p.filter == "pcf3" || p.filter == "pcf5") {
        s.push_back("forward.shadow_filter=pcf");
        s.push_back(std::string("forward.pcf_radius=") + (p.filter == "pcf3" ? "1" : "2"));
    } else {
        // 16 rotated Poisson taps over a radius-2 disk: the 5×5 PCF footprint with 16 taps, not 25.
        s.push_back("forward.shadow_filter=poisson");
        s.push_back("forward.pcf_radius=2");
        s.push_back("forward.poisson_samples=16");
    }
    return s;
}

std::string point_label(const SweepPoint& p) {
    return std::to_string(p.shadow_res) + " " + p.filter + " " + std::to_string(p.msaa) + "x";
}

Scene lights_scene(int lights) {
    Scene s = make_default_scene();
    s.lights.clear();
    for (int i = 0; i < lights; ++i) {
        // Spread around the sky so every map covers the scene differently; total light constant.
        auto l = light_from_angles(360.0f * float(i) / float(std::max(lights, 1)) + 20.0f,
                                   35.0f + 5.0f * float(i % 4), 4.0f / float(lights));
        l.name = "light " + std::to_string(i);
        s.lights.push_back(l);
    }
    return s;
}

Scene triangles_scene(std::size_t triangles, int grid) {
    // grid² instances of one sphere plus the ground; a sphere of r rings and 2r segments has
    // 2·(2r)·(r−1) triangles: r = (1 + √(1 + per)) / 2 for `per` triangles a sphere.
    const double per = double(triangles) / double(grid * grid);
    const int rings = std::max(3, int(std::lround((1.0 + std::sqrt(1.0 + per)) / 2.0)));
    Scene s;
    s.source = "<triangles>";
    Material m;
    m.name = "sphere";
    m.base_color_factor = glm::vec4(0.7f, 0.7f, 0.72f, 1.0f);
    m.metallic_factor = 0.0f;
    m.roughness_factor = 0.5f;
    s.materials.push_back(m);
    MeshData sphere = make_uv_sphere(1.0f, 2 * rings, rings);
    sphere.material = 0;
    s.meshes.push_back(std::move(sphere));
    const float spacing = 1.0f, r = 0.4f;
    for (int z = 0; z < grid; ++z)
        for (int x = 0; x < grid; ++x) {
            MeshInstance inst;
            inst.mesh = 0;
            const glm::vec3 p((float(x) - float(grid - 1) * 0.5f) * spacing, r,
                              (float(z) - float(grid - 1) * 0.5f) * spacing);
            inst.transform = glm::scale(glm::translate(glm::mat4(1.0f), p), glm::vec3(r));
            s.instances.push_back(inst);
        }
    Material g;
    g.name = "ground";
    g.base_color_factor = glm::vec4(0.55f, 0.55f, 0.55f, 1.0f);
    g.metallic_factor = 0.0f;
    g.roughness_factor = 0.85f;
    s.materials.push_back(g);
    MeshData plane =
        make_ground_plane(float(grid) * spacing + 2.0f, float(grid) * spacing + 2.0f, 1.0f);
    plane.material = 1;
    s.meshes.push_back(std::move(plane));
    MeshInstance gi;
    gi.mesh = 1;
    s.instances.push_back(gi);
    s.lights = default_lights();
    s.update_bounds();
    s.cameras.push_back(orbit_camera(s.bounds, 25.0f, 35.0f, 2.2f));
    return s;
}

std::vector<bool> pareto_front(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<int>& same) {
    const std::size_t n = std::min(x.size(), y.size());
    std::vector<bool> front(n, true);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n && front[i]; ++j) {
            if (i == j) continue;
            if (i < same.size() && j < same.size() && same[i] == same[j]) continue;
            const bool no_worse = x[j] <= x[i] && y[j] <= y[i];
            const bool better = x[j] < x[i] || y[j] < y[i];
            if (no_worse && better) front[i] = false;
        }
    return front;
}

}  // namespace facet::app::bench
