// Shadow-map lookups for directional lights: hard, PCF over a (2r+1)² grid of bilinear
// comparisons, and a per-pixel rotated Poisson disk. The receiver applies the biases that
// ShadowDepth recorded (constant along the light, normal offset scaled by the kernel's reach);
// ShadowDepth applies the slope-scaled part with glPolygonOffset when it renders the map.
#ifndef FACET_SHADOW_GLSL
#define FACET_SHADOW_GLSL

#include "lights.glsl"

const int SHADOW_FILTER_HARD = 0;
const int SHADOW_FILTER_PCF = 1;
const int SHADOW_FILTER_POISSON = 2;
const int SHADOW_MAX_PCF_RADIUS = 8;
const int SHADOW_MAX_POISSON = 64;

// 64 points in the unit disk by Mitchell's best-candidate algorithm (seeded, so renders are
// deterministic; minimum distance 0.19): every prefix is itself well spread, so `poisson_samples`
// may take any count. The per-pixel rotation turns banding into fine noise.
const vec2 SHADOW_POISSON_DISK[64] = vec2[](
    vec2(-0.352334, -0.698302), vec2(0.638560, 0.727969), vec2(-0.858554, 0.481778),
    vec2(0.840153, -0.485968), vec2(-0.159856, 0.165249), vec2(-0.179303, 0.895945),
    vec2(-0.875966, -0.224226), vec2(0.960433, 0.127307), vec2(0.313064, -0.899889),
    vec2(0.379040, -0.110144), vec2(0.279587, 0.382416), vec2(-0.034067, -0.325222),
    vec2(-0.587880, 0.109687), vec2(0.273145, 0.936901), vec2(-0.466959, 0.582241),
    vec2(-0.484865, -0.289484), vec2(0.434995, -0.512517), vec2(-0.777418, -0.600075),
    vec2(-0.085348, -0.973455), vec2(0.642232, 0.327278), vec2(-0.954220, 0.134431),
    vec2(-0.098991, 0.539706), vec2(0.748786, -0.135994), vec2(0.655151, -0.749978),
    vec2(0.092072, -0.638644), vec2(0.125004, 0.084324), vec2(0.178207, 0.664152),
    vec2(-0.508464, 0.859924), vec2(0.825994, 0.536841), vec2(-0.229100, -0.108145),
    vec2(-0.424316, 0.314452), vec2(0.517652, 0.098958), vec2(0.236726, -0.335454),
    vec2(-0.701294, 0.689335), vec2(-0.599479, -0.790736), vec2(-0.143525, -0.553191),
    vec2(0.422321, 0.586510), vec2(-0.531887, -0.531355), vec2(0.039550, 0.329757),
    vec2(0.958118, -0.267641), vec2(0.594514, -0.321221), vec2(-0.640134, -0.120953),
    vec2(-0.638984, 0.439761), vec2(0.043937, 0.990131), vec2(-0.254270, -0.345056),
    vec2(-0.708091, -0.372320), vec2(-0.305529, -0.921046), vec2(0.909021, 0.336831),
    vec2(0.096909, -0.144443), vec2(-0.363582, 0.080652), vec2(-0.779744, 0.268111),
    vec2(-0.280779, 0.704454), vec2(0.085995, -0.851493), vec2(0.734282, 0.097276),
    vec2(-0.155179, -0.778454), vec2(0.436073, -0.719344), vec2(-0.009838, 0.763432),
    vec2(-0.216329, 0.368486), vec2(0.316261, 0.174318), vec2(0.463202, 0.838619),
    vec2(-0.803211, -0.006506), vec2(0.643788, -0.520833), vec2(0.957879, -0.068344),
    vec2(-0.893030, -0.446193));

// One comparison at the centre of the texel holding uvz.xy (no bilinear blend).
float shadow_hard(sampler2DShadow map, vec3 uvz) {
    vec2 size = vec2(textureSize(map, 0));
    vec2 uv = (floor(uvz.xy * size) + 0.5) / size;
    return texture(map, vec3(uv, uvz.z));
}

