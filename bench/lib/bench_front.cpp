// The scene set's front (bench_front.h).
#include "bench/lib/bench_front.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace facet::app::bench {

namespace {

std::string fixed(double v, int precision) {
    std::ostringstream s;
    s << std::setprecision(precision) << std::fixed << v;
    return s.str();
}

const ScenePoint* find_point(const std::vector<ScenePoint>& scene, const SweepPoint& p) {
    for (const auto& sp : scene)
        if (sp.point == p) return &sp;
    return nullptr;
}

double ratio(double value, double of_default) {
    if (of_default <= 0.0) return 1.0;
    return std::max(value, 1e-9 * of_default) / of_default;
}

}  // namespace

TwinNoise twin_noise(const std::vector<ScenePoint>& points) {
    TwinNoise n;
    std::vector<double> diffs;
    for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t j = i + 1; j < points.size(); ++j) {
            const auto& a = points[i];
            const auto& b = points[j];
            if (a.point.shadow_res != b.point.shadow_res || a.point.filter != b.point.filter ||
                a.msaa_actual != b.msaa_actual || a.point.msaa == b.point.msaa)
                continue;
            const double lo = std::min(a.frame_ms, b.frame_ms);
            if (lo <= 0.0) continue;
            const double d = 100.0 * std::abs(a.frame_ms - b.frame_ms) / lo;
            if (diffs.empty() || d > n.max_pct) {
                n.max_pct = d;
                const auto& first = a.point.msaa < b.point.msaa ? a : b;
                const auto& second = a.point.msaa < b.point.msaa ? b : a;
                n.max_pair =
                    point_label(first.point) + " / " + std::to_string(second.point.msaa) + "x";
            }
            diffs.push_back(d);
        }
    n.pairs = int(diffs.size());
    if (!diffs.empty()) {
        std::sort(diffs.begin(), diffs.end());
        const std::size_t k = diffs.size();
        n.median_pct = k % 2 ? diffs[k / 2] : 0.5 * (diffs[k / 2 - 1] + diffs[k / 2]);
    }
    return n;
}

std::string twin_noise_text(const TwinNoise& n, const std::string& what) {
    if (n.pairs == 0) return {};
    return "the " + std::to_string(n.pairs) + " pairs of rows that render the same frame (" + what +
           ") differ by a median " + fixed(n.median_pct, 1) + " % and at most " +
           fixed(n.max_pct, 1) + " % (" + n.max_pair + ") in frame time";
}

std::vector<AllScenesPoint> all_scenes_front(const std::vector<std::vector<ScenePoint>>& scenes) {
    std::vector<AllScenesPoint> out;
    if (scenes.size() < 2) return out;
    std::vector<const ScenePoint*> defaults;
    for (const auto& s : scenes) {
        defaults.push_back(find_point(s, default_point()));
        if (!defaults.back()) return out;
    }
    for (const auto& candidate : scenes.front()) {
        AllScenesPoint a;
        a.point = candidate.point;
        a.msaa_actual = candidate.msaa_actual;
        double lt = 0.0, le = 0.0, lm = 0.0;
        bool everywhere = true;
        for (std::size_t i = 0; i < scenes.size() && everywhere; ++i) {
            const ScenePoint* sp = find_point(scenes[i], candidate.point);
            if (!sp) {
                everywhere = false;
                break;
            }
            lt += std::log(ratio(sp->frame_ms, defaults[i]->frame_ms));
            le += std::log(ratio(sp->rmse, defaults[i]->rmse));
            lm += std::log(ratio(sp->mismatch_pct, defaults[i]->mismatch_pct));
        }
        if (!everywhere) continue;
        const double n = double(scenes.size());
        a.rel_frame_ms = std::exp(lt / n);
        a.rel_rmse = std::exp(le / n);
        a.rel_mismatch = std::exp(lm / n);
        out.push_back(a);
    }
    // Twins (same shadow settings, same actual sample count: llvmpipe's MSAA 2x is 4x) do not
    // dominate each other, as in each scene's own front.
    std::vector<double> t, e, m;
    std::vector<int> same;
    std::vector<std::tuple<int, std::string, int>> configs;
    for (const auto& a : out) {
        t.push_back(a.rel_frame_ms);
        e.push_back(a.rel_rmse);
        m.push_back(a.rel_mismatch);
        const auto key = std::tuple{a.point.shadow_res, a.point.filter, a.msaa_actual};
        auto it = std::find(configs.begin(), configs.end(), key);
        if (it == configs.end()) it = configs.insert(configs.end(), key);
        same.push_back(int(it - configs.begin()));
    }
    const auto fe = pareto_front(t, e, same), fm = pareto_front(t, m, same);
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i].front_rmse = fe[i];
        out[i].front_mismatch = fm[i];
    }
    return out;
}

