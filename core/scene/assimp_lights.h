#pragma once
// Lights of formats read through Assimp alone (FBX, Collada, ...): directional, point and spot
// aiLights as Facet Lights. A pure function of the aiLight and its node's world matrix, so the
// conversion rules are tested without a file.
#include <optional>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

struct aiLight;

namespace facet {

// nullopt for kinds Facet does not draw (ambient, area, undefined) and for a light without
// colour (black or not finite); those are in the feature report (scan_assimp_features).
// - position: world × mPosition; direction: world's 3×3 × mDirection, normalized (the node
//   carries the orientation: FBX lights point along the node's -Y, Collada's along -Z).
// - Assimp multiplies colour by intensity: the peak component is the intensity, colour / peak
//   the colour. Facet reads it as lux (directional) or candela (point, spot); the formats carry
//   no photometric units, so this is an approximation.
// - range 0 (unlimited): Assimp gives constant / linear / quadratic attenuation coefficients,
//   not a distance, and Facet's falloff is the physical inverse square.
// - spot cones: Assimp's readers copy the formats' cone angles (FBX InnerAngle / OuterAngle,
//   Collada falloff_angle), which are whole cone widths, into mAngleInnerCone / mAngleOuterCone;
//   glTF's are measured from the axis, so they are halved, then clamped to
//   0 <= inner < outer <= pi/2.
std::optional<Light> light_from_assimp(const aiLight& light, const glm::mat4& world);

}  // namespace facet
