#pragma once
// One default serves every scene, so besides each scene's own front the bench judges it on the
// scene set as a whole: for each sweep point measured in every scene, the geometric mean over the
// scenes of its frame time and errors relative to that scene's default (1 = as the default), and
// the Pareto fronts of those means. A geometric mean of ratios weighs every scene alike, whatever
// its absolute frame time or error level (the built-in scene's RMSE is twice the helmet's).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/lib/bench.h"

namespace facet::app::bench {

struct ScenePoint {  // one row of a scene's sweep
    SweepPoint point;
    int msaa_actual = 0;
    double frame_ms = 0.0, rmse = 0.0, mismatch_pct = 0.0;
};

struct AllScenesPoint {
    SweepPoint point;
    int msaa_actual = 0;
    double rel_frame_ms = 1.0, rel_rmse = 1.0, rel_mismatch = 1.0;  // geometric means of ratios
    bool front_rmse = false, front_mismatch = false;
};

// Timing noise from the twins: pairs of rows with the same shadow settings that the driver
// renders with the same sample count (MSAA 2x and 4x on llvmpipe), i.e. the same frame timed
// twice in the same run. The relative difference of their frame times, |a - b| / min(a, b), in %.
struct TwinNoise {
    int pairs = 0;
    double median_pct = 0.0, max_pct = 0.0;
    std::string max_pair;  // the pair with the largest difference ("512 pcf3 2x / 4x")
};
TwinNoise twin_noise(const std::vector<ScenePoint>& points);
// "the 16 pairs of rows that render the same frame (...) differ by a median 3.6 % and at most
// 12.0 % (512 pcf3 2x / 4x) in frame time"; empty without pairs.
std::string twin_noise_text(const TwinNoise& n, const std::string& what);

// Empty when fewer than two scenes are given or a scene lacks the default point. Ratios of a
// zero error (a point exactly equal to the reference) are floored at 1e-9 of the default's.
std::vector<AllScenesPoint> all_scenes_front(const std::vector<std::vector<ScenePoint>>& scenes);

// Writes front_all_scenes.csv and summary_all_scenes.md into `dir` and returns the verdict line
// ("all 3 scenes: the default ... is on the Pareto front ..."); empty if `points` is.
std::string write_all_scenes(const std::filesystem::path& dir,
                             const std::vector<std::string>& scene_names,
                             const std::vector<AllScenesPoint>& points);

}  // namespace facet::app::bench