std::string write_all_scenes(const std::filesystem::path& dir,
                             const std::vector<std::string>& scene_names,
                             const std::vector<AllScenesPoint>& points) {
    if (points.empty()) return {};
    std::string names;
    for (const auto& n : scene_names)
        names += (names.empty() ? "" : ", ") + n;

    const auto csv_path = dir / "front_all_scenes.csv";
    std::ofstream csv(csv_path);
    if (!csv) throw std::runtime_error("cannot write " + csv_path.string());
    csv << "shadow_res,filter,msaa,msaa_actual,is_default,rel_frame_ms,rel_rmse,rel_mismatch,"
           "pareto_rmse,"
           "pareto_mismatch,scenes\n";
    const AllScenesPoint* def = nullptr;
    for (const auto& a : points) {
        const bool is_def = a.point == default_point();
        if (is_def) def = &a;
        csv << a.point.shadow_res << "," << a.point.filter << "," << a.point.msaa << ","
            << a.msaa_actual << "," << (is_def ? 1 : 0) << "," << fixed(a.rel_frame_ms, 4) << ","
            << fixed(a.rel_rmse, 4) << "," << fixed(a.rel_mismatch, 4) << ","
            << (a.front_rmse ? 1 : 0) << "," << (a.front_mismatch ? 1 : 0) << ","
            << scene_names.size() << "\n";
    }

    std::string verdict = "all " + std::to_string(scene_names.size()) + " scenes (" + names +
                          ", geometric mean relative to each scene's default): the default (" +
                          point_label(default_point()) + ") is " +
                          (def && def->front_rmse ? "on" : "NOT on") +
                          " the Pareto front (frame time vs RMSE [0,1])" +
                          (def && def->front_mismatch ? "; on" : "; not on") +
                          " the front of frame time vs shadow mismatch";

    std::ofstream md(dir / "summary_all_scenes.md");
    md << "# All scenes: " << names << "\n\n"
       << "One default serves every scene, so it is judged on the set as a whole: each point's "
          "frame time "
          "and errors divided by the default's in the same scene, then the geometric mean over the "
          "scenes "
          "(1.000 = as the default; below 1 = faster or more accurate). Points on either front and "
          "the "
          "default are listed; front_all_scenes.csv has all.\n\n"
       << "| point | frame time | RMSE [0,1] | mismatch | Pareto (RMSE) | Pareto (mismatch) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const auto& a : points) {
        const bool is_def = a.point == default_point();
        if (!a.front_rmse && !a.front_mismatch && !is_def) continue;
        md << "| " << point_label(a.point) << (is_def ? " **(default)**" : "") << " | "
           << fixed(a.rel_frame_ms, 3) << "× | " << fixed(a.rel_rmse, 4) << "× | "
           << fixed(a.rel_mismatch, 4) << "× | " << (a.front_rmse ? "yes" : "") << " | "
           << (a.front_mismatch ? "yes" : "") << " |\n";
    }
    std::vector<ScenePoint> rel;
    for (const auto& a : points)
        rel.push_back({a.point, a.msaa_actual, a.rel_frame_ms, a.rel_rmse, a.rel_mismatch});
    const TwinNoise noise = twin_noise(rel);
    if (noise.pairs > 0) {
        md << "\nTiming noise: "
           << twin_noise_text(noise, "the same shadow settings and sample count, e.g. MSAA 2x "
                                     "and 4x where the driver gives 4 samples for both")
           << " (geometric mean of the ratios). A frame-time ratio within "
           << fixed(noise.max_pct, 1) << " % of another is inside the noise.\n";
        const AllScenesPoint* best = nullptr;  // the closest front point faster than the default
        for (const auto& a : points)
            if (def && a.front_rmse && !(a.point == default_point()) && a.rel_frame_ms < 1.0 &&
                a.point.msaa == a.msaa_actual && (!best || a.rel_frame_ms > best->rel_frame_ms))
                best = &a;
        if (best)
            md << "\nThe front point next to the default on the faster side, "
               << point_label(best->point) << ", is "
               << fixed(100.0 * (1.0 - best->rel_frame_ms), 1) << " % faster at "
               << fixed(100.0 * (best->rel_rmse - 1.0), 1) << " % more RMSE: "
               << ((1.0 / best->rel_frame_ms - 1.0) * 100.0 > noise.max_pct
                       ? "a time margin outside the noise"
                       : "a time margin inside the noise")
               << ".\n";
    }
    md << "\n" << verdict << ".\n";
    return verdict;
}

}  // namespace facet::app::bench
