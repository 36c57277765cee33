#include "bench/lib/bench_measure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/log.h"

#include "app/paths.h"

namespace facet::app::bench {

int compared_lights(const Scene& scene) {
    return int(std::min<std::size_t>(scene.lights.size(), 8));
}

std::string pipeline_path(const std::string& file) {
    return (facet_root() / "pipelines" / file).string();
}

graph::PipelineDesc point_desc(const SweepPoint& p) {
    graph::PipelineDesc d =
        load_desc(pipeline_path(p.msaa > 1 ? "forward.json" : "forward_nomsaa.json"));
    if (p.msaa > 1) {
        set_samples(d, "hdr_ms", p.msaa);
        set_samples(d, "depth_ms", p.msaa);
    }
    for (const auto& s : point_sets(p))
        set(d, s);
    return d;
}

graph::PipelineDesc with_mask(graph::PipelineDesc d, const SweepPoint& p) {
    graph::PassDesc mask;
    mask.name = "bench_mask";
    mask.type = "ShadowMask";
    mask.side_effect = true;
    // Fields by name: a positional {name, array, {}} would set the mip level fields too.
    graph::SlotRef maps, out;
    maps.resource = "shadow_map";
    maps.array = true;
    out.resource = "bench_mask";
    mask.inputs["shadow_maps"] = maps;
    graph::SlotRef views = maps;  // the records that go with the maps (passes/shadow_view.h)
    views.resource = "shadow_view";
    mask.inputs["shadow_views"] = views;
    // Point lights' cubes too, when the pipeline renders them (without, a point light's mask
    // was "unshadowed": its whole shadow counted as mismatch).
    if (std::any_of(d.passes.begin(), d.passes.end(),
                    [](const graph::PassDesc& p) { return p.type == "PointShadowDepth"; })) {
        graph::SlotRef cubes;
        cubes.resource = "shadow_cube";
        cubes.array = true;
        mask.inputs["shadow_cubes"] = cubes;
        graph::SlotRef cube_views = cubes;
        cube_views.resource = "shadow_cube_view";
        mask.inputs["shadow_cube_views"] = cube_views;
    }
    mask.outputs["mask"] = out;
    d.passes.push_back(mask);
    for (auto s : point_sets(p))
        if (s.rfind("forward.", 0) == 0) set(d, "bench_mask." + s.substr(8));
    return d;
}

graph::PipelineDesc reference_mask_desc() {
    return parse_desc(R"({"pipeline": "reference_mask",
        "passes": [{"name": "exact_shadow", "type": "ReferenceShadow", "outputs": {"visibility": "visibility"}}],
        "output": "visibility"})",
                      "<reference_mask>");
}

std::vector<Image> reference_visibility(Renderer& r, graph::Extent size) {
    r.use(reference_mask_desc(), size);
    r.render();
    return r.read_visibility("visibility", compared_lights(r.scene()));
}

Reference render_reference(Renderer& r, graph::Extent size) {
    Reference ref;
    r.use(load_desc(pipeline_path("reference.json")), size);
    const auto t0 = std::chrono::steady_clock::now();
    r.render();
    glFinish();
    ref.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ref.hdr = r.read("hdr");
    ref.ldr = r.read("ldr");
    ref.vis = reference_visibility(r, size);
    return ref;
}

metrics::Mismatch mask_mismatch(Renderer& r, const SweepPoint& p, graph::Extent size,
                                const std::vector<Image>& reference_vis) {
    r.use(with_mask(point_desc(p), p), size);
    r.render();
    const auto vis = r.read_visibility("bench_mask", compared_lights(r.scene()));
    return metrics::shadow_mismatch(vis, reference_vis);
}

PointResult measure_point(Renderer& r, const SweepPoint& p, graph::Extent size,
                          const Reference& ref, int warmup, int frames) {
    PointResult res;
    res.point = p;
    // Timed without the measuring pass: the frame is exactly the pipeline's.
    r.use(point_desc(p), size);
    res.timing = r.time_frames(warmup, frames);
    r.use(with_mask(point_desc(p), p), size);
    r.render();
    const Image hdr = r.read("hdr");
    res.rmse = metrics::rmse_rgb(hdr, ref.hdr, kRmseClamp);
    res.rmse_raw = metrics::rmse_rgb(hdr, ref.hdr).rmse;
    res.rmse_unit = metrics::rmse_rgb(hdr, ref.hdr, 1.0f).rmse;
    res.rel_rmse = metrics::rel_rmse_rgb(hdr, ref.hdr);
    dump_error(point_label(p), hdr, ref.hdr);
    res.psnr_db = metrics::psnr_display(r.read("ldr"), ref.ldr);
    res.mismatch = metrics::shadow_mismatch(
        r.read_visibility("bench_mask", compared_lights(r.scene())), ref.vis);
    return res;
}

void dump_error(const std::string& tag, const Image& a, const Image& b) {
    const char* dir = std::getenv("FACET_BENCH_DUMP");
    if (!dir || !*dir || a.width != b.width || a.height != b.height) return;
    std::filesystem::create_directories(dir);
    std::string name = tag;
    std::replace(name.begin(), name.end(), ' ', '_');
    const std::filesystem::path base = std::filesystem::path(dir) / name;
    save_exr(base.string() + "_hdr.exr", a);
    save_exr(base.string() + "_ref.exr", b);
    Image err;
    err.width = a.width;
    err.height = a.height;
    err.channels = 1;
    err.is_float = true;
    err.f32.resize(a.pixel_count());
    std::vector<double> sq(a.pixel_count());
    double mean_d[3] = {0, 0, 0}, mean_ref = 0.0, total = 0.0;
    std::size_t bright = 0;
    for (std::size_t p = 0; p < a.pixel_count(); ++p) {
        double e = 0.0, s = 0.0, lum = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double x = a.f32[p * std::size_t(a.channels) + std::size_t(c)];
            const double y = b.f32[p * std::size_t(b.channels) + std::size_t(c)];
            e += std::abs(x - y);
            s += (x - y) * (x - y);
            mean_d[c] += x - y;
            lum = std::max(lum, y);
        }
        mean_ref += lum;
        bright += lum > 16.0 ? 1 : 0;
        err.f32[p] = float(std::min(1.0, 4.0 * e));
        sq[p] = std::isfinite(s) ? s : 0.0;
        total += sq[p];
    }
    save_png(base.string() + "_err.png", err);
    std::vector<double> sorted = sq;
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    auto share = [&](double fraction) {
        const std::size_t n =
            std::max<std::size_t>(1, std::size_t(fraction * double(sorted.size())));
        double s = 0.0;
        for (std::size_t i = 0; i < n && i < sorted.size(); ++i)
            s += sorted[i];
        return total > 0.0 ? 100.0 * s / total : 0.0;
    };
    const double n = double(a.pixel_count());
    double top10 = 0.0;
    for (std::size_t i = 0; i < 10 && i < sorted.size(); ++i)
        top10 += sorted[i];
    log::info("bench dump {}: raw RMSE {}; top 10 px carry {}% of the squared error, top 0.1% {}%, "
              "top 1% {}%; "
              "{} px with reference > 16; mean signed diff (hdr - ref) R {} G {} B {}; mean "
              "reference max-channel {}",
              tag, std::sqrt(total / (3.0 * n)), total > 0 ? 100.0 * top10 / total : 0.0,
              share(0.001), share(0.01), bright, mean_d[0] / n, mean_d[1] / n, mean_d[2] / n,
              mean_ref / n);
}

}  // namespace facet::app::bench
