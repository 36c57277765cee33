#pragma once
// Drawing the shadow casters into a depth map, shared by ShadowDepth (directional and spot maps)
// and PointShadowDepth (cube faces): depth only, blended surfaces cast nothing, double-sided
// materials are never culled.
#include <vector>

#include <glm/glm.hpp>

#include "core/gl/shader.h"
#include "graph/pass.h"
#include "passes/bound_program.h"

namespace facet::passes {

enum class ShadowCull { Back = 0, Front = 1, None = 2 };

gl::ProgramDesc shadow_depth_program(bool linear_depth);
// shadow_depth_program(linear_depth), linked and bound by name (the material's block and maps:
// the shader reads the alpha mode and base colour alpha).
BoundProgram build_shadow_depth_program(const std::string& where, bool linear_depth,
                                        std::vector<std::filesystem::path>& watched);

// The depth state of a shadow map: depth test and writes on, no colour, the slope-scaled bias
// (glPolygonOffset, for rasterized depth) when `polygon_offset` > 0.
void begin_shadow_depth(float polygon_offset);

// Draws every caster with `program` (its u_light_view_proj already set).
void draw_shadow_casters(const graph::FrameData& frame, const BoundProgram& program,
                         ShadowCull cull);

}  // namespace facet::passes
