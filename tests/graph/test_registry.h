#pragma once
// Fake pass types for the compiler tests: the same slots and params as the real ones where it
// matters (ShadowDepth's depth size follows `resolution`, PBRForward's outputs, MSAAResolve,
// Tonemap, DebugView), plus a side-effect Readback and a few generic types for graph shapes.
// No GL: `create` stays null. No doctest either: bench_compile uses it too.
#include <string>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"

namespace facet::graph::test {

inline SlotDecl in_slot(std::string name, SlotKind kind, SampleReq samples, bool required,
                        std::string fallback = {}, bool array = false) {
    SlotDecl s;
    s.name = std::move(name);
    s.dir = SlotDir::Input;
    s.kind = kind;
    s.access = SlotAccess::Sampled;
    s.samples = samples;
    s.required = required;
    s.fallback = std::move(fallback);
    s.array = array;
    return s;
}

inline SlotDecl out_slot(std::string name, SlotKind kind, OutputInit init,
                         std::function<ResourceDesc(const ParamSet&)> desc = {},
                         SampleReq samples = SampleReq::Any) {
    SlotDecl s;
    s.name = std::move(name);
    s.dir = SlotDir::Output;
    s.kind = kind;
    s.access = SlotAccess::Attachment;
    s.init = init;
    s.samples = samples;
    s.default_desc = std::move(desc);
    return s;
}

inline ParamDecl param(std::string name, ParamType type, ParamValue def,
                       std::optional<double> lo = {}, std::optional<double> hi = {},
                       std::vector<std::string> choices = {}) {
    ParamDecl p;
    p.name = std::move(name);
    p.type = type;
    p.default_value = std::move(def);
    p.min = lo;
    p.max = hi;
    p.choices = std::move(choices);
    p.help = "test param";
    return p;
}

inline ResourceDesc desc_of(Format f, SizeSpec size = {}, int samples = 1) {
    ResourceDesc d;
    d.format = f;
    d.size = size;
    d.samples = samples;
    return d;
}

inline PassRegistry make_test_registry() {
    PassRegistry r;
    {
        PassType t;
        t.name = "ShadowDepth";
        t.help = "depth map of one light";
        t.slots.push_back(out_slot(
            "depth", SlotKind::Depth, OutputInit::Clear,
            [](const ParamSet& p) {
                SizeSpec s;
                s.kind = SizeSpec::Kind::Fixed;
                s.width = s.height = p.get_int("resolution");
                return desc_of(Format::Depth32F, s);
            },
            SampleReq::Single));
        t.params.push_back(param("resolution", ParamType::Int, 2048, 16, 16384));
        t.params.push_back(param("bias", ParamType::Float, 0.5f, 0.0, 100.0));
        r.add(std::move(t));
    }
    {
        PassType t;
        t.name = "PBRForward";
        t.help = "forward shading";
        t.slots.push_back(
            in_slot("shadow_maps", SlotKind::Depth, SampleReq::Single, false, "no shadow", true));
        t.slots.push_back(
            in_slot("environment", SlotKind::Color, SampleReq::Single, false, "black"));
        // Its descriptions are only defaults: the file may render at any size or format.
        t.slots.push_back(out_slot("color", SlotKind::Color, OutputInit::Clear,
                                   [](const ParamSet&) { return desc_of(Format::RGBA16F); }));
        t.slots.push_back(out_slot("depth", SlotKind::Depth, OutputInit::Clear,
                                   [](const ParamSet&) { return desc_of(Format::Depth32F); }));
        for (auto& s : t.slots)
            s.desc_overridable = s.dir == SlotDir::Output;
        t.params.push_back(param("pcf_radius", ParamType::Int, 1, 0, 8));
        t.params.push_back(param("shadow_filter", ParamType::Enum, std::string("pcf"), {}, {},
                                 {"hard", "pcf", "poisson"}));
        t.params.push_back(
            param("clear_color", ParamType::Color, glm::vec3(0.25f, 0.5f, 0.75f), 0.0, 1000.0));
        r.add(std::move(t));
    }
    {
        PassType t;
        t.name = "MSAAResolve";
        t.help = "resolves samples";
        t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Multi, true));
        t.slots.push_back(out_slot(
            "dst", SlotKind::Color, OutputInit::Overwrite,
            [](const ParamSet&) { return desc_of(Format::RGBA16F); }, SampleReq::Single));
        r.add(std::move(t));
    }
    {
        PassType t;
        t.name = "Tonemap";
        t.help = "HDR to display";
        t.slots.push_back(in_slot("hdr", SlotKind::Color, SampleReq::Single, true));
        t.slots.push_back(out_slot(
            "ldr", SlotKind::Color, OutputInit::Overwrite,
            [](const ParamSet&) { return desc_of(Format::RGBA8); }, SampleReq::Single));
        t.params.push_back(param("operator", ParamType::Enum, std::string("aces"), {}, {},
                                 {"aces", "reinhard", "khronos_neutral"}));
        t.params.push_back(param("exposure", ParamType::Float, 1.0f, 0.0, 16.0));
        r.add(std::move(t));
    }
    {
        PassType t;
        t.name = "DebugView";
        t.help = "diagnostic views";
        t.slots.push_back(in_slot("hdr", SlotKind::Color, SampleReq::Single, false, "black"));
        t.slots.push_back(
            in_slot("shadow_maps", SlotKind::Depth, SampleReq::Single, false, "no shadow", true));
        t.slots.push_back(out_slot(
            "ldr", SlotKind::Color, OutputInit::Preserve,
            [](const ParamSet&) { return desc_of(Format::RGBA8); }, SampleReq::Single));
        t.params.push_back(param("view", ParamType::Enum, std::string("normal"), {}, {},
                                 {"normal", "depth", "shadow_map"}));
        t.params.push_back(param("clear_color", ParamType::Color, glm::vec3(0.0f), 0.0, 1.0));
        r.add(std::move(t));
    }
    {
        PassType t;
        t.name = "Readback";
        t.help = "copies a texture to the CPU";
        t.side_effect = true;
        t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Any, true));
        r.add(std::move(t));
    }
    {
        // Generic node for graph shapes: three optional inputs, one cleared output whose
        // description follows params.
        PassType t;
        t.name = "Blend";
        t.help = "mixes up to three inputs";
        for (const char* n : {"a", "b", "c"})
            t.slots.push_back(in_slot(n, SlotKind::Color, SampleReq::Any, false, "black"));
        t.slots.push_back(
            out_slot("out", SlotKind::Color, OutputInit::Clear, [](const ParamSet& p) {
                SizeSpec s;
                if (p.get_bool("half")) {
                    s.kind = SizeSpec::Kind::Scale;
                    s.scale = 0.5;
                }
                return desc_of(p.get_enum("format") == "rgba16f" ? Format::RGBA16F : Format::RGBA8,
                               s);
            }));
        t.params.push_back(
            param("format", ParamType::Enum, std::string("rgba8"), {}, {}, {"rgba8", "rgba16f"}));
        t.params.push_back(param("half", ParamType::Bool, false));
        t.params.push_back(param("weight", ParamType::Float, 1.0f, 0.0, 1.0));
        t.params.push_back(param("label", ParamType::String, std::string("")));
        t.params.push_back(param("offset", ParamType::Vec3, glm::vec3(0.0f)));
        r.add(std::move(t));
    }
    {
        // Draws onto whatever its target holds (a skybox, an overlay): no description of its own.
        PassType t;
        t.name = "Overlay";
        t.help = "draws over its target";
        t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Any, false, "none"));
        t.slots.push_back(out_slot("dst", SlotKind::Color, OutputInit::Preserve));
        r.add(std::move(t));
    }
    {
        // Precomputed data kept across frames.
        PassType t;
        t.name = "EnvBake";
        t.help = "bakes an environment map";
        SlotDecl out = out_slot("env", SlotKind::Color, OutputInit::Overwrite, [](const ParamSet&) {
            SizeSpec s;
            s.kind = SizeSpec::Kind::Fixed;
            s.width = s.height = 64;
            return desc_of(Format::RGBA16F, s);
        });
        out.persistent = true;
        t.slots.push_back(std::move(out));
        r.add(std::move(t));
    }
    {
        // A two-step filter with a half-size scratch target of its own; "Own" keeps a depth
        // buffer of its own only while its depth output is unbound.
        PassType t;
        t.name = "Blur";
        t.help = "blurs through a half-size scratch";
        t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Single, true));
        t.slots.push_back(out_slot("dst", SlotKind::Color, OutputInit::Overwrite,
                                   [](const ParamSet&) { return desc_of(Format::RGBA16F); }));
        ScratchDecl tmp;
        tmp.name = "tmp";
        tmp.format = Format::RGBA16F;
        tmp.relative_to = "dst";
        tmp.scale = 0.5;
        t.scratch.push_back(tmp);
        ScratchDecl own;
        own.name = "own_depth";
        own.format = Format::Depth32F;
        own.relative_to = "dst";
        own.unless_bound = "depth";
        own.attach = true;
        t.scratch.push_back(own);
        t.slots.push_back(out_slot("depth", SlotKind::Depth, OutputInit::Clear,
                                   [](const ParamSet&) { return desc_of(Format::Depth32F); }));
        r.add(std::move(t));
    }
    {
        // One step of a mip chain: reads a level ("x.mip[k-1]"), writes the next ("x.mip[k]").
        PassType t;
        t.name = "Downsample";
        t.help = "halves a level into the next";
        t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Single, true));
        t.slots.push_back(out_slot("dst", SlotKind::Color, OutputInit::Overwrite));
        r.add(std::move(t));
    }
    {
        // Declares a mip chain itself: half the screen, every level down to 1x1.
        PassType t;
        t.name = "Pyramid";
        t.help = "level 0 of a half-screen chain";
        t.slots.push_back(in_slot("src", SlotKind::Color, SampleReq::Any, false, "black"));
        t.slots.push_back(out_slot(
            "dst", SlotKind::Color, OutputInit::Overwrite,
            [](const ParamSet&) {
                ResourceDesc d =
                    desc_of(Format::RGBA16F, SizeSpec{SizeSpec::Kind::Scale, 0, 0, 0.5});
                d.mips = kFullMipChain;
                return d;
            },
            SampleReq::Single));
        r.add(std::move(t));
    }
    {
        // Buffers: a per-instance record (its bytes follow `bytes`), read by UseRecord.
        PassType t;
        t.name = "Record";
        t.help = "writes a record into a buffer";
        SlotDecl rec =
            out_slot("rec", SlotKind::Buffer, OutputInit::Overwrite, [](const ParamSet& p) {
                return buffer_desc(std::uint64_t(p.get_int("bytes")));
            });
        rec.access = SlotAccess::Written;
        t.slots.push_back(std::move(rec));
        t.params.push_back(param("bytes", ParamType::Int, 64, 0, 1e9));
        r.add(std::move(t));
    }
    {
        PassType t;
        t.name = "UseRecord";
        t.help = "reads records (and optionally a texture)";
        t.slots.push_back(in_slot("rec", SlotKind::Buffer, SampleReq::Any, false, "none"));
        t.slots.push_back(in_slot("recs", SlotKind::Buffer, SampleReq::Any, false, "none", true));
        t.slots.push_back(in_slot("tex", SlotKind::Color, SampleReq::Any, false, "black"));
        t.slots.push_back(out_slot("out", SlotKind::Color, OutputInit::Clear,
                                   [](const ParamSet&) { return desc_of(Format::RGBA8); }));
        r.add(std::move(t));
    }
    return r;
}

