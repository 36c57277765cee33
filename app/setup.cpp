#include "app/setup.h"

#include <algorithm>

#include "app/environment_setup.h"
#include "app/errors.h"
#include "app/paths.h"
#include "core/log.h"
#include "core/scene/extension_off.h"
#include "core/scene/import.h"

namespace facet::app {

const std::vector<std::string>& map_slots() {
    static const std::vector<std::string> slots = {
        "albedo", "normal", "metallic", "roughness", "ao", "emissive", "metallic_roughness"};
    return slots;
}

void add_scene_options(std::vector<OptionSpec>& o) {
    o.push_back({"--scene", "PATH",
                 "model to render (glTF, GLB, OBJ, FBX, ...); default: the built-in scene"});
    o.push_back(
        {"--camera", "N", "use the file's camera N (0 = first) instead of the orbit camera"});
    o.push_back({"--orbit", "YAW,PITCH[,DIST]",
                 "orbit camera: yaw and pitch in degrees; without DIST the closest view where the "
                 "model fits the image (7.5 % margins), DIST in bounding-sphere radii"});
    o.push_back({"--light", "AZ,EL,LUX[,R,G,B]",
                 "replace the scene's lights: azimuth about +Y (0 = from +Z, 90 = from +X), "
                 "elevation above the horizon (degrees), intensity in lux, linear colour",
                 true});
    o.push_back({"--point-light", "X,Y,Z[,CD[,RANGE]][:R,G,B]",
                 "replace the scene's lights (with --light and --spot-light): a point light at "
                 "X,Y,Z (metres), intensity in candela (default 10), range in metres or inf "
                 "(default: unlimited), linear colour after ':'",
                 true});
    o.push_back({"--spot-light", "X,Y,Z,TX,TY,TZ[,CD[,RANGE[,IN,OUT]]][:R,G,B]",
                 "replace the scene's lights (with --light and --point-light): a spot light at "
                 "X,Y,Z aimed at TX,TY,TZ, candela and range as for --point-light, inner and "
                 "outer cone angles from the axis in degrees (0 <= IN < OUT <= 90; default 0, 45)",
                 true});
    o.push_back(
        {"--shadow-cascades", "N",
         "cascaded shadow maps for every shadow-casting directional light (1..4; default 1: "
         "one map fitted to the view up to ShadowDepth's shadow_distance, split by its "
         "cascade_lambda)"});
    o.push_back({"--map", "SLOT=PATH",
                 "override a material map on every material; SLOT: albedo, normal, metallic, "
                 "roughness, ao, emissive, metallic_roughness",
                 true});
    o.push_back({"--color-space", "SLOT=auto|linear|srgb",
                 "force how a map slot's textures are decoded (auto: sRGB for albedo/emissive)",
                 true});
    o.push_back(
        {"--flip-v", "", "flip texture V coordinates (models whose maps look upside down)"});
    o.push_back({"--allow-unsupported", "",
                 "load a glTF whose extensionsRequired names an extension Facet does not support "
                 "(exit 2 otherwise); it renders without it, with a warning"});
    o.push_back(
        {"--ignore-extension", "NAME",
         "render as if the glTF did not use material extension NAME (its defaults on every "
         "material; reported as ignored): KHR_materials_ior, _specular, _clearcoat, _sheen, "
         "_transmission, _volume, _iridescence, _anisotropy, _emissive_strength",
         true});
    o.push_back({"--variant", "NAME",
                 "draw the glTF's KHR_materials_variants variant NAME (`facet info` lists them); "
                 "default: the file's default materials"});
    o.push_back({"--env", "FILE.hdr|sky|neutral|none",
                 "image-based lighting from an equirectangular Radiance .hdr, or a procedural one "
                 "(no file): 'sky', 'neutral' (a grey studio: the default for a model without "
                 "lights of its own); 'none' turns it off (lights and a constant ambient only); "
                 "without --pipeline it uses pipelines/forward_ibl.json"});
    o.push_back({"--no-cache", "",
                 "recompute the environment's irradiance, prefiltered specular and BRDF LUT "
                 "instead of loading them from the disk cache ($XDG_CACHE_HOME/facet/ibl)"});
}

void add_pipeline_options(std::vector<OptionSpec>& o, bool pipeline_flag) {
    if (pipeline_flag)
        o.push_back({"--pipeline", "PATH",
                     "pipeline JSON; default: pipelines/forward.json of the Facet root"});
    o.push_back({"--set", "PASS.PARAM=VALUE",
                 "set a pass parameter without editing the file (numbers, true/false, enum names, "
                 "vectors as 0,0,0)",
                 true});
    o.push_back({"--disable", "PASS", "disable a pass (readers get its slots' fallbacks)", true});
}

void add_debug_options(std::vector<OptionSpec>& o) {
    o.push_back({"--no-cull", "", "debug: keep passes that do not reach the output"});
    o.push_back({"--no-alias", "", "debug: give every transient resource its own texture"});
    o.push_back({"--poison", "", "debug: fill transients with NaN/magenta when acquired"});
}

namespace {
void check_map_slot(const std::string& slot, const std::string& context) {
    if (parse_map_slot(slot)) return;
    std::string msg = context + ": unknown map slot '" + slot + "'";
    if (auto c = closest(slot, map_slots()); !c.empty()) msg += " (did you mean '" + c + "'?)";
    msg += "; slots:";
    for (const auto& s : map_slots())
        msg += " " + s;
    throw input_error(msg);
}
}  // namespace

SceneSetup scene_setup_from(const ParsedArgs& args) {
    SceneSetup s;
    s.path = args.get_or("--scene", "");
    if (args.has("--scene") && s.path.empty()) throw input_error("--scene: empty path");
    if (auto c = args.get("--camera")) s.camera = parse_int(*c, "--camera", 0, 1 << 20);
    if (auto o = args.get("--orbit")) s.orbit = parse_orbit(*o, "--orbit");
    if (s.camera && s.orbit)
        throw input_error("--camera and --orbit both choose the camera: give one of them");
    for (const auto& l : args.all("--light"))
        s.lights.push_back(parse_light(l, "--light"));
    for (const auto& l : args.all("--point-light"))
        s.point_spot_lights.push_back(parse_point_light(l, "--point-light"));
    for (const auto& l : args.all("--spot-light"))
        s.point_spot_lights.push_back(parse_spot_light(l, "--spot-light"));
    if (auto c = args.get("--shadow-cascades"))
        s.shadow_cascades = parse_int(*c, "--shadow-cascades", 1, kMaxShadowCascades);
    for (const auto& m : args.all("--map")) {
        auto [slot, path] = parse_key_value(m, "--map", "SLOT=PATH (e.g. --map albedo=wood.png)");
        check_map_slot(slot, "--map " + m);
        s.maps.push_back({slot, path});
    }
    for (const auto& c : args.all("--color-space")) {
        auto [slot, space] = parse_key_value(c, "--color-space", "SLOT=auto|linear|srgb");
        check_map_slot(slot, "--color-space " + c);
        if (space != "auto" && space != "linear" && space != "srgb")
            throw input_error("--color-space " + c + ": expected auto, linear or srgb, got '" +
                              space + "'");
        s.color_spaces.push_back(c);
    }
    s.flip_v = args.has("--flip-v");
    s.allow_unsupported = args.has("--allow-unsupported");
    for (const auto& e : args.all("--ignore-extension")) {
        if (!is_switchable_extension(e)) {
            std::string msg =
                "--ignore-extension " + e + ": not a material extension Facet can turn off";
            if (auto c = closest(e, switchable_extensions()); !c.empty())
                msg += " (did you mean '" + c + "'?)";
            msg += "; names:";
            for (const auto& n : switchable_extensions())
                msg += " " + n;
            throw input_error(msg);
        }
        s.ignored_extensions.push_back(e);
    }
    s.variant = args.get_or("--variant", "");
    if (args.has("--variant") && s.variant.empty()) throw input_error("--variant: empty name");
    s.env = args.get_or("--env", "");
    return s;
}

PipelineSetup pipeline_setup_from(const ParsedArgs& args) {
    PipelineSetup p;
    if (auto env = args.get("--env")) {
        if (env->empty())
            throw input_error("--env: empty value; give FILE.hdr, 'sky', 'neutral' or 'none'");
        if (*env == kNoEnv)
            p.env_off = true;
        else
            p.env = *env;
    }
    p.pipeline_given = args.has("--pipeline");
    p.no_cache = args.has("--no-cache");
    p.path = args.get_or("--pipeline",
                         (p.env ? default_ibl_pipeline_path() : default_pipeline_path()).string());
    if (p.path.empty()) throw input_error("--pipeline: empty path");
    p.sets = args.all("--set");
    p.disables = args.all("--disable");
    p.cull = !args.has("--no-cull");
    p.alias = !args.has("--no-alias");
    p.poison = args.has("--poison");
    return p;
}

}  // namespace facet::app
