#include "app/bench_measure.h"

#include <chrono>

#include "app/paths.h"

namespace facet::app::bench {

int compared_lights(const Scene& scene) { return int(std::min<std::size_t>(scene.lights.size(), 8)); }

std::string pipeline_path(const std::string& file) { return (facet_root() / "pipelines" / file).string(); }

graph::PipelineDesc point_desc(const SweepPoint& p) {
    graph::PipelineDesc d = load_desc(pipeline_path(p.msaa > 1 ? "forward.json" : "forward_nomsaa.json"));
    if (p.msaa > 1) {
        set_samples(d, "hdr_ms", p.msaa);
        set_samples(d, "depth_ms", p.msaa);
    }
    for (const auto& s : point_sets(p)) set(d, s);
    return d;
}

graph::PipelineDesc with_mask(graph::PipelineDesc d, const SweepPoint& p) {
    graph::PassDesc mask;
    mask.name = "bench_mask";
    mask.type = "ShadowMask";
    mask.side_effect = true;
    mask.inputs["shadow_maps"] = graph::SlotRef{"shadow_map", true, {}};
    mask.outputs["mask"] = graph::SlotRef{"bench_mask", false, {}};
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

PointResult measure_point(Renderer& r, const SweepPoint& p, graph::Extent size, const Reference& ref,
                          int warmup, int frames) {
    PointResult res;
    res.point = p;
    // Timed without the measuring pass: the frame is exactly the pipeline's.
    r.use(point_desc(p), size);
    res.timing = r.time_frames(warmup, frames);
    r.use(with_mask(point_desc(p), p), size);
    r.render();
    res.rmse = metrics::rmse_rgb(r.read("hdr"), ref.hdr, kRmseClamp);
    res.psnr_db = metrics::psnr_display(r.read("ldr"), ref.ldr);
    res.mismatch = metrics::shadow_mismatch(r.read_visibility("bench_mask", compared_lights(r.scene())), ref.vis);
    return res;
}

}  // namespace facet::app::bench
