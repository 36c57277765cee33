#version 450 core
// EnvironmentCubemap's procedural environments: each texel of the 6-layer target gets the
// radiance in its direction: a sky gradient, a neutral studio (the default for models without
// lights) or a uniform white (the furnace test), times u_intensity. (An .hdr file is resampled
// into the faces on the CPU: passes/equirect_cube.h.)
#include "ibl/cube.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f) uniform writeonly image2DArray u_out;
uniform int u_size;
uniform int u_mode;  // 0 sky, 1 uniform, 2 neutral
uniform float u_intensity;

vec3 sky(vec3 d) {
    const vec3 zenith = vec3(0.20, 0.40, 0.85), horizon = vec3(0.95, 0.92, 0.88);
    const vec3 ground = vec3(0.30, 0.27, 0.24);
    const vec3 sun_dir = normalize(vec3(0.5, 0.6, 0.4));
    vec3 c = d.y >= 0.0 ? mix(horizon, zenith, pow(d.y, 0.6)) : mix(horizon, ground, pow(-d.y, 0.4));
    // A soft sun glow: something for rough and smooth metals to reflect.
    c += vec3(8.0, 7.0, 5.5) * pow(max(dot(d, sun_dir), 0.0), 256.0);
    return c;
}

// A soft rectangular light centred on direction `axis`: half-extents (tangent of the angle)
// along its horizontal and vertical sides, edges blurred over `soft` so that a 64² cube and a
// few hundred prefilter samples resolve it without ringing.
float softbox(vec3 d, vec3 axis, vec2 half_size, float soft) {
    float w = dot(d, axis);
    if (w <= 0.0) return 0.0;
    vec3 t = normalize(cross(vec3(0.0, 1.0, 0.0), axis));
    vec3 b = cross(axis, t);
    vec2 p = abs(vec2(dot(d, t), dot(d, b)) / w);
    return smoothstep(half_size.x + soft, half_size.x - soft, p.x) *
           smoothstep(half_size.y + soft, half_size.y - soft, p.y);
}

// A neutral photo studio: grey (no hue, so it does not tint the model), brighter above than
// below, a large soft key box up front-left (where default_lights()' key comes from, so the
// reflections agree with the shadows) and a tall strip at the right-back for rim highlights.
vec3 neutral(vec3 d) {
    const float top = 0.70, horizon = 0.45, floor_ = 0.16;
    float g = d.y >= 0.0 ? mix(horizon, top, smoothstep(0.0, 1.0, d.y))
                         : mix(horizon, floor_, smoothstep(0.0, 0.35, -d.y));
    const vec3 key_dir = normalize(vec3(-0.41, 0.77, 0.49));  // azimuth -40, elevation 50
    const vec3 rim_dir = normalize(vec3(0.75, 0.30, -0.59));  // behind, on the right
    g += 4.0 * softbox(d, key_dir, vec2(0.45, 0.32), 0.12);
    g += 2.5 * softbox(d, rim_dir, vec2(0.12, 0.55), 0.06);
    return vec3(g);
}

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size) return;
    vec3 d = ibl_cube_dir(id.z, vec2(id.xy), u_size);
    vec3 c;
    if (u_mode == 0) {
        c = sky(d);
    } else if (u_mode == 1) {
        c = vec3(1.0);
    } else {
        c = neutral(d);
    }
    imageStore(u_out, id, vec4(c * u_intensity, 1.0));
}
