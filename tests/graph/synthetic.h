#pragma once
// A synthetic pipeline of any size against the test registry, shaped like a real frame: shadow
// maps, an MSAA forward pass and its resolve, then a long web of post-processing passes that
// read a few recent results (two formats, full and half size), overlays drawing onto earlier
// targets, readbacks (side effects), dead branches (culled) and some disabled passes, ending
// in a tonemap. Deterministic for a seed. Used by the compiler tests and bench_compile.
#include <random>
#include <string>
#include <vector>

namespace facet::graph::test {

inline std::string synthetic_pipeline(int passes, unsigned seed = 1) {
    std::mt19937 rng(seed);
    auto chance = [&](int percent) { return int(rng() % 100) < percent; };
    std::string j;
    j.reserve(std::size_t(passes) * 160);
    j += R"({"pipeline": "synthetic", "resources": {)"
         R"("hdr_ms": {"format": "rgba16f", "size": "screen", "samples": 4},)"
         R"("depth_ms": {"format": "depth32f", "size": "screen", "samples": 4}},)"
         "\n\"passes\": [\n";
    j +=
        R"({"name": "shadow", "type": "ShadowDepth", "repeat": "shadow_lights", "outputs": {"depth": "shadow_map[]"}, "params": {"resolution": 1024}},)"
        "\n";
    j +=
        R"({"name": "forward", "type": "PBRForward", "inputs": {"shadow_maps": "shadow_map[]"}, "outputs": {"color": "hdr_ms", "depth": "depth_ms"}},)"
        "\n";
    j +=
        R"({"name": "resolve", "type": "MSAAResolve", "inputs": {"src": "hdr_ms"}, "outputs": {"dst": "r2"}})";
    std::vector<std::string> recent = {"r2"};
    const int body = passes - 4;  // shadow, forward, resolve ... tonemap
    for (int i = 3; i < 3 + body; ++i) {
        const std::string name = std::string("p").append(std::to_string(i));
        j += ",\n";
        const auto pick = [&]() {
            return recent[recent.size() - 1 - rng() % std::min<std::size_t>(recent.size(), 6)];
        };
        if (i % 25 == 0) {
            j += R"({"name": ")" + name + R"(", "type": "Readback", "inputs": {"src": ")" + pick() +
                 R"("}})";
            continue;
        }
        if (i % 10 == 0) {
            j += R"({"name": ")" + name + R"(", "type": "Overlay", "inputs": {"src": ")" + pick() +
                 R"("}, "outputs": {"dst": ")" + recent.back() + R"("}})";
            continue;
        }
        const std::string out = std::string("r").append(std::to_string(i));
        j += R"({"name": ")" + name + R"(", "type": "Blend")";
        if (i % 50 == 7) j += R"(, "enabled": false)";
        j += R"(, "inputs": {"a": ")" + pick() + "\"";
        if (chance(60)) j += R"(, "b": ")" + pick() + "\"";
        if (chance(30)) j += R"(, "c": ")" + pick() + "\"";
        j += R"(}, "outputs": {"out": ")" + out + R"("}, "params": {"format": ")" +
             (chance(50) ? "rgba16f" : "rgba8") + R"(", "half": )" +
             (chance(25) ? "true" : "false") + R"(, "weight": 0.5}})";
        // Some results are never read again: dead branches the compiler culls.
        if (i % 50 != 7 && !chance(8)) recent.push_back(out);
    }
    j += ",\n"
         R"({"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": ")" +
         recent.back() +
         R"("}, "outputs": {"ldr": "ldr"}, "params": {"operator": "reinhard"}}],)"
         "\n\"output\": \"ldr\"}\n";
    return j;
}

}  // namespace facet::graph::test
