#include "bench/lib/bench_shadow_fit.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "bench/lib/bench_measure.h"
#include "core/raytrace/ray_scene.h"
#include "core/scene/default_scene.h"
#include "passes/shadow_fit.h"

namespace facet::app::bench {

namespace {

constexpr float kGroundX = 10.0f, kGroundZ = 7.0f;  // the built-in ground (default_scene.cpp)

graph::PipelineDesc fit_desc(const FitCase& c, int shadow_res) {
    const SweepPoint p{shadow_res, "pcf3", 1};
    graph::PipelineDesc d = point_desc(p);
    set(d, "shadow.fit=" + c.fit);
    std::ostringstream s;
    s << "shadow.shadow_distance=" << c.shadow_distance;
    set(d, s.str());
    set(d, "shadow.cascade_lambda=" + std::to_string(c.cascade_lambda));
    return with_mask(d, p);
}

// Light 0's texel size, computed as ShadowDepth does.
double texel_world(const Scene& scene, const Camera& cam, const FitCase& c, graph::Extent size,
                   int res) {
    const std::vector<int> casting = scene.shadow_light_indices();
    if (casting.empty()) return 0.0;
    const glm::vec3 dir = scene.lights[std::size_t(casting.front())].direction;
    if (c.fit == "scene") return passes::fit_directional_shadow(scene.bounds, dir, res).texel_world;
    const passes::ViewVolume v =
        passes::view_volume(cam, float(size.width) / float(std::max(size.height, 1)));
    if (c.cascades > 1)
        return passes::fit_cascades(scene.bounds, dir, v, c.shadow_distance, c.cascades,
                                    c.cascade_lambda, res)
            .boxes.front()
            .texel_world;
    return passes::fit_directional_shadow_to_view(scene.bounds, dir, v, v.znear, c.shadow_distance,
                                                  res)
        .texel_world;
}

// The exact reference lifts each shadow ray off its surface by rt::shadow_ray_offset(bounds):
// 1e-4 of the scene's radius. On the 50× ground that is 3 cm, 5 texels of the view-fitted map:
// the reference's own shadow tips move by ε / tan(elevation) and a finer map agrees less with
// it (measured: mismatch rising from 0.15 % to 0.36 % as the texel shrinks 4×). The spheres
// are the same as in the built-in scene, so the reference keeps the built-in scene's ε (still
// above the 2e-6 × |coordinate| floor the far ground needs).
float reference_offset_scale(const Scene& scene) {
    return rt::shadow_ray_offset(make_default_scene().bounds) / rt::shadow_ray_offset(scene.bounds);
}

// Images side by side (RGBA float, the same height).
Image side_by_side(const std::vector<const Image*>& parts) {
    Image out;
    out.is_float = true;
    out.channels = 4;
    out.height = parts.front()->height;
    for (const Image* p : parts)
        out.width += p->width;
    out.f32.assign(out.pixel_count() * 4, 1.0f);
    int x0 = 0;
    for (const Image* p : parts) {
        for (int y = 0; y < p->height; ++y)
            for (int x = 0; x < p->width; ++x)
                for (int ch = 0; ch < 4; ++ch)
                    out.f32[(std::size_t(y) * std::size_t(out.width) + std::size_t(x0 + x)) * 4 +
                            std::size_t(ch)] =
                        ch < p->channels
                            ? p->f32[(std::size_t(y) * std::size_t(p->width) + std::size_t(x)) *
                                         std::size_t(p->channels) +
                                     std::size_t(ch)]
                            : 1.0f;
        x0 += p->width;
    }
    return out;
}

}  // namespace

Scene model_on_ground_scene(float ground_scale) {
    Scene s = make_default_scene();
    // The last mesh is the ground (default_scene.h); its uv scale follows, so the texture
    // (none today) would keep its density.
    const int mat = s.meshes.back().material;
    MeshData plane =
        make_ground_plane(kGroundX * ground_scale, kGroundZ * ground_scale, ground_scale);
    plane.material = mat;
    plane.name = s.meshes.back().name;
    s.meshes.back() = std::move(plane);
    s.source = ground_scale == 1.0f
                   ? "<built-in>"
                   : "<model on ground x" + std::to_string(int(ground_scale)) + ">";
    s.update_bounds();
    return s;
}

std::vector<FitCase> shadow_fit_cases(float distance) {
    std::vector<FitCase> c = {{1.0f, "scene", 0.0f},
                              {1.0f, "view", distance},
                              {50.0f, "scene", 0.0f},
                              {50.0f, "view", 0.0f},
                              {50.0f, "view", distance}};
    for (float d : {6.0f, 8.0f, 15.0f, 20.0f})  // how the figure follows the distance
        if (d != distance) c.push_back({50.0f, "view", d});
    return c;
}

FitResult measure_fit(const FitCase& c, graph::Extent size, int shadow_res) {
    Scene scene = model_on_ground_scene(c.ground_scale);
    for (Light& l : scene.lights)
        l.shadow_cascades = c.cascades;
    const Camera cam = scene.cameras.front();  // the built-in camera, on the spheres
    FitResult res;
    res.c = c;
    res.shadow_res = shadow_res;
    res.texel_world = texel_world(scene, cam, c, size, shadow_res);
    const float offset_scale = reference_offset_scale(scene);
    Renderer r(std::move(scene), cam);
    graph::PipelineDesc ref = reference_mask_desc();
    set(ref, "exact_shadow.offset_scale=" + std::to_string(offset_scale));
    r.use(ref, size);
    r.render();
    const std::vector<Image> exact = r.read_visibility("visibility", compared_lights(r.scene()));
    r.use(fit_desc(c, shadow_res), size);
    r.render();
    const std::vector<Image> vis = r.read_visibility("bench_mask", compared_lights(r.scene()));
    res.mismatch_pct = metrics::shadow_mismatch(vis, exact).percent;
    if (const char* dir = std::getenv("FACET_BENCH_DUMP"); dir && *dir) {  // the masks, per light
        std::filesystem::create_directories(dir);
        std::ostringstream tag;
        tag << "fit_ground" << c.ground_scale << "_" << c.fit << "_d" << c.shadow_distance << "_c"
            << c.cascades;
        for (std::size_t i = 0; i < vis.size(); ++i) {
            save_png(std::filesystem::path(dir) /
                         (tag.str() + "_mask" + std::to_string(i) + ".png"),
                     vis[i]);
            save_png(std::filesystem::path(dir) /
                         (tag.str() + "_exact" + std::to_string(i) + ".png"),
                     exact[i]);
        }
    }
    res.ldr = r.read("ldr");
    return res;
}

void run_shadow_fit(const std::filesystem::path& out_dir, graph::Extent size, std::ostream& out) {
    const float distance = 10.0f;  // the spheres and their shadows, seen from the built-in camera
    const int shadow_res = 2048;   // ShadowDepth's default
    std::ofstream csv(out_dir / "shadow_fit.csv");
    if (!csv) throw std::runtime_error("cannot write " + (out_dir / "shadow_fit.csv").string());
    csv << "ground_scale,fit,shadow_distance,shadow_res,width,height,texel_world,mismatch_pct\n";
    std::vector<FitResult> results;
    for (const FitCase& c : shadow_fit_cases(distance)) {
        FitResult r = measure_fit(c, size, shadow_res);
        csv << c.ground_scale << "," << c.fit << "," << c.shadow_distance << "," << shadow_res
            << "," << size.width << "," << size.height << "," << std::setprecision(6)
            << r.texel_world << "," << r.mismatch_pct << "\n";
        out << "bench: shadow fit, ground x" << c.ground_scale << " fit " << c.fit << " distance "
            << c.shadow_distance << ": texel " << r.texel_world << ", mismatch " << r.mismatch_pct
            << "%\n";
        results.push_back(std::move(r));
    }
    // The picture: the large ground, whole-scene fit | view fit | exact reference frame.
    Scene large = model_on_ground_scene(50.0f);
    const Camera cam = large.cameras.front();
    Renderer ref(std::move(large), cam);
    graph::PipelineDesc ref_desc = load_desc(pipeline_path("reference.json"));
    set(ref_desc,
        "exact_shadow.offset_scale=" + std::to_string(reference_offset_scale(ref.scene())));
    ref.use(ref_desc, size);
    ref.render();
    const Image exact = ref.read("ldr");
    const Image& scene_fit = results[2].ldr;
    const Image& view_fit =
        results[4].ldr;  // shadow_fit_cases: [2] scene fit, [4] view fit at `distance`
    save_png(out_dir / "shadow_fit.png", side_by_side({&scene_fit, &view_fit, &exact}));
    out << "bench: wrote " << (out_dir / "shadow_fit.csv").string() << " and shadow_fit.png\n";
}

}  // namespace facet::app::bench
