#pragma once
// What `render` and `view` share: the scene, camera, light and map options and the pipeline
// options, as option declarations (for the parser and --help) and as parsed settings (for the
// Host). One declaration per flag, so both commands accept and document the same thing.
#include <optional>
#include <string>
#include <vector>

#include "app/options.h"
#include "graph/plan.h"

namespace facet::app {

struct MapArg {
    std::string slot;  // a name core/scene/import.h's parse_map_slot() accepts
    std::string path;
};

struct SceneSetup {
    std::string path;                      // "" = the built-in scene
    std::optional<int> camera;             // index into the file's cameras (0 = first)
    std::optional<OrbitArg> orbit;         // orbit camera around the bounds
    std::vector<LightArg> lights;          // --light (directional)
    std::vector<Light> point_spot_lights;  // --point-light, then --spot-light
    // Any command-line light replaces all of the scene's lights (--light, then the others).
    bool replaces_lights() const { return !lights.empty() || !point_spot_lights.empty(); }
    std::optional<int> shadow_cascades;     // --shadow-cascades: every directional light's cascades
    std::vector<MapArg> maps;               // overrides of material maps (every material)
    std::vector<std::string> color_spaces;  // "SLOT=auto|linear|srgb"
    bool flip_v = false;
    bool allow_unsupported =
        false;  // --allow-unsupported: load files requiring unsupported extensions
    std::vector<std::string> ignored_extensions;  // --ignore-extension (checked names)
    std::string variant;  // --variant: a KHR_materials_variants name ("" = the defaults)
    std::string env;      // --env as given (the pipeline applies it: PipelineSetup)
};

struct PipelineSetup {
    std::string path;                   // the pipeline file (defaults resolved by the parser)
    std::vector<std::string> sets;      // "pass.param=value", applied in order
    std::vector<std::string> disables;  // pass names
    bool cull = true, alias = true, poison = false;  // compiler debug switches
    // --env: FILE.hdr, or "sky"/"uniform"/"neutral" (procedural); applied to every
    // EnvironmentCubemap pass before the --set edits. Without --pipeline it selects
    // pipelines/forward_ibl.json. A file with no lights gets "neutral" when nothing else is asked
    // for (choose_default_environment in app/environment_setup.h).
    std::optional<std::string> env;
    bool env_off = false;         // --env none: no environment, not even the default
    bool pipeline_given = false;  // --pipeline was given (the default environment stays out)
    bool no_cache = false;        // --no-cache: every IBL product is recomputed (and re-cached)
};

// The map slots that --map accepts, in display order (aliases such as basecolor also work).
const std::vector<std::string>& map_slots();

void add_scene_options(std::vector<OptionSpec>& options);
void add_pipeline_options(std::vector<OptionSpec>& options, bool pipeline_flag = true);
void add_debug_options(std::vector<OptionSpec>& options);

// Both throw CliError(2) for malformed values. They check syntax only: whether a file exists
// or a --set names a real param is checked when the Host loads them.
SceneSetup scene_setup_from(const ParsedArgs& args);
PipelineSetup pipeline_setup_from(const ParsedArgs& args);

}  // namespace facet::app
