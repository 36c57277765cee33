#pragma once
// The scene the options describe: the built-in scene or an imported file, with --light,
// --point-light, --spot-light, --map and --flip-v applied, and the camera that --camera /
// --orbit choose.
#include "app/setup.h"
#include "core/scene/scene.h"

namespace facet::app {

// Throws CliError(2): unreadable or unusable model, a --camera the file does not have, a map
// file that cannot be read.
Scene load_scene(const SceneSetup& setup);

// --camera N: the file's camera N; --orbit: an orbit camera around the bounds; neither: the
// scene's first camera, or the framing orbit when it has none. Throws CliError(2) for a
// --camera index the scene does not have.
Camera choose_camera(const Scene& scene, const SceneSetup& setup);

// The framing orbit used when a scene has no camera and for --orbit without a distance.
inline constexpr float kDefaultOrbitYaw = 25.0f, kDefaultOrbitPitch = 20.0f;
inline constexpr float kDefaultOrbitDistance = 2.6f;  // radii: the sphere fits a 45-degree view

// A light's direction as azimuth/elevation (degrees), the inverse of light_from_angles().
struct LightAngles {
    float azimuth_deg = 0, elevation_deg = 0;
};
LightAngles angles_of(const DirectionalLight& light);

}  // namespace facet::app
