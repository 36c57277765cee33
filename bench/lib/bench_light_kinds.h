#pragma once
// Shadows of every light kind and of cascades, measured against exact visibility (Embree shadow
// rays: towards the direction for a directional light, towards the position for a spot or point
// light, passes/reference_shadow.cpp):
//  - the built-in scene lit by one light of each kind (its key light; a spot light aimed at the
//    spheres; a point light above them): the shadow-mask mismatch of the default pipeline's maps
//    (ShadowDepth 2048², PointShadowDepth 512² faces, pcf3), shadow_kinds.csv;
//  - the model on a large ground (bench/lib/bench_shadow_fit.h) with 1..4 cascades over the
//  camera's
//    whole depth (shadow_distance 0): mismatch and frame time (median, min, max),
//    shadow_cascades.csv.
// Used by `facet bench` (with the shadow-fit part) and tests/stability.
#include <filesystem>
#include <ostream>
#include <string>

#include "bench/lib/bench.h"
#include "bench/lib/bench_runner.h"
#include "core/scene/scene.h"

namespace facet::app::bench {

// The built-in scene with its lights replaced by one light of `kind`: "directional" (the
// built-in key light alone), "spot" or "point".
Scene light_kind_scene(const std::string& kind);

struct KindResult {
    std::string kind;
    int shadow_res = 0;  // 2D map side, or cube face side
    double mismatch_pct = 0.0;
};
// `cube_res`: PointShadowDepth's face size (the default pipeline's: 512).
KindResult measure_light_kind(const std::string& kind, graph::Extent size, int cube_res = 512);

struct CascadeResult {
    int cascades = 1;
    double texel_world = 0.0;  // the first cascade's
    double mismatch_pct = 0.0;
    FrameTiming timing;  // the frame without the measuring pass
};
CascadeResult measure_cascades(int cascades, graph::Extent size, int shadow_res, int warmup,
                               int frames);

void run_light_kinds(const std::filesystem::path& out_dir, graph::Extent size, std::ostream& out);

}  // namespace facet::app::bench
