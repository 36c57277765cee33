// Every pipeline in pipelines/ compiles against the default scene with 0, 1 and 2 shadow-casting
// lights and renders, through the real compiler and executor, without GL errors and like its
// reference image in tests/data/pipelines/ (README there: tolerance, how to regenerate);
// FACET_UPDATE_REFS=1 makes the same test write the references instead
// (scripts/update-pipeline-refs.sh), so the test and the script share one rendering path. The
// shadow passes follow what each file declares, and the default pipeline's structure is as
// documented.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>

#include <doctest/doctest.h>

#include "core/image/image.h"
#include "core/scene/default_scene.h"
#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "graph/runtime/executor.h"
#include "passes/registry.h"
#include "tests/passes/ibl_test_support.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

// Small, so that all 21 renders (reference.json at 16 spp on the CPU, two 2048² shadow maps)
// stay at seconds on llvmpipe, yet large enough to show the objects and their shadows.
constexpr graph::Extent kSize{96, 72};
const std::string kUpdateScript = "scripts/update-pipeline-refs.sh";

// The tolerance, in steps of 1/255 of the 8-bit output. llvmpipe on one Mesa/LLVM build and
// CPU renders bit-identically (run to run, cold or warm IBL cache: 0 differing pixels when these
// references were made). The slack admits only what another LLVM code generation (other CPU
// vector features, FMA contraction) may change without anyone meaning to: a value on a
// quantisation boundary rounding the other way (1 step, anywhere), and a few pixels on a
// silhouette or shadow-map texel edge flipping (at most kMaxOffPixels of 96×72, ~0.1 %, by any
// amount).
// The mean bound catches a uniform one-step shift (e.g. a slightly changed exposure) that the
// per-pixel slack alone would admit.
constexpr int kPixelSlack = 1;
constexpr int kMaxOffPixels = 6;
constexpr double kMaxMeanDiff = 0.5;

fs::path pipelines_dir() {
    return fs::path(FACET_SOURCE_ROOT) / "pipelines";
}
fs::path refs_dir() {
    return fs::path(FACET_SOURCE_ROOT) / "tests" / "data" / "pipelines";
}
std::string ref_name(const fs::path& file, int lights) {
    return file.stem().string() + "_" + std::to_string(lights) + "l.png";
}

bool updating_refs() {
    const char* v = std::getenv("FACET_UPDATE_REFS");
    return v && *v && std::strcmp(v, "0") != 0;
}

std::vector<fs::path> pipeline_files() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(pipelines_dir()))
        if (e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::optional<graph::PipelineDesc> load_file(const fs::path& file) {
    std::vector<graph::Diagnostic> diags;
    auto desc = graph::load_pipeline(file.string(), diags);
    if (!desc) FAIL_CHECK(graph::format_all(diags));
    return desc;
}

std::optional<graph::CompiledGraph> compile_desc(const graph::PipelineDesc& desc, int lights,
                                                 graph::Extent size) {
    graph::CompileOptions opt;
    opt.screen = size;
    opt.with_set("shadow_lights", lights)
        .with_set("point_shadow_lights", 0)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);
    auto result = graph::compile(desc, passes::builtin_registry(), opt);
    if (!result.ok()) {
        FAIL_CHECK(graph::format_all(result.diagnostics));
        return std::nullopt;
    }
    return std::move(*result.graph);
}

std::optional<graph::CompiledGraph> compile_file(const fs::path& file, int lights,
                                                 graph::Extent size) {
    auto desc = load_file(file);
    if (!desc) return std::nullopt;
    return compile_desc(*desc, lights, size);
}

// The one change the test makes to a shipped file: SpecularPrefilter bakes a 64² chain (64² ..
// 2², a roughness per mip level) instead of its 128² .. 4² (a quarter of the texels: the cold
// bake on llvmpipe stays at about a second; a 96×72 frame shows the prefiltered reflections over
// a few pixels at most). By pass type, not by file name: every pipeline that prefilters gets it,
// the same way in the test and in the references.
void use_test_bake_sizes(graph::PipelineDesc& desc) {
    std::vector<std::string> prefilters;
    for (const auto& p : desc.passes)
        if (p.type == "SpecularPrefilter") prefilters.push_back(p.name);
    for (const auto& name : prefilters) {
        const auto diags = graph::apply_set(desc, passes::builtin_registry(), name + ".size=64");
        if (!diags.empty()) FAIL_CHECK(graph::format_all(diags));
    }
}

