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

// --camera N: the file's camera N; --orbit YAW,PITCH,DIST: an orbit camera DIST bounding-sphere
// radii from the centre; --orbit YAW,PITCH: the framing view (core/scene/framing.h) from that
// direction; neither: the file's first camera, or, when the file has none, the framing view
// from kDefaultOrbitYaw and framing_pitch(). `aspect` (width / height of the output) is what
// the framing fits. Throws CliError(2) for a --camera index the scene does not have.
Camera choose_camera(const Scene& scene, const SceneSetup& setup, float aspect);

// The default view's direction: 30° to the right of the glTF front (+Z), 20° above the horizon
// (framing_pitch() raises it for flat models). The key light comes from the left (azimuth −40°),
// so the camera sees lit and shaded faces both.
inline constexpr float kDefaultOrbitYaw = 30.0f, kDefaultOrbitPitch = 20.0f;
// The viewer's orbit controls when a view has no distance of its own (bounding-sphere radii:
// the sphere fits a 45-degree view).
inline constexpr float kDefaultOrbitDistance = 2.6f;

// A light's direction as azimuth/elevation (degrees), the inverse of light_from_angles().
struct LightAngles {
    float azimuth_deg = 0, elevation_deg = 0;
};
LightAngles angles_of(const DirectionalLight& light);

}  // namespace facet::app
