#version 450 core
// ReferenceShadow's G-buffer: the world position and geometric normal of the surface each
// sample sees, from the same vertex shader and surface code as PBRForward, so the CPU traces
// shadow rays from exactly the points PBRForward shades. Alpha MASK discards like PBRForward.
#include "common/surface.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;  // vertex colour (white without)

layout(location = 0) out vec4 o_position;  // xyz world, w = 1 where a surface was drawn
layout(location = 1) out vec4 o_normal;    // geometric normal, viewer's side

void main() {
    Surface s = surface_evaluate(v_world_pos, v_normal, v_tangent, v_uv0, v_uv1, gl_FrontFacing, v_color);
    if (s.alpha_mode == SURFACE_ALPHA_MASK && s.alpha < s.alpha_cutoff) discard;
    o_position = vec4(v_world_pos, 1.0);
    o_normal = vec4(s.geom_normal, 0.0);
}
