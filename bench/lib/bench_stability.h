#pragma once
// Where shadow maps fail, measured against exact visibility: acne (self-shadowing of a lit
// plane) and leak (light reaching the ground under an occluder's contact edge, "peter-panning")
// against light elevation, for bias settings. Used by the stability tests and `facet bench`.
//
// The set-up: a thin wall (0.02 × 1 × 1, facing the light) on an 8 × 8 ground plane, the light
// arriving from +x at elevation e, a camera straight above. Acne: the fraction of ground pixels
// in a patch on the lit (+x) side, far from the wall, whose shadow-map visibility is below 1.
// Leak: the ground area just beside the wall's shadowed (−x) contact edge that exact visibility
// shadows but the shadow map lights (visibility ≥ 0.5), divided by the edge length: the width
// of the lit gap ("peter-panning"), in shadow texels.
#include <string>
#include <vector>

#include "bench/lib/bench_runner.h"
#include "core/scene/scene.h"

namespace facet::app::bench {

struct BiasSetting {
    std::string name;
    float constant = 0.5f, slope = 1.5f, normal = 1.0f;  // ShadowDepth's bias_* params
};
// "default" (ShadowDepth's declared defaults), "none", "constant_only", "no_normal", "large"
// (4 texels of every bias: leaks).
std::vector<BiasSetting> bias_settings();
BiasSetting default_bias();

struct AcneLeak {
    float elevation_deg = 0.0f;
    double acne_fraction = 0.0;  // of the lit patch's pixels
    double leak_texels = 0.0;    // width of the wrongly lit gap at the contact edge
    double texel_world = 0.0;    // the map's texel size (world units)
    int acne_pixels = 0, patch_pixels = 0;
};

// The box-on-plane scene with the light at `elevation_deg` (box height `height`).
Scene contact_scene(float elevation_deg, float height = 1.0f);

// Renders both views at size×size with the default pipeline's shadow settings (PCF 3×3) and
// the given bias and shadow resolution. Needs a current GL context.
AcneLeak measure_acne_leak(float elevation_deg, const BiasSetting& bias, int size = 192,
                           int shadow_res = 1024, const std::string& filter = "pcf3");

}  // namespace facet::app::bench
