#include "bench/lib/bench_light_kinds.h"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "bench/lib/bench_measure.h"
#include "bench/lib/bench_shadow_fit.h"
#include "core/scene/default_scene.h"
#include "passes/shadow_fit.h"

namespace facet::app::bench {

Scene light_kind_scene(const std::string& kind) {
    Scene s = make_default_scene();
    Light key = s.lights.front();
    s.lights.clear();
    if (kind == "spot") {
        // Above and in front of the spheres, aimed at their centre: a cone that holds them and
        // their shadows on the ground (outer 50°).
        key = Light{};
        key.type = LightType::Spot;
        key.position = {1.5f, 4.0f, 2.5f};
        key.direction = glm::normalize(glm::vec3(0.0f, 0.35f, 0.0f) - key.position);
        key.intensity = 60.0f;
        key.inner_cone_angle = glm::radians(35.0f);
        key.outer_cone_angle = glm::radians(50.0f);
    } else if (kind == "point") {
        key = Light{};
        key.type = LightType::Point;
        key.position = {0.5f, 2.5f, 0.8f};
        key.intensity = 40.0f;
    } else if (kind != "directional") {
        throw std::invalid_argument("light_kind_scene: unknown kind " + kind);
    }
    key.casts_shadow = true;
    s.lights.push_back(key);
    s.uses_default_lights = false;
    return s;
}

KindResult measure_light_kind(const std::string& kind, graph::Extent size, int cube_res) {
    Scene scene = light_kind_scene(kind);
    const Camera cam = scene.cameras.front();
    Renderer r(std::move(scene), cam);
    const std::vector<Image> exact = reference_visibility(r, size);
    const SweepPoint p{2048, "pcf3", 1};
    graph::PipelineDesc d = point_desc(p);
    set(d, "point_shadow.resolution=" + std::to_string(cube_res));
    r.use(with_mask(d, p), size);
    r.render();
    const auto vis = r.read_visibility("bench_mask", compared_lights(r.scene()));
    KindResult res;
    res.kind = kind;
    res.shadow_res = kind == "point" ? cube_res : p.shadow_res;
    res.mismatch_pct = metrics::shadow_mismatch(vis, exact).percent;
    return res;
}

CascadeResult measure_cascades(int cascades, graph::Extent size, int shadow_res, int warmup,
                               int frames) {
    FitCase c{50.0f, "view", 0.0f, cascades, 0.75f};
    const FitResult fit = measure_fit(c, size, shadow_res);
    CascadeResult res;
    res.cascades = cascades;
    res.texel_world = fit.texel_world;
    res.mismatch_pct = fit.mismatch_pct;
    Scene scene = model_on_ground_scene(50.0f);
    for (Light& l : scene.lights)
        l.shadow_cascades = cascades;
    const Camera cam = scene.cameras.front();
    Renderer r(std::move(scene), cam);
    graph::PipelineDesc d = point_desc({shadow_res, "pcf3", 1});
    set(d, "shadow.fit=view");
    set(d, "shadow.shadow_distance=0");
    r.use(d, size);
    res.timing = r.time_frames(warmup, frames);
    return res;
}

void run_light_kinds(const std::filesystem::path& out_dir, graph::Extent size, std::ostream& out) {
    auto open = [&](const char* name) {
        std::ofstream f(out_dir / name);
        if (!f) throw std::runtime_error("cannot write " + (out_dir / name).string());
        return f;
    };
    std::ofstream kinds = open("shadow_kinds.csv");
    kinds << "scene,kind,shadow_res,width,height,mismatch_pct\n";
    const std::pair<const char*, int> cases[] = {
        {"directional", 512}, {"spot", 512}, {"point", 512}, {"point", 2048}};
    for (const auto& [kind, cube_res] : cases) {
        const KindResult k = measure_light_kind(kind, size, cube_res);
        kinds << "builtin," << k.kind << "," << k.shadow_res << "," << size.width << ","
              << size.height << "," << std::setprecision(4) << k.mismatch_pct << "\n";
        out << "bench: shadow kinds, " << k.kind << " (" << k.shadow_res << "): mismatch "
            << k.mismatch_pct << "%\n";
    }
    std::ofstream casc = open("shadow_cascades.csv");
    casc << "scene,cascades,cascade_lambda,shadow_distance,shadow_res,width,height,texel_world,"
            "mismatch_pct,"
            "frame_median_ms,frame_min_ms,frame_max_ms,shadow_gpu_ms,frames\n";
    const int shadow_res = 2048, warmup = 2, frames = 7;
    for (int n = 1; n <= 4; ++n) {
        const CascadeResult c = measure_cascades(n, size, shadow_res, warmup, frames);
        double shadow_ms = 0.0;
        for (const auto& p : c.timing.report.passes)
            if (p.type == "ShadowDepth") shadow_ms += p.gpu_ms;
        casc << "ground50," << n << ",0.75,0," << shadow_res << "," << size.width << ","
             << size.height << "," << std::setprecision(5) << c.texel_world << "," << c.mismatch_pct
             << "," << c.timing.median_ms << "," << c.timing.min_ms << "," << c.timing.max_ms << ","
             << shadow_ms << "," << c.timing.frames << "\n";
        out << "bench: cascades " << n << ": mismatch " << c.mismatch_pct << "%, frame "
            << c.timing.median_ms << " ms (" << c.timing.min_ms << "-" << c.timing.max_ms << ")\n";
    }
    out << "bench: wrote shadow_kinds.csv and shadow_cascades.csv in " << out_dir.string() << "\n";
}

}  // namespace facet::app::bench
