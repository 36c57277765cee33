// Shadow-map lookups for every light kind: directional (orthographic) and spot (perspective)
// maps are layers of one 2D array (u_shadow_maps), point lights' cube maps are cubes of one cube
// array (u_shadow_cubes), so the sampler count never follows the light count. Filters: hard,
// PCF over a (2r+1)² grid of bilinear comparisons, and a per-pixel rotated Poisson disk. The
// receiver applies the biases that ShadowDepth recorded (constant along the light, normal offset
// scaled by the kernel's reach, both in texels of the map where the receiver is); ShadowDepth
// applies the slope-scaled part with glPolygonOffset when it renders the map.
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

// Interleaved gradient noise (Jimenez 2014): a per-pixel value in [0, 1).
float shadow_ign(vec2 pixel) {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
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
int shadow_filter_kind() { return u_shadow_config.x; }
int shadow_radius() { return u_shadow_config.y; }
int shadow_samples() { return u_shadow_config.z; }
#endif

// How far (texels) the current filter reaches from the lookup point.
float shadow_kernel_reach() {
    int filt = shadow_filter_kind();
    if (filt == SHADOW_FILTER_PCF)
        return float(clamp(shadow_radius(), 0, SHADOW_MAX_PCF_RADIUS)) + 1.0;
    if (filt == SHADOW_FILTER_POISSON) return max(float(shadow_radius()), 1.0) + 1.0;
    return 1.0;
}

// --- 2D maps (layer `layer` of u_shadow_maps) ---

float shadow_hard_2d(vec2 uv, float layer, float z) {
    vec2 size = vec2(textureSize(u_shadow_maps, 0).xy);
    return texture(u_shadow_maps, vec4((floor(uv * size) + 0.5) / size, layer, z));
}

float shadow_pcf_2d(vec2 uv, float layer, float z, int radius) {
    vec2 texel = 1.0 / vec2(textureSize(u_shadow_maps, 0).xy);
    int r = clamp(radius, 0, SHADOW_MAX_PCF_RADIUS);
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            sum += texture(u_shadow_maps, vec4(uv + vec2(x, y) * texel, layer, z));
    float n = float(2 * r + 1);
    return sum / (n * n);
}

mat2 shadow_poisson_rotation(vec2 pixel) {
    float angle = 6.28318530718 * shadow_ign(pixel);
    float c = cos(angle), s = sin(angle);
    return mat2(c, s, -s, c);
}

float shadow_poisson_2d(vec2 uv, float layer, float z, float radius_texels, int samples, vec2 pixel) {
    vec2 texel = 1.0 / vec2(textureSize(u_shadow_maps, 0).xy);
    int n = clamp(samples, 1, SHADOW_MAX_POISSON);
    mat2 rot = shadow_poisson_rotation(pixel);
    float sum = 0.0;
    for (int i = 0; i < n; ++i) {
        vec2 offset = rot * SHADOW_POISSON_DISK[i] * radius_texels;
        sum += texture(u_shadow_maps, vec4(uv + offset * texel, layer, z));
    }
    return sum / float(n);
}

float shadow_filter_2d(vec2 uv, float layer, float z, vec2 pixel) {
    int filt = shadow_filter_kind();
    if (filt == SHADOW_FILTER_PCF) return shadow_pcf_2d(uv, layer, z, shadow_radius());
    if (filt == SHADOW_FILTER_POISSON)
        return shadow_poisson_2d(uv, layer, z, max(float(shadow_radius()), 1.0), shadow_samples(), pixel);
    return shadow_hard_2d(uv, layer, z);
}

// The normal offset: moving off the surface by s gives a depth margin s / cosθ, which must
// cover the surface's depth change across the kernel (reach · texel · tanθ):
// s = bias · reach · texel · sinθ.
vec3 shadow_offset_position(vec3 p, vec3 geom_normal, vec3 L, float texel, float bias_texels) {
    float cos_theta = clamp(dot(geom_normal, L), -1.0, 1.0);
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    return p + geom_normal * (bias_texels * texel * sin_theta * shadow_kernel_reach());
}

// Visibility (1 lit, 0 shadowed) of a directional or spot light `l` that has a 2D map, at world
// position p with geometric normal N; L points to the light. Outside the map: lit.
float shadow_map_visibility(LightData l, vec3 p, vec3 geom_normal, vec3 L, vec2 pixel) {
    bool perspective = int(l.direction_type.w) == LIGHT_SPOT;
    vec3 axis = l.direction_type.xyz;
    // A spot map's texels grow with the distance along its axis.
    float texel = l.shadow_params.x *
                  (perspective ? max(dot(p - l.position_range.xyz, axis), 0.0) : 1.0);
    vec3 q = shadow_offset_position(p, geom_normal, L, texel, l.shadow_params.w);
    vec4 s = l.shadow_matrix * vec4(q, 1.0);
    if (s.w <= 0.0) return 1.0;
    vec2 uv = s.xy / s.w;
    // Spot maps store linear depth along the axis from the near plane (ShadowDepth writes it).
    float z = perspective ? (dot(q - l.position_range.xyz, axis) - l.cone.w) * l.shadow_params.y
                          : s.z / s.w;
    if (any(lessThan(vec3(uv, z), vec3(0.0))) || any(greaterThan(vec3(uv, z), vec3(1.0)))) return 1.0;
    z -= l.shadow_params.z * texel * l.shadow_params.y;
    return shadow_filter_2d(uv, l.cone.z, z, pixel);
}

// Cascaded directional maps: the record (index into u_lights) whose map holds p for light
// record i, picked by p's view depth: cascade k covers (cascade_far[k-1], cascade_far[k]], each
// map fitted to its slice's bounding sphere, so consecutive slices meet with no gap. The choice
// is an index, not a branch: every cascade is a layer of u_shadow_maps, read by one lookup.
// FACET_SHADOW_CASCADES (a variant define, the most cascades of a light this frame) bounds the
// loop; without it a light has its one map and the lookup is exactly what it always was.
#if defined(FACET_SHADOW_CASCADES) && FACET_SHADOW_CASCADES > 1
int shadow_cascade(int i, vec3 p) {
    vec4 c = u_lights[i].cascade;
    vec4 far = u_lights[i].cascade_far;
    float depth = dot(u_view_depth.xyz, p) + u_view_depth.w;
    int k = 0;
    for (int j = 0; j < FACET_SHADOW_CASCADES - 1; ++j)
        k += (float(j + 1) < c.x && depth > far[j]) ? 1 : 0;
    return k == 0 ? i : int(c.y) + k - 1;
}
#define SHADOW_MAP_RECORD(i, p) u_lights[shadow_cascade(i, p)]
#else
#define SHADOW_MAP_RECORD(i, p) u_lights[i]
#endif

// --- cube maps (cube `layer` of u_shadow_cubes; depth = distance to the light / far) ---

float shadow_cube_tap(vec3 dir, float layer, float z) {
    return texture(u_shadow_cubes, vec4(dir, layer), z);
}

// Visibility of point light `l` (which has a cube map) at p. The kernel is laid out in the
// plane perpendicular to the lookup direction, in texels at the receiver's distance, and cube
// lookups filter across face edges (GL_TEXTURE_CUBE_MAP_SEAMLESS): no seams.
float shadow_cube_visibility(LightData l, vec3 p, vec3 geom_normal, vec3 L, vec2 pixel) {
    float texel = l.shadow_params.x * length(p - l.position_range.xyz);
    vec3 q = shadow_offset_position(p, geom_normal, L, texel, l.shadow_params.w);
    vec3 v = q - l.position_range.xyz;
    float z = length(v) * l.shadow_params.y;
    if (z >= 1.0) return 1.0;
    z -= l.shadow_params.z * texel * l.shadow_params.y;
    float layer = l.cone.z;
    vec3 n = normalize(v);
    vec3 t = normalize(cross(abs(n.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), n));
    vec3 b = cross(n, t);
    // Offsets are texels at the receiver: one texel there is `texel` world units.
    int filt = shadow_filter_kind();
    if (filt == SHADOW_FILTER_PCF) {
        int r = clamp(shadow_radius(), 0, SHADOW_MAX_PCF_RADIUS);
        float sum = 0.0;
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x)
                sum += shadow_cube_tap(v + (t * float(x) + b * float(y)) * texel, layer, z);
        float count = float(2 * r + 1);
        return sum / (count * count);
    }
    if (filt == SHADOW_FILTER_POISSON) {
        int count = clamp(shadow_samples(), 1, SHADOW_MAX_POISSON);
        float radius = max(float(shadow_radius()), 1.0);
        mat2 rot = shadow_poisson_rotation(pixel);
        float sum = 0.0;
        for (int i = 0; i < count; ++i) {
            vec2 o = rot * SHADOW_POISSON_DISK[i] * radius;
            sum += shadow_cube_tap(v + (t * o.x + b * o.y) * texel, layer, z);
        }
        return sum / float(count);
    }
    return shadow_cube_tap(v, layer, z);
}

#endif
