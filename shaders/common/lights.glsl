// The lights of a frame as PBRForward, ShadowMask and DebugView see them (passes/light_block.h
// fills both blocks once per frame): every KHR_lights_punctual kind, any number of them, in a
// storage buffer grouped by how they are shadowed, so that each group is a plain loop with no
// per-light branch on the shadow kind (llvmpipe runs every arm of a branch under a mask):
//   [0, n_map)               directional and spot lights with a 2D map (layer in u_shadow_maps)
//   [n_map, n_map + n_cube)  point lights with a cube map (cube in u_shadow_cubes)
//   [.., + n_plain)          lights without a shadow
//   [total, ..)              cascades 1.. of cascaded directional lights (common/shadow.glsl)
#ifndef FACET_LIGHTS_GLSL
#define FACET_LIGHTS_GLSL

const int LIGHT_DIRECTIONAL = 0;
const int LIGHT_POINT = 1;
const int LIGHT_SPOT = 2;

struct LightData {
    vec4 position_range;  // xyz: position (world; point, spot), w: range (0 = unlimited)
    vec4 direction_type;  // xyz: direction the light travels (world, normalized), w: kind
    vec4 radiance;        // rgb: colour × intensity (lux: directional; candela: point, spot),
                          // a: the light's index in the scene (visibility channels)
    vec4 cone;            // spot: x = 1 / max(cos inner - cos outer, 1e-3), y = -cos outer · x;
                          // z: shadow layer (2D array layer, or cube index), w: shadow near
    mat4 shadow_matrix;   // 2D maps: world → map, uv = xy / w in [0,1]², ortho depth z / w
    vec4 shadow_params;   // x: texel size (world; spot and point: per unit of distance),
                          // y: 1 / depth range (world), z: constant bias (texels),
                          // w: normal-offset bias (texels)
    vec4 cascade;         // cascaded directional maps: x = count (0 or 1: one map), y = the
                          // record of cascade 1 (cascades 1.. follow the lights, beyond total)
    vec4 cascade_far;     // the view depth where cascade k's slice ends
};

layout(std140) uniform LightBlock {
    ivec4 u_light_config;   // x: n_map, y: n_cube, z: n_plain, w: total
    ivec4 u_shadow_config;  // x: filter (0 hard, 1 pcf, 2 poisson), y: radius (texels), z: Poisson taps,
                            // w: the most cascades of a light
    vec4 u_ambient;         // x: constant ambient factor (× albedo × AO)
    vec4 u_view_depth;      // view depth of p = dot(xyz, p) + w
};

layout(std430) readonly buffer LightBuffer {
    LightData u_lights[];
};

uniform sampler2DArrayShadow u_shadow_maps;
uniform samplerCubeArrayShadow u_shadow_cubes;

// KHR_lights_punctual's falloff: inverse square, windowed to reach 0 at `range` (the
// extension's recommended max(min(1 - (d / range)^4, 1), 0) / d²), as the Khronos renderer does.
float light_range_attenuation(float d, float range) {
    float inv_sq = 1.0 / max(d * d, 1e-8);
    if (range <= 0.0) return inv_sq;
    float r = d / range;
    return clamp(1.0 - (r * r) * (r * r), 0.0, 1.0) * inv_sq;
}

// Light arriving at `p` from light `l`: returns the irradiance factor (colour × intensity ×
// falloff × cone) and the unit vector towards the light in L.
vec3 light_incident(LightData l, vec3 p, out vec3 L) {
    int kind = int(l.direction_type.w);
    if (kind == LIGHT_DIRECTIONAL) {
        L = -l.direction_type.xyz;
        return l.radiance.rgb;
    }
    vec3 to_light = l.position_range.xyz - p;
    float d = length(to_light);
    L = d > 0.0 ? to_light / d : vec3(0.0, 1.0, 0.0);
    float att = light_range_attenuation(d, l.position_range.w);
    if (kind == LIGHT_SPOT) {
        // The extension's smooth cone: saturate(cos · scale + offset)².
        float a = clamp(dot(l.direction_type.xyz, -L) * l.cone.x + l.cone.y, 0.0, 1.0);
        att *= a * a;
    }
    return l.radiance.rgb * att;
}

#endif
