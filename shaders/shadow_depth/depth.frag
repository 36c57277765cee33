#version 450 core
// ShadowDepth / PointShadowDepth: depth only; alpha-masked materials cut their holes into the
// map as well. Directional maps keep the rasterized (orthographic, hence linear) depth with
// glPolygonOffset's slope-scaled bias. Spot and point maps store a LINEAR depth instead, so the
// receiver compares distances with a bias in world units (shaders/common/shadow.glsl): along
// the spot's axis from its near plane, or the distance to the point light, over the range; the
// slope-scaled bias is added here (glPolygonOffset does not apply to gl_FragDepth).
#include "common/material.glsl"

layout(location = 0) in vec2 v_uv0;
layout(location = 1) in vec2 v_uv1;
layout(location = 2) in float v_alpha;  // vertex colour alpha (1 without colours)
layout(location = 3) in vec3 v_world;

#ifdef FACET_LINEAR_DEPTH
// x: 1 along the axis (spot), 2 distance (point); y: near; z: 1 / range; w: slope-scaled bias.
uniform vec4 u_depth_mode;
uniform vec3 u_light_pos;
uniform vec3 u_light_axis;
#endif

void main() {
    if (int(u_material.alpha.x) == FACET_ALPHA_MASK && material_alpha(v_uv0, v_uv1) * v_alpha < u_material.alpha.y)
        discard;
#ifdef FACET_LINEAR_DEPTH
    int mode = int(u_depth_mode.x);
    vec3 d = v_world - u_light_pos;
    float depth = (mode == 1 ? dot(d, u_light_axis) - u_depth_mode.y : length(d)) * u_depth_mode.z;
    float slope = max(abs(dFdx(depth)), abs(dFdy(depth)));
    gl_FragDepth = clamp(depth + u_depth_mode.w * slope, 0.0, 1.0);
#endif
}
