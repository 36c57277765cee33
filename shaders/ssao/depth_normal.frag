#version 450 core
// DepthNormal: the depth and world-space geometric normal of the surface each pixel sees, for
// screen-space AO. Same vertex shader and surface code as PBRForward (alpha MASK discards
// alike), so the AO describes exactly the surfaces PBRForward shades. The geometric normal,
// not the normal-mapped one: AO is a property of the geometry, and it is what the ray-traced
// reference (ReferenceAO) offsets and orients its rays by.
#include "common/surface.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;

layout(location = 0) out vec4 o_normal;  // xyz world geometric normal (viewer's side), w = 1

void main() {
    Surface s = surface_evaluate(v_world_pos, v_normal, v_tangent, v_uv0, v_uv1, gl_FrontFacing, v_color);
    if (s.alpha_mode == SURFACE_ALPHA_MASK && s.alpha < s.alpha_cutoff) discard;
    o_normal = vec4(s.geom_normal, 1.0);
}
