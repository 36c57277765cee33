#pragma once
// The default view of a model that brings no camera: a 3/4 view from a fixed direction whose
// distance (and aim) is the tightest at which every instance's box projects inside the image,
// less a margin, for the output's aspect ratio. The aspect is only known where the output size
// is (the app), so the fit is a function of it: the importer fits for 16:9 and the app refits.
//
// Why boxes per instance and not the scene's bounding sphere: a sphere around a long or flat
// model is mostly empty, so framing it leaves the model a sliver of the image; the scene's one
// axis-aligned box overshoots rotated parts. The 8 corners of each instance box are cheap and
// never cut the model off (the geometry lies inside them).
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet {

struct FramingOptions {
    float yaw_deg = 30.0f;  // about +Y as orbit_camera: 0 = from +Z (the glTF front), 90 = from +X
    // Degrees above the horizon; < -90 = framing_pitch(bounds) (20°, higher for flat models).
    float pitch_deg = -1000.0f;
    float yfov = glm::radians(45.0f);
    // How far from the image centre the fitted corners may reach, as a share of the half-size
    // (NDC): 0.85 leaves 7.5 % of the width or height free on each side (0.9 looked cramped on
    // box-shaped models, whose corners are the model's own).
    float fill = 0.85f;
};

// 20° above the horizon, rising smoothly to 45° as the model gets flatter than 0.35 of its
// footprint (height / max(width, depth)): a plate or carpet lying on the ground seen from 20°
// is a thin strip; from 45° its top reads. Models stand in glTF's Y-up.
float framing_pitch(const Bounds& bounds);

// The 8 corners of every instance's world-space box (the scene's box when it has no instances).
std::vector<glm::vec3> framing_points(const Scene& scene);

// A camera looking from (yaw, pitch) that holds every point inside `fill` of the image at
// `aspect` (width / height), at the smallest such distance: at least one point touches the
// margin on one axis. The aim is re-centred on the points' projected extent, so lopsided models
// use the image too. Near and far planes enclose the points. Degenerate input (no points, a
// single point) gives a unit-sized view of it.
Camera frame_points(const std::vector<glm::vec3>& points, float aspect,
                    const FramingOptions& options = {});

// frame_points(framing_points(scene)) with the pitch from framing_pitch(scene.bounds) unless the
// options give one. Named "framing" (core/scene/import.h: the camera a file without one gets).
Camera framing_camera(const Scene& scene, float aspect, const FramingOptions& options = {});

}  // namespace facet
