// One table: each switchable extension, the material fields it owns, and what is left without it.
#include "core/scene/extension_off.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace facet {

namespace {

struct Switch {
    const char* name;
    const char* without;  // "rendered without <without>"
    // Resets the extension's fields of `m` to `d` (a default Material): its defaults.
    std::function<void(Material& m, const Material& d)> reset;
};

const std::vector<Switch>& switches() {
    static const std::vector<Switch> table = {
        {"KHR_materials_ior", "its ior (1.5)",
         [](Material& m, const Material& d) { m.ior = d.ior; }},
        {"KHR_materials_specular", "its specular strength and colour",
         [](Material& m, const Material& d) {
             m.specular_strength = d.specular_strength;
             m.specular_color = d.specular_color;
             m.specular_texture = d.specular_texture;
             m.specular_color_texture = d.specular_color_texture;
         }},
        {"KHR_materials_clearcoat", "a clearcoat",
         [](Material& m, const Material& d) {
             m.clearcoat_factor = d.clearcoat_factor;
             m.clearcoat_roughness = d.clearcoat_roughness;
             m.clearcoat_normal_scale = d.clearcoat_normal_scale;
             m.clearcoat_texture = d.clearcoat_texture;
             m.clearcoat_roughness_texture = d.clearcoat_roughness_texture;
             m.clearcoat_normal_texture = d.clearcoat_normal_texture;
         }},
        {"KHR_materials_sheen", "sheen",
         [](Material& m, const Material& d) {
             m.sheen_color = d.sheen_color;
             m.sheen_roughness = d.sheen_roughness;
             m.sheen_color_texture = d.sheen_color_texture;
             m.sheen_roughness_texture = d.sheen_roughness_texture;
         }},
        {"KHR_materials_transmission", "transmission (opaque)",
         [](Material& m, const Material& d) {
             m.transmission_factor = d.transmission_factor;
             m.transmission_texture = d.transmission_texture;
         }},
        {"KHR_materials_volume", "a volume (thin-walled, no absorption)",
         [](Material& m, const Material& d) {
             m.thickness_factor = d.thickness_factor;
             m.thickness_texture = d.thickness_texture;
             m.attenuation_distance = d.attenuation_distance;
             m.attenuation_color = d.attenuation_color;
         }},
        {"KHR_materials_iridescence", "iridescence",
         [](Material& m, const Material& d) {
             m.iridescence_factor = d.iridescence_factor;
             m.iridescence_ior = d.iridescence_ior;
             m.iridescence_thickness_min = d.iridescence_thickness_min;
             m.iridescence_thickness_max = d.iridescence_thickness_max;
             m.iridescence_texture = d.iridescence_texture;
             m.iridescence_thickness_texture = d.iridescence_thickness_texture;
         }},
        {"KHR_materials_anisotropy", "anisotropy",
         [](Material& m, const Material& d) {
             m.anisotropy_strength = d.anisotropy_strength;
             m.anisotropy_rotation = d.anisotropy_rotation;
             m.anisotropy_texture = d.anisotropy_texture;
         }},
        {"KHR_materials_emissive_strength", "its emissive strength (1)",
         [](Material& m, const Material& d) { m.emissive_strength = d.emissive_strength; }},
    };
    return table;
}

const Switch* find_switch(const std::string& name) {
    for (const Switch& s : switches())
        if (name == s.name) return &s;
    return nullptr;
}

}  // namespace

const std::vector<std::string>& switchable_extensions() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const Switch& s : switches())
            out.push_back(s.name);
        return out;
    }();
    return names;
}

bool is_switchable_extension(const std::string& name) {
    return find_switch(name) != nullptr;
}

std::string turn_off_extension(Scene& scene, const std::string& name) {
    const Switch* s = find_switch(name);
    if (!s) throw std::invalid_argument("turn_off_extension: '" + name + "' is not switchable");
    const Material defaults;
    for (Material& m : scene.materials)
        s->reset(m, defaults);
    auto it = std::find_if(scene.features.begin(), scene.features.end(), [&](const FileFeature& f) {
        return f.kind == "extension" && f.name == name;
    });
    std::string msg;
    if (it == scene.features.end()) {
        msg = scene.source + ": --ignore-extension " + name + ": the file does not use it";
    } else {
        it->support = Support::Ignored;
        it->quiet = false;
        it->effect = std::string(kTurnedOff) + "rendered without " + s->without;
        msg = scene.source + ": " + describe(*it) + " is " + it->effect;
    }
    scene.warnings.push_back(msg);
    return msg;
}

}  // namespace facet