// The default scene keeps its first `n` lights (it has two, both casting shadows).
Scene scene_with_lights(int n) {
    Scene s = make_default_scene();
    s.lights.resize(std::size_t(n));
    return s;
}

// Two frames: the second runs with the persistent resources (IBL) already made, as every frame
// of the viewer after the first. Returns the output as read back: float RGBA, rows top-down.
std::optional<Image> render(const fs::path& file, int lights) {
    auto desc = load_file(file);
    if (!desc) return std::nullopt;
    use_test_bake_sizes(*desc);
    auto g = compile_desc(*desc, lights, kSize);
    if (!g) return std::nullopt;
    Scene scene = scene_with_lights(lights);
    const Camera cam = scene.cameras[0];
    auto tf = test::make_frame(std::move(scene), cam, kSize);
    graph::Executor ex;
    ex.set_plan(*g, &tf->scene);
    for (int frame = 0; frame < 2; ++frame)
        ex.execute(tf->frame);
    return ex.read_back(g->output);
}

// The picture as a PNG holds it: 8-bit RGB. Alpha is dropped: no pipeline's
// output is composited, and a PNG with alpha 0 (forward_ibl clears to it) would view as empty.
Image to_rgb8(const Image& img) {
    Image out;
    out.width = img.width;
    out.height = img.height;
    out.channels = 3;
    out.u8.resize(img.pixel_count() * 3);
    for (std::size_t i = 0; i < img.pixel_count(); ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            const float v = img.f32[i * std::size_t(img.channels) + c];
            out.u8[i * 3 + c] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
        }
    return out;
}

struct ImageDiff {
    int max = 0;                   // largest channel difference, in steps of 1/255
    double mean = 0.0;             // mean absolute channel difference, in steps
    int off = 0;                   // pixels with a channel more than kPixelSlack steps off
    int worst_x = 0, worst_y = 0;  // a pixel with the largest difference (x right, y down)
    Image heat;  // the image dimmed where equal; blue: within the slack; red: off (brighter = more)
    bool within_tolerance() const { return off <= kMaxOffPixels && mean <= kMaxMeanDiff; }
};

// One pixel of the diff image for a largest channel difference of `px` steps. Equal pixels keep a
// dim grey copy of the image (`dim`), so the differences have a context.
std::array<std::uint8_t, 3> heat_pixel(int px, std::uint8_t dim) {
    if (px == 0) return {dim, dim, dim};
    if (px <= kPixelSlack) return {0, 0, 160};
    return {std::uint8_t(std::min(255, 128 + 8 * px)), 0, 0};
}

ImageDiff compare(const Image& expected, const Image& actual) {
    ImageDiff d;
    d.heat = actual;
    long long sum = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const std::size_t i = (std::size_t(y) * std::size_t(actual.width) + std::size_t(x)) * 3;
            int px = 0;
            for (std::size_t c = 0; c < 3; ++c) {
                const int e = std::abs(int(expected.u8[i + c]) - int(actual.u8[i + c]));
                sum += e;
                px = std::max(px, e);
            }
            if (px > d.max) {
                d.max = px;
                d.worst_x = x;
                d.worst_y = y;
            }
            d.off += px > kPixelSlack;
            const auto dim =
                std::uint8_t((int(actual.u8[i]) + actual.u8[i + 1] + actual.u8[i + 2]) / 12);
            const auto heat = heat_pixel(px, dim);
            std::copy(heat.begin(), heat.end(), d.heat.u8.begin() + std::ptrdiff_t(i));
        }
    d.mean = double(sum) / double(actual.u8.size());
    return d;
}

std::string describe(const ImageDiff& d) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "max difference " << d.max << "/255 at ("
      << d.worst_x << ", " << d.worst_y << "), mean " << d.mean << "/255, " << d.off
      << " pixel(s) more than " << kPixelSlack << "/255 off (tolerance: at most " << kMaxOffPixels
      << " such pixels, mean <= " << kMaxMeanDiff << "/255)";
    return s.str();
}

