// KHR_materials_sheen: the Charlie distribution (Estevez & Kulla 2017) with the visibility term
// the Khronos Sample Renderer uses (Estevez & Kulla's fitted Λ), and the albedo scaling of the base
// by 1 − max(sheenColor) × E(μ, roughness), E the sheen's directional albedo from the table
// PBRForward bakes once (passes/sheen_lut.h, the CPU twin of these formulas). Included by
// common/layers.glsl.
#ifndef FACET_SHEEN_GLSL
#define FACET_SHEEN_GLSL

uniform sampler2D u_sheen_lut;  // r: E(n·v, sheen roughness)

float sheen_D_charlie(float roughness, float NdotH) {
    float alpha = max(roughness, 1e-6);
    alpha *= alpha;
    float inv_r = 1.0 / alpha;
    float sin2h = max(1.0 - NdotH * NdotH, 0.0);
    return (2.0 + inv_r) * pow(sin2h, inv_r * 0.5) / (2.0 * BRDF_PI);
}

float sheen_lambda_fit(float x, float alpha) {
    float t = (1.0 - alpha) * (1.0 - alpha);
    float a = mix(21.5473, 25.3245, t);
    float b = mix(3.82987, 3.32435, t);
    float c = mix(0.19823, 0.16801, t);
    float d = mix(-1.97760, -1.27393, t);
    float e = mix(-4.32054, -4.85967, t);
    return a / (1.0 + b * pow(x, c)) + d * x + e;
}

float sheen_lambda(float cos_theta, float alpha) {
    return abs(cos_theta) < 0.5 ? exp(sheen_lambda_fit(cos_theta, alpha))
                                : exp(2.0 * sheen_lambda_fit(0.5, alpha) - sheen_lambda_fit(1.0 - cos_theta, alpha));
}

float sheen_V(float NdotL, float NdotV, float roughness) {
    float alpha = max(roughness, 1e-6);
    alpha *= alpha;
    float denom = (1.0 + sheen_lambda(NdotV, alpha) + sheen_lambda(NdotL, alpha)) * (4.0 * NdotV * NdotL);
    return denom > 0.0 ? clamp(1.0 / denom, 0.0, 1.0) : 1.0;
}

// The table's texels sit on a grid that includes both ends (as the BRDF LUT's).
float sheen_E(float ndotv, float roughness) {
    vec2 n = vec2(textureSize(u_sheen_lut, 0));
    vec2 uv = (clamp(vec2(ndotv, roughness), 0.0, 1.0) * (n - 1.0) + 0.5) / n;
    return textureLod(u_sheen_lut, uv, 0.0).r;
}

float sheen_max3(vec3 c) { return max(c.r, max(c.g, c.b)); }

vec3 sheen_apply_light(vec3 base, Layers ly, vec3 N, vec3 V, vec3 L) {
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    if (NdotL <= 0.0) return base;  // base is 0 there too
    float NdotV = max(abs(dot(N, V)), BRDF_MIN_NDOTV);
    float NdotH = clamp(dot(N, brdf_half_vector(N, V, L)), 0.0, 1.0);
    float r = ly.sheen_roughness;
    vec3 sheen = ly.sheen_color * (sheen_D_charlie(r, NdotH) * sheen_V(NdotL, NdotV, r) * NdotL);
    float m = sheen_max3(ly.sheen_color);
    float scaling = min(1.0 - m * sheen_E(NdotV, r), 1.0 - m * sheen_E(NdotL, r));
    return sheen + base * scaling;
}

#if defined(FACET_IBL) && defined(FACET_IBL_SAMPLE_GLSL)
#ifdef FACET_SHEEN_CUBE
// SheenPrefilter's Charlie-filtered environment (PBRForward's `sheen_prefiltered` input): level l
// at sheen roughness l / (levels − 1), two levels mixed as ibl_prefiltered does (bound by
// name to forward_layers.h's unit).
uniform samplerCube u_sheen_prefiltered;  // sheen roughness at mip l
uniform float u_sheen_levels;

vec3 sheen_prefiltered(vec3 dir, float roughness) {
    float lod = clamp(roughness, 0.0, 1.0) * (u_sheen_levels - 1.0);
    float l0 = floor(lod);
    float l1 = min(l0 + 1.0, u_sheen_levels - 1.0);
    vec3 a = textureLod(u_sheen_prefiltered, dir, l0).rgb;
    vec3 b = textureLod(u_sheen_prefiltered, dir, l1).rgb;
    return mix(a, b, lod - l0);
}
#endif

// The environment, split-sum style: the radiance along the reflection filtered by the Charlie
// lobe at the sheen roughness (SheenPrefilter's cube, as the Khronos renderer reads its Charlie
// cube) × E, the sheen's directional albedo (the same table as the albedo scaling, so a uniform
// environment gives exactly sheenColor × E: the furnace stays ≤ 1). Without the cube (a pipeline
// without SheenPrefilter) the GGX-prefiltered cube at the sheen roughness stands in for it.
vec3 sheen_apply_ibl(vec3 base, Layers ly, vec3 N, vec3 V, float ao) {
    float NdotV = clamp(abs(dot(N, V)), BRDF_MIN_NDOTV, 1.0);
    float r = ly.sheen_roughness;
    float E = sheen_E(NdotV, r);
#ifdef FACET_SHEEN_CUBE
    vec3 light = u_ibl_intensity * sheen_prefiltered(ibl_rotate(reflect(-V, N)), r);
#else
    vec3 light = u_ibl_intensity * ibl_prefiltered(ibl_rotate(reflect(-V, N)), r);
#endif
    return light * ly.sheen_color * (E * ao) + base * (1.0 - sheen_max3(ly.sheen_color) * E);
}
#endif

#endif
