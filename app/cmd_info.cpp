// `facet info FILE`: what a model file uses and what Facet does with each (issue 16: nothing
// dropped in silence). Imports on the CPU only (no GL context), so it runs anywhere.
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "app/commands.h"
#include "app/errors.h"
#include "app/light_edit.h"
#include "app/options.h"
#include "core/scene/import.h"

namespace facet::app {

const CommandSpec& info_spec() {
    static const CommandSpec spec = [] {
        CommandSpec s;
        s.name = "info";
        s.summary =
            "Load a model without a GPU and list what it holds and what Facet does with each "
            "part:\n"
            "counts, extensions used and required, vertex attributes, skins, morph targets,\n"
            "animations, light kinds; each marked supported, partly or ignored. Then every light\n"
            "drawn: kind, intensity (lux or candela), range, cone, shadow.";
        s.synopsis = {"info FILE [--json]"};
        s.positionals = {"FILE"};
        s.options = {{"--json", "", "print the same as one JSON object"}};
        s.notes =
            "A file whose extensionsRequired names an unsupported extension is listed (marked "
            "required), not refused.\nExit codes: 0 listed, 2 unreadable or malformed file.\n";
        return s;
    }();
    return spec;
}

namespace {

// The import gives Facet's own lights / camera when the file has none (and says so).
bool default_lights(const Scene& s) {
    return s.uses_default_lights;
}
bool default_camera(const Scene& s) {
    return s.uses_default_camera;
}

std::string section_of(const FileFeature& f) {
    if (f.kind == "extension") return "extensions";
    if (f.kind == "attribute") return "attributes";
    return "other";
}

std::string text_report(const Scene& s) {
    std::ostringstream o;
    o << s.source << "\n";
    o << "  meshes " << s.meshes.size() << ", instances " << s.instances.size() << ", triangles "
      << s.triangle_count() << ", materials " << s.materials.size() << ", textures "
      << s.textures.size() << "\n";
    o << "  lights: " << s.lights.size()
      << (default_lights(s) ? " (Facet's default key + fill, with the neutral environment: the "
                              "file has none it can draw)"
                            : "");
    for (const auto& f : s.features)
        if (f.kind == "light" && f.support == Support::Ignored)
            o << ", " << f.count << " " << f.name << " (skipped)";
    o << "\n";
    for (std::size_t i = 0; i < s.lights.size(); ++i)
        o << "    " << i << " '" << s.lights[i].name << "': " << light_summary(s.lights[i]) << "\n";
    o << "  cameras: " << s.cameras.size()
      << (default_camera(s) ? " (Facet's framing view: the file has none)" : "") << "\n";
    if (!s.variants.empty()) {
        o << "  variants (--variant NAME):";
        for (const auto& v : s.variants)
            o << " " << v.name;
        o << "\n";
    }
    for (const char* section : {"extensions", "attributes", "other"}) {
        bool any = false;
        for (const auto& f : s.features) {
            if (section_of(f) != section) continue;
            if (!any) o << "  " << section << ":\n";
            any = true;
            std::string label = describe(f);
            if (f.required_index >= 0) label += " [required]";
            o << "    " << label << ": " << support_name(f.support);
            if (!f.effect.empty()) o << ": " << f.effect;
            o << "\n";
        }
        if (!any && std::string(section) == "extensions") o << "  extensions: none\n";
    }
    const std::string ignored = ignored_suffix(s.features);
    o << "  ignored: "
      << (ignored.empty() ? "nothing" : ignored.substr(std::string("; ignored: ").size())) << "\n";
    return o.str();
}

std::string json_report(const Scene& s) {
    using json = nlohmann::ordered_json;
    json j;
    j["file"] = s.source;
    j["meshes"] = s.meshes.size();
    j["instances"] = s.instances.size();
    j["triangles"] = s.triangle_count();
    j["materials"] = s.materials.size();
    j["textures"] = s.textures.size();
    j["default_lights"] = default_lights(s);
    j["lights"] = json::array();
    for (const auto& l : s.lights) {
        json e;
        e["name"] = l.name;
        e["type"] = light_type_name(l.type);
        e["intensity"] = l.intensity;
        e["unit"] = l.type == LightType::Directional ? "lux" : "candela";
        if (l.type != LightType::Directional) {
            e["position"] = {l.position.x, l.position.y, l.position.z};
            e["range"] = l.range;  // 0 = unlimited
        }
        if (l.type != LightType::Point)
            e["direction"] = {l.direction.x, l.direction.y, l.direction.z};
        if (l.type == LightType::Spot) {
            e["inner_cone_deg"] = glm::degrees(l.inner_cone_angle);
            e["outer_cone_deg"] = glm::degrees(l.outer_cone_angle);
        }
        e["casts_shadow"] = l.casts_shadow;
        j["lights"].push_back(e);
    }
    j["cameras"] = s.cameras.size();
    j["default_camera"] = default_camera(s);
    j["variants"] = json::array();
    for (const auto& v : s.variants)
        j["variants"].push_back(v.name);
    j["features"] = json::array();
    for (const auto& f : s.features) {
        json e;
        e["kind"] = f.kind;
        e["name"] = f.name;
        e["count"] = f.count;
        e["unit"] = f.unit;
        e["support"] = support_name(f.support);
        e["effect"] = f.effect;
        e["required"] = f.required_index >= 0;
        j["features"].push_back(e);
    }
    return j.dump(2) + "\n";
}

}  // namespace

int cmd_info(const std::vector<std::string>& args, std::ostream& out, std::ostream&) {
    const CommandSpec& spec = info_spec();
    const ParsedArgs a = parse_args(spec, args);
    if (a.help) {
        out << format_help(spec);
        return kExitOk;
    }
    ImportOptions options;
    options.allow_unsupported = true;  // listing a file is never refused for what it requires
    Scene scene;
    try {
        scene = import_scene(a.positionals.front(), options);
    } catch (const SceneError& e) {
        throw input_error(std::string("cannot load scene: ") + e.what());
    }
    out << (a.has("--json") ? json_report(scene) : text_report(scene));
    return kExitOk;
}

}  // namespace facet::app
