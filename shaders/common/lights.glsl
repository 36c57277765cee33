// Directional lights as PBRForward and DebugView see them: one std140 block (binding 3) that
// passes/light_block.h fills once per frame, and one shadow sampler per light (units 8..15).
#ifndef FACET_LIGHTS_GLSL
#define FACET_LIGHTS_GLSL

#define FACET_MAX_LIGHTS 8

struct LightData {
    vec4 direction;      // xyz: direction the light travels (world, normalized)
    vec4 radiance;       // rgb: colour × intensity (lux); a: 1 when shadow_maps[i] is valid
    mat4 shadow_matrix;  // world → shadow map space: uv in [0,1]², depth in [0,1]
    vec4 shadow_params;  // x: texel size (world), y: 1 / depth range (world), z: constant bias
                         // (texels), w: normal-offset bias (texels)
};

layout(std140, binding = 3) uniform LightBlock {
    ivec4 u_light_config;  // x: light count, y: shadow filter (0 hard, 1 pcf, 2 poisson),
                           // z: PCF / Poisson radius (texels), w: Poisson sample count
    vec4 u_ambient;        // x: constant ambient factor (× albedo × AO)
    LightData u_lights[FACET_MAX_LIGHTS];
};

layout(binding = 8) uniform sampler2DShadow u_shadow_maps[FACET_MAX_LIGHTS];

#endif