// Where a failing comparison leaves its images for a reviewer; one folder per test process.
const fs::path& artefact_dir() {
    static const fs::path dir = test::temp_dir("pipeline-refs");
    return dir;
}

// Compares `actual` with its stored reference, or (FACET_UPDATE_REFS=1) stores it.
void check_against_reference(const std::string& name, const Image& actual) {
    const fs::path ref = refs_dir() / name;
    const std::string stem = fs::path(name).stem().string();
    if (updating_refs()) {
        std::string was = "new";
        if (fs::exists(ref)) {
            const Image old = load_image(ref, 3);
            was = old.width == actual.width && old.height == actual.height
                      ? "against the old one: " + describe(compare(old, actual))
                      : "the old one had another size";
        }
        fs::create_directories(refs_dir());
        save_png(ref, actual);
        MESSAGE("wrote " << ref.string() << ": " << was);
        return;
    }
    if (!fs::exists(ref)) {
        const fs::path out = artefact_dir() / (stem + ".actual.png");
        save_png(out, actual);
        FAIL_CHECK("no reference image " << ref.string() << ": run " << kUpdateScript
                                         << ", look at the new image and commit it (this render: "
                                         << out.string() << ")");
        return;
    }
    const Image expected = load_image(ref, 3);
    if (expected.width != actual.width || expected.height != actual.height) {
        FAIL_CHECK("reference " << ref.string() << " is " << expected.width << "x"
                                << expected.height << ", the test renders " << actual.width << "x"
                                << actual.height << ": run " << kUpdateScript);
        return;
    }
    const ImageDiff d = compare(expected, actual);
    if (d.within_tolerance()) return;
    const fs::path out = artefact_dir() / (stem + ".actual.png");
    const fs::path heat = artefact_dir() / (stem + ".diff.png");
    save_png(out, actual);
    save_png(heat, d.heat);
    FAIL_CHECK(name << " differs from its reference: " << describe(d)
                    << "\n  reference: " << ref.string() << "\n  actual:    " << out.string()
                    << "\n  diff:      " << heat.string() << "\n  (an intended change: run "
                    << kUpdateScript << ", look at the images and commit them)");
}

// Reference files that no pipeline × light count produces any more (a renamed pipeline).
void check_no_stale_references(const std::set<std::string>& expected) {
    if (!fs::exists(refs_dir())) return;
    for (const auto& e : fs::directory_iterator(refs_dir())) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() != ".png" || expected.count(name)) continue;
        if (updating_refs()) {
            fs::remove(e.path());
            MESSAGE("removed stale " << e.path().string());
        } else {
            FAIL_CHECK("stale reference " << e.path().string() << ": no pipeline renders it; run "
                                          << kUpdateScript);
        }
    }
}

int count_passes(const graph::CompiledGraph& g, std::string_view type) {
    return int(std::count_if(g.passes.begin(), g.passes.end(),
                             [&](const auto& p) { return p.type_name == type; }));
}

}  // namespace

