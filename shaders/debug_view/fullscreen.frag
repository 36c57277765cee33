#version 450 core
// DebugView views over a texture: a shadow map's depth, and the NaN/Inf finder over the HDR
// input (exact per pixel: texelFetch at the target's pixel).
#include "debug_view/debug_common.glsl"
#include "common/tonemap.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

uniform sampler2D u_source;            // HDR colour
uniform sampler2DArray u_shadow_source;  // the 2D shadow maps (no comparison)
uniform int u_view;
uniform float u_opacity;
uniform int u_has_source;
uniform int u_layer;  // the light's layer in u_shadow_source

void main() {
    vec3 c = vec3(0.0);
    if (u_has_source != 0 && u_view == DEBUG_SHADOW_MAP) {
        // Directional maps hold orthographic (linear) depth, spot maps linear depth along the
        // axis: both read as distance from the light's near plane over its range.
        ivec3 size = textureSize(u_shadow_source, 0);
        ivec2 p = clamp(ivec2(v_uv * vec2(size.xy)), ivec2(0), size.xy - 1);
        c = vec3(texelFetch(u_shadow_source, ivec3(p, u_layer), 0).r);
    } else if (u_has_source != 0) {
        ivec2 size = textureSize(u_source, 0);
        ivec2 p = clamp(ivec2(v_uv * vec2(size)), ivec2(0), size - 1);
        vec4 t = texelFetch(u_source, p, 0);
        if (u_view == DEBUG_NONFINITE) {
            bvec3 nan_ = bvec3(false), pinf = bvec3(false), ninf = bvec3(false);
            for (int k = 0; k < 3; ++k) {
                uint bits = floatBitsToUint(t[k]);
                bool special = (bits & 0x7f800000u) == 0x7f800000u;
                nan_[k] = special && (bits & 0x007fffffu) != 0u;
                pinf[k] = special && !nan_[k] && (bits & 0x80000000u) == 0u;
                ninf[k] = special && !nan_[k] && (bits & 0x80000000u) != 0u;
            }
            if (any(nan_)) c = vec3(1.0, 0.0, 1.0);
            else if (any(pinf)) c = vec3(1.0, 1.0, 0.0);
            else if (any(ninf)) c = vec3(0.0, 1.0, 1.0);
            else {
                float y = max(dot(max(t.rgb, 0.0), vec3(0.2126, 0.7152, 0.0722)), 0.0);
                c = vec3(0.25 * encode_srgb(y / (1.0 + y)));
            }
        }
    }
    o_color = vec4(c, u_opacity);
}
