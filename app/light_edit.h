#pragma once
// Lights as the user sees and edits them, without ImGui (so the rules are testable): the one-line
// summary `facet info` and the viewer panel print, a new light of each kind placed for the
// scene, numeric edits that keep a light valid (cone 0 <= inner < outer <= 90 degrees, range
// >= 0, a spot aimed at a target), and the light layout that decides when the Host recompiles.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace facet::app {

// "lux" for directional lights, "cd" (candela) for point and spot lights.
const char* intensity_unit(LightType type);
// "point, 15 cd, range unlimited, casts shadow"; spots add "cone 15-25 deg".
std::string light_summary(const Light& light);

// A light of `type` that lights the scene's bounds: directional from azimuth 0, elevation 45
// at 2 lux; point and spot lights above and in front of the bounds at 1.8 radii from the
// centre, with the candela that gives 2 lux there (inverse square), the spot aimed at the
// centre with a 20..30 degree cone. Named "light <index>", shadow-casting, range unlimited.
Light new_light(LightType type, const Bounds& bounds, std::size_t index);

// Changes a light's kind, keeping name, colour and shadow flag. Between directional (lux) and
// point / spot (candela) the placement and intensity of new_light() are taken; point <-> spot
// keeps position, intensity and range (a point becoming a spot aims at the bounds' centre).
void change_light_type(Light& light, LightType type, const Bounds& bounds);

// Points `light` from its position at `target`; false (light unchanged) when they coincide.
bool aim_light(Light& light, const glm::vec3& target);
// Where the panel shows a spot's target: along its direction, as far as the bounds' centre
// lies ahead of it (at least 1 unit).
glm::vec3 light_target(const Light& light, const Bounds& bounds);
// Cone angles in degrees, clamped so that 0 <= inner < outer <= 90 (the outer wins a tie).
void set_cone_degrees(Light& light, float inner_deg, float outer_deg);
// Range in metres; anything <= 0 (or not finite) is unlimited (0).
void set_range(Light& light, float range);

// What of the lights the compiled plan and the passes' prepare() depend on: how many, their
// kinds and which cast shadows (ShadowDepth instance i renders the i-th shadow caster's cascade).
struct LightSlot {
    LightType type = LightType::Directional;
    bool casts_shadow = false;
    int shadow_cascades = 1;  // a ShadowDepth instance (and map layer) per cascade
    bool operator==(const LightSlot&) const = default;
};
std::vector<LightSlot> light_layout(const std::vector<Light>& lights);

}  // namespace facet::app
