#include "app/scene_loader.h"

#include <algorithm>
#include <cmath>

#include "app/errors.h"
#include "core/log.h"
#include "core/scene/default_scene.h"
#include "core/scene/extension_off.h"
#include "core/scene/framing.h"
#include "core/scene/import.h"

namespace facet::app {

Scene load_scene(const SceneSetup& setup) {
    Scene scene;
    if (setup.path.empty()) {
        scene = make_default_scene();
        if (!setup.maps.empty() || setup.flip_v || !setup.color_spaces.empty())
            log::warn("--map, --flip-v and --color-space apply to imported models (--scene); the "
                      "built-in scene has no texture maps");
        if (!setup.ignored_extensions.empty())
            log::warn("--ignore-extension applies to glTF models (--scene); the built-in scene "
                      "has no glTF extensions");
    } else {
        ImportOptions options;
        options.flip_v = setup.flip_v;
        options.allow_unsupported = setup.allow_unsupported;
        try {
            for (const auto& m : setup.maps)
                add_map_override(options, m.slot + "=" + m.path);
            for (const auto& c : setup.color_spaces)
                add_color_space(options, c);
            scene = import_scene(setup.path, options);
        } catch (const SceneError& e) {
            throw input_error(std::string("cannot load scene: ") + e.what());
        }
        // The names are checked (setup.cpp): every one can be turned off.
        for (const auto& name : setup.ignored_extensions)
            log::warn("{}", turn_off_extension(scene, name));
    }
    if (!setup.variant.empty()) {
        scene.variant = scene.find_variant(setup.variant);
        if (scene.variant < 0) {
            std::string known;
            for (const auto& v : scene.variants)
                known += (known.empty() ? "" : ", ") + v.name;
            throw input_error(
                "--variant " + setup.variant + ": " +
                (setup.path.empty() ? std::string("the built-in scene") : setup.path) +
                (known.empty()
                     ? " has no material variants (KHR_materials_variants)"
                     : " has no variant '" + setup.variant + "'; its variants: " + known));
        }
    }
    if (setup.replaces_lights()) {
        scene.lights.clear();
        scene.uses_default_lights = false;
        for (const auto& l : setup.lights)
            scene.lights.push_back(
                light_from_angles(l.azimuth_deg, l.elevation_deg, l.lux, l.color));
        for (const auto& l : setup.point_spot_lights)
            scene.lights.push_back(l);
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            scene.lights[i].name = "light " + std::to_string(i);
    }
    if (setup.shadow_cascades)
        for (Light& l : scene.lights)
            l.shadow_cascades = *setup.shadow_cascades;
    return scene;
}

Camera choose_camera(const Scene& scene, const SceneSetup& setup, float aspect) {
    FramingOptions framing;
    framing.yaw_deg = kDefaultOrbitYaw;
    if (setup.camera) {
        const int n = *setup.camera;
        if (n == 0 && scene.uses_default_camera) return framing_camera(scene, aspect, framing);
        if (n < 0 || std::size_t(n) >= scene.cameras.size())
            throw input_error("--camera " + std::to_string(n) + ": " +
                              (scene.cameras.empty()
                                   ? std::string("the scene has no cameras (use --orbit)")
                                   : "the scene has " + std::to_string(scene.cameras.size()) +
                                         " camera(s): 0.." +
                                         std::to_string(scene.cameras.size() - 1)));
        return scene.cameras[std::size_t(n)];
    }
    if (setup.orbit) {
        if (setup.orbit->distance_radii)
            return orbit_camera(scene.bounds, setup.orbit->yaw_deg, setup.orbit->pitch_deg,
                                *setup.orbit->distance_radii);
        framing.yaw_deg = setup.orbit->yaw_deg;
        framing.pitch_deg = setup.orbit->pitch_deg;
        return framing_camera(scene, aspect, framing);
    }
    // The import's framing camera was fitted for 16:9: refit it for this output.
    if (!scene.cameras.empty() && !scene.uses_default_camera) return scene.cameras.front();
    return framing_camera(scene, aspect, framing);
}

LightAngles angles_of(const DirectionalLight& light) {
    // light_from_angles: direction = -(sin az cos el, sin el, cos az cos el).
    glm::vec3 to_light = -light.direction;
    const float len = glm::length(to_light);
    if (!(len > 0.0f)) return {0.0f, 90.0f};
    to_light /= len;
    LightAngles a;
    a.elevation_deg = glm::degrees(std::asin(std::clamp(to_light.y, -1.0f, 1.0f)));
    a.azimuth_deg = glm::degrees(std::atan2(to_light.x, to_light.z));
    return a;
}

}  // namespace facet::app
