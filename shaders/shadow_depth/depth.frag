#version 450 core
// ShadowDepth: depth only; alpha-masked materials cut their holes into the map as well. The
// slope-scaled bias comes from glPolygonOffset; the constant and normal-offset biases are
// applied by the receiver (shaders/common/shadow.glsl).
#include "common/material.glsl"

layout(location = 0) in vec2 v_uv0;
layout(location = 1) in vec2 v_uv1;
layout(location = 2) in float v_alpha;  // vertex colour alpha (1 without colours)

void main() {
    if (int(u_material.alpha.x) == FACET_ALPHA_MASK && material_alpha(v_uv0, v_uv1) * v_alpha < u_material.alpha.y)
        discard;
}