inline const PassRegistry& test_registry() {
    static const PassRegistry r = make_test_registry();
    return r;
}

// The pipeline of issue 2.
inline const char* kExamplePipeline = R"({
  "pipeline": "forward",
  "resources": {
    "hdr_ms":     {"format": "rgba16f",  "size": "screen", "samples": 4},
    "depth_ms":   {"format": "depth32f", "size": "screen", "samples": 4}
  },
  "passes": [
    {"name": "shadow",  "type": "ShadowDepth", "repeat": "shadow_lights",
     "outputs": {"depth": "shadow_map[]"}, "params": {"resolution": 2048}},
    {"name": "forward", "type": "PBRForward",
     "inputs":  {"shadow_maps": "shadow_map[]"},
     "outputs": {"color": "hdr_ms", "depth": "depth_ms"},
     "params":  {"pcf_radius": 1}},
    {"name": "resolve", "type": "MSAAResolve", "inputs": {"src": "hdr_ms"}, "outputs": {"dst": "hdr"}},
    {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "hdr"}, "outputs": {"ldr": "ldr"},
     "params":  {"operator": "reinhard", "exposure": 1.0}},
    {"name": "debug",   "type": "DebugView", "enabled": false,
     "inputs": {"hdr": "hdr", "shadow_maps": "shadow_map[]"}, "outputs": {"ldr": "ldr"},
     "params": {"view": "normal"}}
  ],
  "output": "ldr"
})";

}  // namespace facet::graph::test
