#version 450 core
// TAA resolve (passes/taa.cpp): this frame's jittered colour blended with the reprojected,
// neighbourhood-clamped history, in linear HDR. Every pixel is written.
layout(location = 0) out vec4 o_color;

uniform sampler2D u_color;    // texelFetch
uniform sampler2D u_depth;    // texelFetch
uniform sampler2D u_history;  // bilinear, clamped
uniform mat4 u_reproject;    // this frame's NDC → last frame's NDC
uniform float u_alpha;       // weight of this frame
uniform int u_clamp;
uniform int u_mode;          // 0 history invalid, 1 still camera, 2 moved

vec3 rgb_to_ycocg(vec3 c) {
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b,
                -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}
vec3 ycocg_to_rgb(vec3 c) {
    return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z);
}

void main() {
    const ivec2 size = textureSize(u_color, 0);
    const ivec2 p = ivec2(gl_FragCoord.xy);
    const vec3 current = texelFetch(u_color, p, 0).rgb;
    if (u_mode == 0) {
        o_color = vec4(current, 1.0);
        return;
    }
    vec3 history;
    if (u_mode == 1) {
        // A still camera: the same pixel, read exactly (no resampling blur).
        history = texelFetch(u_history, p, 0).rgb;
    } else {
        const float depth = texelFetch(u_depth, p, 0).r;
        const vec2 uv = (vec2(p) + 0.5) / vec2(size);
        vec4 prev = u_reproject * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
        const vec2 prev_uv = prev.xy / prev.w * 0.5 + 0.5;
        if (any(lessThan(prev_uv, vec2(0.0))) || any(greaterThan(prev_uv, vec2(1.0)))) {
            o_color = vec4(current, 1.0);  // came from outside last frame's view
            return;
        }
        history = textureLod(u_history, prev_uv, 0.0).rgb;
    }
    if (u_clamp != 0) {
        vec3 lo = vec3(1e30), hi = vec3(-1e30);
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x) {
                const vec3 s = rgb_to_ycocg(
                    texelFetch(u_color, clamp(p + ivec2(x, y), ivec2(0), size - 1), 0).rgb);
                lo = min(lo, s);
                hi = max(hi, s);
            }
        const vec3 h = rgb_to_ycocg(history);
        const vec3 clamped = clamp(h, lo, hi);
        // Only a history outside the box is converted back: one inside stays bit-exact.
        if (clamped != h) history = ycocg_to_rgb(clamped);
    }
    // history + (current - history) * alpha: a constant input stays exactly constant.
    o_color = vec4(history + (current - history) * u_alpha, 1.0);
}