// Average of (2r+1)² bilinear comparisons one texel apart; r = 0 is a single bilinear tap.
float shadow_pcf(sampler2DShadow map, vec3 uvz, int radius) {
    vec2 texel = 1.0 / vec2(textureSize(map, 0));
    int r = clamp(radius, 0, SHADOW_MAX_PCF_RADIUS);
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(map, vec3(uvz.xy + vec2(x, y) * texel, uvz.z));
    float n = float(2 * r + 1);
    return sum / (n * n);
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel value in [0, 1).
float shadow_ign(vec2 pixel) {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

float shadow_poisson(sampler2DShadow map, vec3 uvz, float radius_texels, int samples, vec2 pixel) {
    vec2 texel = 1.0 / vec2(textureSize(map, 0));
    int n = clamp(samples, 1, SHADOW_MAX_POISSON);
    float angle = 6.28318530718 * shadow_ign(pixel);
    float c = cos(angle), s = sin(angle);
    mat2 rot = mat2(c, s, -s, c);
    float sum = 0.0;
    for (int i = 0; i < n; ++i) {
        vec2 offset = rot * SHADOW_POISSON_DISK[i] * radius_texels;
        sum += texture(map, vec3(uvz.xy + offset * texel, uvz.z));
    }
    return sum / float(n);
}

// The filter and its kernel: compile-time constants in a variant that defines
// FACET_SHADOW_FILTER (and FACET_SHADOW_RADIUS, FACET_SHADOW_SAMPLES), else the block's config.
// llvmpipe runs every arm of a branch under a mask, whether or not the condition is uniform, so
// selecting the filter by uniform makes each pixel pay for hard + PCF + Poisson.
#ifdef FACET_SHADOW_FILTER
int shadow_filter_kind() { return FACET_SHADOW_FILTER; }
int shadow_radius() { return FACET_SHADOW_RADIUS; }
int shadow_samples() { return FACET_SHADOW_SAMPLES; }
#else
int shadow_filter_kind() { return u_light_config.y; }
int shadow_radius() { return u_light_config.z; }
int shadow_samples() { return u_light_config.w; }
#endif

// How far (texels) the current filter reaches from the lookup point.
float shadow_kernel_reach() {
    int filt = shadow_filter_kind();
    if (filt == SHADOW_FILTER_PCF)
        return float(clamp(shadow_radius(), 0, SHADOW_MAX_PCF_RADIUS)) + 1.0;
    if (filt == SHADOW_FILTER_POISSON) return max(float(shadow_radius()), 1.0) + 1.0;
    return 1.0;
}

float shadow_filter(sampler2DShadow map, vec3 uvz, vec2 pixel) {
    int filt = shadow_filter_kind();
    if (filt == SHADOW_FILTER_PCF) return shadow_pcf(map, uvz, shadow_radius());
    if (filt == SHADOW_FILTER_POISSON)
        return shadow_poisson(map, uvz, max(float(shadow_radius()), 1.0), shadow_samples(), pixel);
    return shadow_hard(map, uvz);
}

// Where light i's map is read (uv, biased receiver depth); false when the light has no map or
// the point lies outside it (lit).
bool shadow_coords(int i, vec3 world_pos, vec3 geom_normal, out vec3 uvz) {
    uvz = vec3(0.0);
    LightData light = u_lights[i];
    if (light.radiance.a < 0.5) return false;
    vec3 L = -light.direction.xyz;
    float cos_theta = clamp(dot(geom_normal, L), -1.0, 1.0);
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    float texel_world = light.shadow_params.x;
    float reach = shadow_kernel_reach();
    // Normal offset: moving off the surface by s gives a depth margin s / cosθ, which must cover
    // the surface's depth change across the kernel (reach · texel · tanθ): s = reach · texel · sinθ.
    vec3 p = world_pos + geom_normal * (light.shadow_params.w * texel_world * sin_theta * reach);
    vec4 s = light.shadow_matrix * vec4(p, 1.0);
    uvz = s.xyz / s.w;
    if (any(lessThan(uvz, vec3(0.0))) || any(greaterThan(uvz, vec3(1.0)))) return false;
    uvz.z -= light.shadow_params.z * texel_world * light.shadow_params.y;
    return true;
}

// Visibility of light i read from `map`, which must be u_shadow_maps[i] with i a constant (a
// variant's unrolled light code): no switch over the samplers.
float shadow_visibility_map(int i, sampler2DShadow map, vec3 world_pos, vec3 geom_normal,
                            vec2 pixel) {
    vec3 uvz;
    if (!shadow_coords(i, world_pos, geom_normal, uvz)) return 1.0;
    return shadow_filter(map, uvz, pixel);
}

// Visibility of light i (1 lit, 0 shadowed) at a world position with its geometric normal.
// `pixel` is gl_FragCoord.xy (for the Poisson rotation). For a dynamic i: prefer
// shadow_visibility_map with a constant index where the light loop can be unrolled.
float shadow_visibility(int i, vec3 world_pos, vec3 geom_normal, vec2 pixel) {
    vec3 uvz;
    if (!shadow_coords(i, world_pos, geom_normal, uvz)) return 1.0;
    // Constant indices only: with a dynamically indexed sampler array in the same shader as a
    // cube-map lookup (PBRForward's IBL variant), Mesa's llvmpipe (LLVM 15) crashes in
    // EarlyCSE when it compiles the draw. On llvmpipe every case runs for every pixel.
    switch (i) {
    case 0: return shadow_filter(u_shadow_maps[0], uvz, pixel);
    case 1: return shadow_filter(u_shadow_maps[1], uvz, pixel);
    case 2: return shadow_filter(u_shadow_maps[2], uvz, pixel);
    case 3: return shadow_filter(u_shadow_maps[3], uvz, pixel);
    case 4: return shadow_filter(u_shadow_maps[4], uvz, pixel);
    case 5: return shadow_filter(u_shadow_maps[5], uvz, pixel);
    case 6: return shadow_filter(u_shadow_maps[6], uvz, pixel);
    default: return shadow_filter(u_shadow_maps[7], uvz, pixel);
    }
}

// A variant's per-light visibility (FACET_SHADOW_MASK: bit i set when light i has a map this
// frame): a constant condition, so a light without a map compiles to 1.0.
#ifdef FACET_SHADOW_MASK
#define SHADOW_VISIBILITY_CONST(I, world_pos, geom_normal, pixel)                          \
    (((FACET_SHADOW_MASK >> (I)) & 1) != 0                                                 \
         ? shadow_visibility_map(I, u_shadow_maps[I], world_pos, geom_normal, pixel)      \
         : 1.0)
#endif

#endif
