// `facet render`: headless (EGL) rendering of one view to a PNG, with optional attachment dumps
// and a timing report.
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <optional>

#include "app/cli.h"
#include "app/command_util.h"
#include "app/commands.h"
#include "app/environment_setup.h"
#include "app/errors.h"
#include "app/host.h"
#include "app/render_batch.h"
#include "app/scene_loader.h"
#include "core/log.h"
#include "graph/runtime/jitter.h"
#include "passes/ibl_common.h"

namespace facet::app {

namespace {

// Frames a TAA pipeline renders without --frames: its error against the 16x reference is within
// 15 % of the 32-frame value by then (docs/bench/taa.md: RMSE 1.45 at 16, 1.25 at 32, 5.66 at 1).
constexpr int kTemporalDefaultFrames = 16;

HeadlessContextProvider& provider() {
    static HeadlessContextProvider p;
    return p;
}
}  // namespace

// A pass name (instance "shadow[1]" or base "shadow") that the plan executes.
static void check_pass_name(const graph::CompiledGraph& plan, const std::string& name,
                            const std::string& flag) {
    std::vector<std::string> names;
    for (const auto& p : plan.passes) {
        if (p.name == name || p.base_name == name) return;
        names.push_back(p.name);
        if (p.base_name != p.name) names.push_back(p.base_name);
    }
    std::string msg = flag + " " + name + ": no executed pass has that name";
    if (auto c = closest(name, names); !c.empty()) msg += " (did you mean '" + c + "'?)";
    for (const auto& c : plan.culled)
        if (c.name == name)
            msg = flag + " " + name + ": the pass is not executed (" + c.reason + ")";
    throw input_error(msg);
}

void set_headless_context_provider(HeadlessContextProvider p) {
    provider() = std::move(p);
}

const CommandSpec& render_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "render";
        s.summary = "Render one view headless (EGL, no display needed) and write it as a PNG.";
        s.synopsis = {"render [--scene PATH]... [--scene-list FILE] [--pipeline PATH] [--out "
                      "FILE.png|DIR|PATTERN]",
                      "             [--size WxH] [--frames N]",
                      "             [--dump DIR] [--dump-pass NAME] [--stats FILE.json]",
                      "             [--set PASS.PARAM=VALUE]... [--disable PASS]...",
                      "             [--camera N] [--orbit YAW,PITCH[,DIST]] [--light "
                      "AZIMUTH,ELEVATION,LUX[,R,G,B]]...",
                      "             [--point-light X,Y,Z[,CD[,RANGE]][:R,G,B]]...",
                      "             [--spot-light X,Y,Z,TX,TY,TZ[,CD[,RANGE[,IN,OUT]]][:R,G,B]]...",
                      "             [--map SLOT=PATH]... [--flip-v] [--env "
                      "FILE.hdr|sky|neutral|none] [--no-cache]"};
        add_scene_options(s.options);
        // render alone takes several models (one process, one context: see the notes).
        for (auto& o : s.options)
            if (o.name == "--scene") {
                o.help = "model to render (glTF, GLB, OBJ, FBX, ...); repeat it to render several "
                         "in one process; default: the built-in scene";
                o.repeatable = true;
            }
        s.options.push_back({"--scene-list", "FILE",
                             "render every model named in FILE (one path per line, relative to the "
                             "file's folder; '#' comments), after the --scene ones"});
        add_pipeline_options(s.options);
        s.options.push_back(
            {"--out", "FILE.png",
             "where to write the frame (default out/frame.png); with several models a folder or a "
             "pattern with {name}, {dir}, {index} (default out/{name}.png)"});
        s.options.push_back(
            {"--size", "WxH", "image size in pixels, 1..16384 each (default 1280x720)"});
        s.options.push_back(
            {"--frames", "N",
             "frames to render before writing (default 1, or 16 for a TAA pipeline; timing takes "
             "the median; a TAA pipeline writes the N-th jittered, accumulated frame)"});
        s.options.push_back(
            {"--dump", "DIR",
             "write every attachment of the last frame, right after its pass, plus manifest.json"});
        s.options.push_back(
            {"--dump-pass", "NAME", "with --dump: only this pass (base or instance name)"});
        s.options.push_back(
            {"--stats", "FILE.json", "write per-pass GPU/CPU times (median over the frames)"});
        add_debug_options(s.options);
        s.notes =
            "Prints one line per file written. Exit codes: 0 success, 2 bad input (options, "
            "scene,\n"
            "pipeline errors), 1 runtime failure (no OpenGL 4.5 context, a shader that fails).\n"
            "Examples:\n"
            "  facet render\n"
            "  facet render --scene helmet.glb --orbit 30,15 --size 1920x1080 --out helmet.png\n"
            "  facet render --set tonemap.operator=aces --set tonemap.exposure=1.5 --disable "
            "shadow\n"
            "  facet render --scene helmet.glb --env venice_sunset_1k.hdr --out helmet_ibl.png\n"
            "  facet render --env sky --set skybox.blur=0.3\n"
            "  facet render --point-light 0,2,1,20:1,0.8,0.6 --spot-light "
            "2,3,2,0,0,0,80,inf,15,25\n"
            "  facet render --scene-list models.txt --env studio.hdr --out "
            "renders/{dir}_{name}.png\n"
            "Lights: --light (directional, lux), --point-light and --spot-light (candela) "
            "together\n"
            "replace the scene's lights, in that order; each casts a shadow. RANGE is where the\n"
            "light fades to zero (metres; inf = unlimited, the default).\n"
            "Several models (--scene repeated, --scene-list): one process renders them in turn "
            "with\n"
            "one GL context, the passes and programs built once and the IBL products computed (or\n"
            "loaded) once. Each image goes to --out with {name} (the model's file name without\n"
            "extension), {dir} (its folder's name) and {index} (1-based) replaced; a folder means\n"
            "FOLDER/{name}.png. Two models writing one file is an error (exit 2, before "
            "rendering);\n"
            "so is a list entry that does not exist (naming LIST:LINE). A model that exists but\n"
            "cannot be loaded is reported and skipped: the others are rendered, then exit 2 names "
            "it.\n"
            "--dump DIR gets a subfolder per model; --stats needs a pattern.\n"
            "Image-based lighting: --env FILE.hdr (equirectangular Radiance) or --env sky (a\n"
            "procedural sky gradient with a soft sun; --env uniform is a constant white, the "
            "furnace\n"
            "test) renders with pipelines/forward_ibl.json unless --pipeline names another one "
            "with\n"
            "an EnvironmentCubemap pass. The environment cube, irradiance, prefiltered specular "
            "and\n"
            "BRDF LUT are computed once and cached in $XDG_CACHE_HOME/facet/ibl "
            "(~/.cache/facet/ibl),\n"
            "keyed by the file's content and the params: a second render loads them (the log says\n"
            "so); --no-cache (or FACET_NO_CACHE=1) recomputes them. Intensity and rotation:\n"
            "--set forward.ibl_intensity=0.8 --set forward.ibl_rotation=90 (and skybox.rotation).\n"
            "Defaults for a model that brings nothing: without a camera, a 3/4 view (30 degrees\n"
            "right of the front, 20 up, more for flat models) at the closest distance where every\n"
            "part's box fits the image at this --size, 7.5 % free at the edges (--orbit YAW,PITCH\n"
            "picks the direction; --orbit YAW,PITCH,DIST the old bounding-sphere distance). "
            "Without\n"
            "lights, the key + fill pair and --env neutral, a grey studio with two soft boxes "
            "whose\n"
            "small precompute is cached like an HDR's; --env none, --env FILE, --light or\n"
            "--pipeline each keep it out. The built-in scene keeps its own camera and lights.\n";
        return s;
    }();
    return spec;
}

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A per-model path option (--dump DIR, --stats FILE.json) with several models: placeholders
// expand; without one, a folder gets a per-model subfolder and a file is refused.
std::string per_model(const std::string& value, const std::string& flag, bool folder,
                      const std::vector<BatchEntry>& entries, std::size_t i) {
    if (entries.size() <= 1 || has_placeholder(value)) return expand_pattern(value, entries[i], i);
    if (folder)
        return (std::filesystem::path(value) / expand_pattern("{name}", entries[i], i)).string();
    throw input_error(flag + " " + value + ": with " + std::to_string(entries.size()) +
                      " models give a pattern with {name}, {dir} or {index}");
}

}  // namespace