TEST_CASE("every pipeline renders the default scene with 0, 1 and 2 lights like its reference "
          "image") {
    test::GlErrorGuard guard;
    // forward_ibl bakes into a fresh cache here (0 lights) and loads from it (1, 2 lights): the
    // user's cache is never read or written. The next test case checks both give one image.
    test::use_temp_cache("pipelines-ibl");
    const auto files = pipeline_files();
    REQUIRE(files.size() >= 4);
    std::set<std::string> names;
    for (const auto& file : files) {
        for (int lights : {0, 1, 2}) {
            CAPTURE(file.filename().string());
            CAPTURE(lights);
            // To stderr at once, so that a driver crash still names the pipeline.
            std::fprintf(stderr, "pipeline %s, %d lights\n", file.filename().c_str(), lights);
            const auto start = std::chrono::steady_clock::now();
            const std::string name = ref_name(file, lights);
            names.insert(name);
            const auto img = render(file, lights);
            if (!img) continue;
            std::fprintf(
                stderr, "  rendered in %.0f ms\n",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
            REQUIRE(img->width == kSize.width);
            REQUIRE(img->height == kSize.height);
            REQUIRE(img->is_float);
            std::set<int> values;
            bool finite = true;
            for (float v : img->f32) {
                finite = finite && std::isfinite(v) && v >= 0.0f && v <= 1.0f;
                values.insert(int(v * 255.0f + 0.5f));
            }
            CHECK(finite);
            // A picture, not a cleared target (with no light only the ambient term, if any,
            // shades it). Checked before storing too: a blank image is never made a reference.
            const bool picture = values.size() > (lights > 0 ? 8u : 1u);
            CHECK(picture);
            if (finite && picture) check_against_reference(name, to_rgb8(*img));
        }
    }
    check_no_stale_references(names);
}

TEST_CASE("the forward_ibl.json pipeline renders the same image from a cold and a warm IBL cache") {
    test::GlErrorGuard guard;
    const fs::path cache = test::use_temp_cache("pipelines-ibl-warm");
    const fs::path file = pipelines_dir() / "forward_ibl.json";
    const auto cold = render(file, 1);
    REQUIRE(cold);
    // The cold run baked and stored all four products (environment, irradiance, prefiltered,
    // BRDF LUT), so the second run loads every one of them.
    int entries = 0;
    for (const auto& e : fs::directory_iterator(cache / "facet" / "ibl"))
        entries += e.path().extension() == ".bin";
    CHECK(entries == 4);
    const auto warm = render(file, 1);
    REQUIRE(warm);
    CHECK(cold->f32 == warm->f32);  // bit-identical: the cache stores the bake's own bits
}

// No name-based exemptions: what a file declares decides which shadow passes it runs. A
// ShadowDepth pass repeated per shadow_lights becomes one instance per shadow-casting light
// (none culled), and every pass the file connects to shadow_maps gets exactly one map per light;
// ReferenceShadow (reference.json's exact visibility) runs where declared.
TEST_CASE("every pipeline runs the shadow passes its file declares: ShadowDepth x N for N lights") {
    for (const auto& file : pipeline_files()) {
        for (int lights : {0, 1, 2}) {
            CAPTURE(file.filename().string());
            CAPTURE(lights);
            const auto desc = load_file(file);
            if (!desc) continue;
            const auto g = compile_desc(*desc, lights, kSize);
            if (!g) continue;
            int shadow_depth = 0, reference_shadow = 0;
            for (const auto& p : desc->passes) {
                if (!p.enabled) continue;
                if (p.type == "ShadowDepth")
                    shadow_depth += p.repeat == "shadow_lights" ? lights : 1;
                reference_shadow += p.type == "ReferenceShadow";
            }
            CHECK(count_passes(*g, "ShadowDepth") == shadow_depth);
            CHECK(count_passes(*g, "ReferenceShadow") == reference_shadow);
            for (const auto& p : g->passes) {
                // An unconnected optional slot is bound too (to nothing): ask the file.
                const auto& declared = desc->passes[std::size_t(p.file_index)];
                if (!declared.inputs.count("shadow_maps")) continue;
                CAPTURE(p.name);
                const auto* maps = p.input("shadow_maps");
                REQUIRE(maps);
                CHECK(int(maps->resources.size()) == lights);
                // Each map with its record (passes/shadow_view.h): without them, no shadow.
                const auto* views = p.input("shadow_views");
                REQUIRE(views);
                CHECK(int(views->resources.size()) == lights);
            }
        }
    }
}

TEST_CASE("forward.json is ShadowDepth x N -> PBRForward at 4x MSAA -> MSAAResolve -> Tonemap") {
    auto g = compile_file(pipelines_dir() / "forward.json", 2, {64, 48});
    REQUIRE(g);
    std::vector<std::string> types;
    for (const auto& p : g->passes)
        types.push_back(p.type_name);
    CHECK(types == std::vector<std::string>{"ShadowDepth", "ShadowDepth", "PBRForward",
                                            "MSAAResolve", "Tonemap"});
    const auto& fw = g->passes[std::size_t(g->find_pass("forward"))];
    const auto* color = fw.output("color");
    REQUIRE(color);
    CHECK(g->resources[std::size_t(color->resources[0])].desc.samples == 4);
    const auto& sh = g->passes[std::size_t(g->find_pass("shadow[0]"))];
    const auto& map = g->resources[std::size_t(sh.output("depth")->resources[0])].desc;
    CHECK(map.format == graph::Format::Depth32F);
    CHECK(map.width == 2048);
    const auto& out = g->resources[std::size_t(g->output)].desc;
    CHECK(out.format == graph::Format::RGBA8);
    CHECK(out.samples == 1);
}

TEST_CASE("reference.json: ReferenceShadow's G-buffer is plan scratch, sized like its visibility "
          "and aliased") {
    // The G-buffer (position rgba32f, normal rgba16f, depth) lives only during exact_shadow, so
    // the plan can give its normal and depth the memory of the later hdr_ss / depth_ss (the same
    // format and 4x size); the visibility output is Written (uploaded), so not attached.
    auto g = compile_file(pipelines_dir() / "reference.json", 2, {64, 48});
    REQUIRE(g);
    auto find = [&](const std::string& name) -> const graph::CompiledResource* {
        for (const auto& r : g->resources)
            if (r.name == name) return &r;
        return nullptr;
    };
    const auto* position = find("exact_shadow/position");
    const auto* normal = find("exact_shadow/normal");
    const auto* depth = find("exact_shadow/depth");
    REQUIRE(position);
    REQUIRE(normal);
    REQUIRE(depth);
    CHECK(position->desc.format == graph::Format::RGBA32F);
    CHECK(normal->desc.format == graph::Format::RGBA16F);
    CHECK(depth->desc.format == graph::Format::Depth32F);
    CHECK(position->desc.width == 256);
    CHECK(position->desc.height == 192);
    const auto* hdr_ss = find("hdr_ss");
    const auto* depth_ss = find("depth_ss");
    REQUIRE(hdr_ss);
    REQUIRE(depth_ss);
    CHECK(normal->physical == hdr_ss->physical);
    CHECK(depth->physical == depth_ss->physical);
    // The report counts the G-buffer: 256 x 192 x (16 + 8 + 4) bytes before aliasing.
    CHECK(g->bytes_unaliased - g->bytes_aliased == 256u * 192u * (8u + 4u));
}

TEST_CASE("forward_ibl.json: the sky shows through an alpha-blended surface (Skybox under, blended "
          "depth writes)") {
    // A black, unlit, 50 % blended quad filling the middle of the view in front of a solid sky:
    // the output behind it is half the sky, elsewhere the whole sky. Blended surfaces write depth,
    // so a Skybox that tested depth would leave black behind the quad.
    test::GlErrorGuard guard;
    auto desc = load_file(pipelines_dir() / "forward_ibl.json");
    REQUIRE(desc);
    use_test_bake_sizes(*desc);
    for (const char* set :
         {"skybox.background=color", "skybox.color=0.5,0.5,0.5", "forward.ambient=0",
          "forward.ibl_intensity=0", "tonemap.operator=none", "tonemap.encoding=linear"}) {
        const auto diags = graph::apply_set(*desc, passes::builtin_registry(), set);
        REQUIRE_MESSAGE(diags.empty(), graph::format_all(diags));
    }
    auto g = compile_desc(*desc, 0, kSize);
    REQUIRE(g);
    Scene s;
    Material glass = test::flat_material(glm::vec3(0.0f), 0.0f, 1.0f);
    glass.base_color_factor.a = 0.5f;
    glass.alpha_mode = AlphaMode::Blend;
    test::add_object(s, test::make_quad(1.0f, 1.0f), glass, glm::mat4(1.0f));
    auto tf =
        test::make_frame(std::move(s), test::look_camera({0, 0, 3}, {0, 0, 0}, 0.1f, 10.0f), kSize);
    graph::Executor ex;
    ex.set_plan(*g, &tf->scene);
    ex.execute(tf->frame);
    const Image img = ex.read_back(g->output);
    const auto at = [&](int x, int y) {
        return img.f32[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) *
                       std::size_t(img.channels)];
    };
    // The quad spans about ±0.5 of the view's ±1.24 at this distance: the centre is covered, the
    // corner is sky. 8-bit output: within 1/255.
    CHECK_ABS(at(kSize.width / 2, kSize.height / 2), 0.25, 1.0 / 255);
    CHECK_ABS(at(2, 2), 0.5, 1.0 / 255);
}
