// `facet render`: headless (EGL) rendering of one view to a PNG, with optional attachment dumps
// and a timing report.
#include <memory>

#include "app/cli.h"
#include "app/commands.h"
#include "app/command_util.h"
#include "app/environment_setup.h"
#include "app/errors.h"
#include "app/host.h"
#include "core/log.h"
#include "passes/ibl_common.h"

namespace facet::app {

namespace {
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
        if (c.name == name) msg = flag + " " + name + ": the pass is not executed (" + c.reason + ")";
    throw input_error(msg);
}

void set_headless_context_provider(HeadlessContextProvider p) { provider() = std::move(p); }

const CommandSpec& render_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "render";
        s.summary = "Render one view headless (EGL, no display needed) and write it as a PNG.";
        s.synopsis = {
            "render [--scene PATH] [--pipeline PATH] [--out FILE.png] [--size WxH] [--frames N]",
            "             [--dump DIR] [--dump-pass NAME] [--stats FILE.json]",
            "             [--set PASS.PARAM=VALUE]... [--disable PASS]...",
            "             [--camera N] [--orbit YAW,PITCH[,DIST]] [--light AZIMUTH,ELEVATION,LUX[,R,G,B]]...",
            "             [--map SLOT=PATH]... [--flip-v] [--env FILE.hdr|sky|neutral|none] [--no-cache]"};
        add_scene_options(s.options);
        add_pipeline_options(s.options);
        s.options.push_back({"--out", "FILE.png", "where to write the frame (default out/frame.png)"});
        s.options.push_back({"--size", "WxH", "image size in pixels, 1..16384 each (default 1280x720)"});
        s.options.push_back({"--frames", "N", "frames to render before writing (default 1; timing takes the median)"});
        s.options.push_back({"--dump", "DIR", "write every attachment of the last frame, right after its pass, plus manifest.json"});
        s.options.push_back({"--dump-pass", "NAME", "with --dump: only this pass (base or instance name)"});
        s.options.push_back({"--stats", "FILE.json", "write per-pass GPU/CPU times (median over the frames)"});
        add_debug_options(s.options);
        s.notes =
            "Prints one line per file written. Exit codes: 0 success, 2 bad input (options, scene,\n"
            "pipeline errors), 1 runtime failure (no OpenGL 4.5 context, a shader that fails).\n"
            "Examples:\n"
            "  facet render\n"
            "  facet render --scene helmet.glb --orbit 30,15 --size 1920x1080 --out helmet.png\n"
            "  facet render --set tonemap.operator=aces --set tonemap.exposure=1.5 --disable shadow\n"
            "  facet render --scene helmet.glb --env venice_sunset_1k.hdr --out helmet_ibl.png\n"
            "  facet render --env sky --set skybox.blur=0.3\n"
            "Image-based lighting: --env FILE.hdr (equirectangular Radiance) or --env sky (a\n"
            "procedural sky gradient with a soft sun; --env uniform is a constant white, the furnace\n"
            "test) renders with pipelines/forward_ibl.json unless --pipeline names another one with\n"
            "an EnvironmentCubemap pass. The environment cube, irradiance, prefiltered specular and\n"
            "BRDF LUT are computed once and cached in $XDG_CACHE_HOME/facet/ibl (~/.cache/facet/ibl),\n"
            "keyed by the file's content and the params: a second render loads them (the log says\n"
            "so); --no-cache (or FACET_NO_CACHE=1) recomputes them. Intensity and rotation:\n"
            "--set forward.ibl_intensity=0.8 --set forward.ibl_rotation=90 (and skybox.rotation).\n"
            "Defaults for a model that brings nothing: without a camera, a 3/4 view (30 degrees\n"
            "right of the front, 20 up, more for flat models) at the closest distance where every\n"
            "part's box fits the image at this --size, 7.5 % free at the edges (--orbit YAW,PITCH\n"
            "picks the direction; --orbit YAW,PITCH,DIST the old bounding-sphere distance). Without\n"
            "lights, the key + fill pair and --env neutral, a grey studio with two soft boxes whose\n"
            "small precompute is cached like an HDR's; --env none, --env FILE, --light or\n"
            "--pipeline each keep it out. The built-in scene keeps its own camera and lights.\n";
        return s;
    }();
    return spec;
}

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
    if (auto s = a.get("--size")) config.screen = parse_size(*s, "--size");
    const int frames = a.has("--frames") ? parse_int(*a.get("--frames"), "--frames", 1, 100000) : 1;
    const std::filesystem::path out_path = a.get_or("--out", "out/frame.png");
    if (out_path.extension() != ".png" && out_path.extension() != ".PNG")
        throw input_error("--out " + out_path.string() + ": the frame is written as PNG; name it *.png");
    if (a.has("--dump-pass") && !a.has("--dump"))
        throw input_error("--dump-pass needs --dump DIR (where to write the attachments)");
    if (a.has("--dump") && a.get("--dump")->empty()) throw input_error("--dump: empty folder name");

    // Declared before the host: GL objects must go while their context still exists.
    std::unique_ptr<gl::Context> own_context;
    Host host(std::move(config));  // scene + pipeline: bad input fails here, before any GL
    if (auto only = a.get("--dump-pass")) check_pass_name(host.plan(), *only, "--dump-pass");

    try {
        if (provider()) {
            provider()().make_current();
        } else {
            own_context = gl::create_headless_context();
        }
    } catch (const gl::ContextError& e) {
        throw runtime_error(e.what());
    }
    const std::size_t ibl_records = passes::ibl_bake_log().size();
    host.start_gpu();
    host.executor().set_timing_window(std::min(frames, 1000));

    for (int i = 0; i + 1 < frames; ++i) host.render_frame();
    if (auto dir = a.get("--dump")) {
        graph::DumpOptions dump;
        dump.dir = *dir;
        dump.only_pass = a.get_or("--dump-pass", "");
        std::vector<std::filesystem::path> files;
        try {
            files = host.render_frame_with_dump(dump);
        } catch (const std::exception& e) {
            throw runtime_error(std::string("--dump ") + *dir + ": " + e.what());
        }
        for (const auto& f : files) out << "wrote " << f.string() << "\n";
    } else {
        host.render_frame();
    }
    if (auto line = ibl_summary(ibl_records); !line.empty()) log::info("{}", line);
    write_png(out_path, host.output_image(), out);
    if (auto stats = a.get("--stats")) {
        host.executor().flush_timings();  // GPU results arrive late; collect them all
        write_output(*stats, host.executor().report().to_json(), out);
    }
    return kExitOk;
}

}  // namespace facet::app