int cmd_render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    (void)err;
    const CommandSpec& spec = render_spec();
    const ParsedArgs a = parse_args(spec, args);
    if (a.help) {
        out << format_help(spec);
        return kExitOk;
    }
    HostConfig config;
    config.scene = scene_setup_from(a);
    config.pipeline = pipeline_setup_from(a);
    config.release_pixels = true;  // one-shot: nothing re-uploads the maps
    if (auto s = a.get("--size")) config.screen = parse_size(*s, "--size");
    const int frames = a.has("--frames") ? parse_int(*a.get("--frames"), "--frames", 1, 100000) : 1;
    const std::vector<BatchEntry> entries = collect_batch(a.all("--scene"), a.get("--scene-list"));
    const std::vector<std::filesystem::path> outputs = batch_outputs(entries, a.get("--out"));
    const bool batch = entries.size() > 1;
    if (a.has("--dump-pass") && !a.has("--dump"))
        throw input_error("--dump-pass needs --dump DIR (where to write the attachments)");
    if (a.has("--dump") && a.get("--dump")->empty()) throw input_error("--dump: empty folder name");
    if (auto stats = a.get("--stats")) (void)per_model(*stats, "--stats", false, entries, 0);
    if (config.pipeline.env) check_env(*config.pipeline.env);  // exit 2 before any model loads

    // Declared before the host: GL objects must go while their context still exists.
    std::unique_ptr<gl::Context> own_context;
    // Time to first image: EGL, the driver and its compiler start on a helper thread while this
    // one parses the first model and decodes its maps; the context moves here before upload.
    std::future<std::unique_ptr<gl::Context>> pending_context;
    if (!provider())
        pending_context = std::async(std::launch::async, [] {
            auto c = gl::create_headless_context();
            c->release_current();
            return c;
        });
    std::optional<Host> host;
    std::vector<std::string> failed;  // "models.txt:3: cannot load scene: ..."
    bool first = true;                // the first model that loads creates the context
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        SceneSetup setup = config.scene;
        setup.path = entries[i].path;
        // A model that cannot be used is reported and the batch goes on (exit 2 at the end);
        // one model alone fails at once, as it always did.
        Scene scene;
        try {
            scene = load_scene(setup);
            // A --camera this model lacks.
            (void)choose_camera(scene, setup,
                                float(config.screen.width) / float(config.screen.height));
        } catch (const CliError& e) {
            if (!batch) throw;
            failed.push_back(entries[i].origin + ": " + e.what());
            log::error("{}", failed.back());
            continue;
        }
        const double load_ms = ms_since(t0);
        const auto t1 = std::chrono::steady_clock::now();
        const bool with_context = first;
        first = false;
        if (!host) {
            config.scene = setup;
            host.emplace(config, std::move(scene));  // pipeline errors: bad input, for every model
            try {
                if (provider()) {
                    provider()().make_current();
                } else {
                    own_context = pending_context.get();
                    own_context->make_current();
                }
            } catch (const gl::ContextError& e) {
                throw runtime_error(e.what());
            }
            host->start_gpu();
        } else {
            try {
                host->set_scene(std::move(scene), setup);
            } catch (const CliError& e) {
                if (e.exit_code != kExitBadInput) throw;
                failed.push_back(entries[i].origin + ": " + e.what());
                log::error("{}", failed.back());
                continue;
            }
        }
        if (auto only = a.get("--dump-pass")) check_pass_name(host->plan(), *only, "--dump-pass");
        const double gpu_ms = ms_since(t1);
        const auto t2 = std::chrono::steady_clock::now();
        const std::size_t ibl_records = passes::ibl_bake_log().size();
        // A temporal pipeline (TAA) accumulates jittered frames: one frame alone is a single
        // jittered sample, worse than no AA, so without --frames it gets enough to converge.
        const bool temporal = graph::wants_jitter(host->plan());
        const int model_frames = a.has("--frames") || !temporal ? frames : kTemporalDefaultFrames;
        if (temporal && !a.has("--frames") && i == 0)
            log::info("{}: temporal anti-aliasing, rendering {} frames (--frames N to change)",
                      host->pipeline_path().filename().string(), kTemporalDefaultFrames);
        host->executor().set_timing_window(std::min(model_frames, 1000));
        for (int f = 0; f + 1 < model_frames; ++f)
            host->render_frame();
        if (auto dir = a.get("--dump")) {
            graph::DumpOptions dump;
            dump.dir = per_model(*dir, "--dump", true, entries, i);
            dump.only_pass = a.get_or("--dump-pass", "");
            std::vector<std::filesystem::path> files;
            try {
                files = host->render_frame_with_dump(dump);
            } catch (const std::exception& e) {
                throw runtime_error(std::string("--dump ") + dump.dir.string() + ": " + e.what());
            }
            for (const auto& f : files)
                out << "wrote " << f.string() << "\n";
        } else {
            host->render_frame();
        }
        if (auto line = ibl_summary(ibl_records); !line.empty()) log::info("{}", line);
        const Image image = host->output_image();  // waits for the GPU
        const double frame_ms = ms_since(t2);
        const auto t3 = std::chrono::steady_clock::now();
        write_png(outputs[i], image, out);
        if (auto stats = a.get("--stats")) {
            host->executor().flush_timings();  // GPU results arrive late; collect them all
            write_output(per_model(*stats, "--stats", false, entries, i),
                         host->executor().report().to_json(), out);
        }
        // The figures docs/bench/ttfi.md reports (FACET_LOG=debug for one model).
        const std::string timing = log::format(
            "render {}/{} {}: {} ms (load {}, {} {}, frames {}, png {})", i + 1, entries.size(),
            entries[i].path.empty() ? entries[i].origin : entries[i].path,
            std::lround(ms_since(t0)), std::lround(load_ms),
            with_context ? "context+upload+prepare" : "upload+prepare", std::lround(gpu_ms),
            std::lround(frame_ms), std::lround(ms_since(t3)));
        if (batch)
            log::info("{}", timing);
        else
            log::debug("{}", timing);
    }
    if (!failed.empty())
        throw input_error(std::to_string(failed.size()) + " of " + std::to_string(entries.size()) +
                              " models could not be rendered (the others were written)",
                          failed);
    return kExitOk;
}

}  // namespace facet::app
