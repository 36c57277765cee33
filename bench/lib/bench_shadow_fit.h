#pragma once
// The "model on a large ground" study: directional shadow maps fitted to the whole scene
// against fitted to the view (ShadowDepth's `fit`), measured as the shadow-mask mismatch against
// exact visibility (Embree). The model is the built-in scene's two rows of spheres; the ground
// is the built-in 10 × 7 plane scaled by `ground_scale` (1: the built-in scene itself, the
// small-scene figure; 50: the large ground, where a whole-scene map gives each sphere a few
// texels). The camera is the built-in one, looking at the spheres. Used by `facet bench`
// (shadow_fit.csv, shadow_fit.png) and tests/stability/stability_shadow_fit_test.cpp.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/lib/bench.h"
#include "core/image/image.h"
#include "core/scene/scene.h"

namespace facet::app::bench {

// The built-in scene with its ground plane scaled by `ground_scale` in x and z.
Scene model_on_ground_scene(float ground_scale);

struct FitCase {
    float ground_scale = 1.0f;
    std::string fit = "view";      // ShadowDepth's fit: "scene" or "view"
    float shadow_distance = 0.0f;  // ShadowDepth's shadow_distance (0: the camera's far plane)
    int cascades = 1;              // every light's Light::shadow_cascades
    float cascade_lambda = 0.75f;  // ShadowDepth's cascade_lambda
};

struct FitResult {
    FitCase c;
    int shadow_res = 0;
    double texel_world = 0.0;   // light 0's map (its first cascade): world size of one texel
    double mismatch_pct = 0.0;  // shadow-mask mismatch against exact visibility (all lights)
    Image ldr;                  // the frame (RGBA float, rows top to bottom)
};

// The default study (ShadowDepth's default pcf3 and biases, no MSAA): [0] ground 1 fit scene
// (the small-scene figure), [1] ground 1 fit view at `distance`, [2] ground 50 fit scene (the
// old behaviour), [3] ground 50 fit view to the camera's far plane (shadow_distance 0), [4]
// ground 50 fit view at `distance`, then ground 50 fit view at other distances.
std::vector<FitCase> shadow_fit_cases(float distance);
// One case: the frame and the mismatch, at `size` with `shadow_res`² maps. Needs GL.
FitResult measure_fit(const FitCase& c, graph::Extent size, int shadow_res);

// `facet bench`'s part: the cases at `size`, shadow_fit.csv and a picture (shadow_fit.png: the
// large ground, whole-scene fit | view fit | exact reference) in out_dir.
void run_shadow_fit(const std::filesystem::path& out_dir, graph::Extent size, std::ostream& out);

}  // namespace facet::app::bench
