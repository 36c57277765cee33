#pragma once
// KHR_lights_punctual as Facet reads it: the file's light definitions, validated against the
// extension (type required and known, colour 3 numbers in [0,1], intensity >= 0, range > 0,
// a "spot" object for spot lights with 0 <= inner < outer <= pi/2), then placed by the nodes
// that use them. Errors are SceneErrors naming the file and the JSON pointer.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

#include "core/scene/scene.h"

namespace facet {

// Every light of the document's extensions.KHR_lights_punctual.lights, in file order, with
// type, name, colour, intensity, range and cone angles set (position and direction are the
// node's: place_gltf_light). `warnings` gets what is valid but unused (a directional light's
// range, a "spot" object on a light that is not a spot). Empty when the document has none.
std::vector<Light> read_gltf_light_definitions(const nlohmann::json& doc, const std::string& file,
                                               std::vector<std::string>& warnings);

// The light a node instantiates: position = the node's world origin, direction = its -Z axis
// (normalized; a degenerate matrix falls back to straight down). `fallback_name` names a light
// the file leaves unnamed (the node's name). Lights from files cast shadows.
Light place_gltf_light(const Light& definition, const glm::mat4& world,
                       const std::string& fallback_name);

}  // namespace facet
