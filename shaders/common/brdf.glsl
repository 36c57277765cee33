// The glTF 2.0 metallic-roughness BRDF (specification, Appendix B), for one directional light.
// tests/support/brdf_reference.h is the same code in C++ (the tests compare the two); change both.
//
// The specification's layered form, not the single lerped F0 (they differ where 0 < metallic < 1:
// the diffuse is weighted by the dielectric's Fresnel, not by one mixed from the metal's):
//   α = roughness²,  F(F0) = F0 + (1 − F0)(1 − V·H)^5     (Schlick)
//   D = α² / (π ((N·H)²(α² − 1) + 1)²)                   (GGX / Trowbridge-Reitz)
//   V = 0.5 / (N·L √((N·V)²(1 − α²) + α²) + N·V √((N·L)²(1 − α²) + α²))
//                                                       (Smith height-correlated, = G / 4 N·L N·V)
//   dielectric = (1 − F(f0_dielectric)) baseColor / π + F(f0_dielectric) D V    (fresnel_mix)
//   metal      = F(baseColor) D V                                               (conductor_fresnel)
//   f = mix(dielectric, metal, metallic)
// f0_dielectric is 0.04 (IOR 1.5), or a specular-glossiness material's specular colour.
// Guards keep every term finite: roughness is clamped to BRDF_MIN_ROUGHNESS (a perfect mirror is
// a delta the rasterizer cannot sample), N·V uses |N·V| (as the specification writes it) floored at
// BRDF_MIN_NDOTV, and a degenerate half vector (L = −V) falls back to N.
#ifndef FACET_BRDF_GLSL
#define FACET_BRDF_GLSL

const float BRDF_PI = 3.14159265358979323846;
// Smallest perceptual roughness used: the smallest for which fp32 GGX stays well-conditioned
// (α² = 3.9e-7, several ulps of 1, so α² − 1 ≠ −1 and D's peak 1 / (π α²) ≈ 8e5 is finite; the
// output is clamped below the half-float maximum, forward.frag's MAX_RADIANCE). A near-mirror lit
// by a directional light then shows (as the glTF formulas and the Khronos renderer, which clamps
// nothing, do) a highlight too small to hit a pixel, not a visible roughness-0.045 spot (the
// earlier floor, Filament's): MetalRoughSpheresNoTextures 37.9 → 39.0 dB, NormalTangentTest
// 38.0 → 40.8, DamagedHelmet's visor 38.1 → 39.3 against the Khronos renderer.
const float BRDF_MIN_ROUGHNESS = 0.025;
const float BRDF_MIN_NDOTV = 1e-4;

float brdf_D_GGX(float NdotH, float alpha) {
    float a2 = alpha * alpha;
    float f = (NdotH * NdotH) * (a2 - 1.0) + 1.0;  // ≥ a2 > 0 for NdotH in [0, 1]
    return a2 / (BRDF_PI * f * f);
}

float brdf_V_SmithGGXCorrelated(float NdotL, float NdotV, float alpha) {
    float a2 = alpha * alpha;
    float ggxv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
    float ggxl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
    float ggx = ggxv + ggxl;
    return ggx > 0.0 ? 0.5 / ggx : 0.0;
}

vec3 brdf_F_Schlick(vec3 f0, float VdotH) {
    float x = clamp(1.0 - VdotH, 0.0, 1.0);
    float x2 = x * x;
    return f0 + (vec3(1.0) - f0) * (x2 * x2 * x);
}

struct BrdfInput {
    vec3 base_color;  // linear
    float metallic;
    float roughness;  // perceptual (glTF `roughnessFactor` × texture G)
};

// The dielectric layer's normal-incidence reflectance for the fragment being shaded. Shader
// state, not a BrdfInput field, so that BrdfInput(base, metallic, roughness) keeps its
// constructor for every caller; a shader whose materials may be specular-glossiness sets it
// from the Surface (f0_dielectric) before evaluating (forward.frag does).
vec3 brdf_f0_dielectric = vec3(0.04);
// KHR_materials_specular's weight of the dielectric's Fresnel (its F0 and F90); 1 otherwise, which
// leaves every product exact (common/layers.glsl sets it for the variants with that lobe).
float brdf_specular_weight = 1.0;

#ifdef FACET_IRIDESCENCE
// KHR_materials_iridescence's film, set per fragment by common/iridescence.glsl: its weight and
// its Fresnel over the dielectric and over the metal (at n·v). The lobes mix it in with these.
float brdf_iridescence = 0.0;
vec3 brdf_iridescence_F_dielectric = vec3(0.0);
vec3 brdf_iridescence_F_metal = vec3(0.0);

// The dielectric with the film's F (its largest channel takes the diffuse's share).
vec3 brdf_iridescent_dielectric(vec3 dielectric, vec3 diffuse, vec3 specular) {
    vec3 F = brdf_iridescence_F_dielectric;
    return mix(dielectric, (1.0 - max(F.r, max(F.g, F.b))) * diffuse + F * specular, brdf_iridescence);
}
vec3 brdf_iridescent_metal(vec3 metal, vec3 specular) {
    return mix(metal, brdf_iridescence_F_metal * specular, brdf_iridescence);
}
#endif

#ifdef FACET_ANISOTROPY
// KHR_materials_anisotropy, set per fragment by common/anisotropy.glsl: the strength and the
// world-space frame of the stretch (T along the direction, B = N × T, both ⊥ the shaded normal).
float brdf_anisotropy = 0.0;
vec3 brdf_anisotropy_T = vec3(1.0, 0.0, 0.0);
vec3 brdf_anisotropy_B = vec3(0.0, 1.0, 0.0);

// D × V of anisotropic GGX (Burley 2012; Heitz 2014's height-correlated Smith), with the
// extension's roughnesses: α_t = mix(α, 1, strength²) along T, α_b = α across, as the Khronos
// renderer's BRDF_specularGGXAnisotropy. strength 0 gives the isotropic D × V.
float brdf_spec_anisotropic(float alpha, vec3 N, vec3 V, vec3 L, vec3 H, float NdotL, float NdotV, float NdotH) {
    vec3 T = brdf_anisotropy_T, B = brdf_anisotropy_B;
    float at = mix(alpha, 1.0, brdf_anisotropy * brdf_anisotropy);
    float ab = alpha;
    float a2 = at * ab;
    vec3 f = vec3(ab * dot(T, H), at * dot(B, H), a2 * NdotH);
    float w2 = a2 / max(dot(f, f), 1e-30);
    float D = a2 * w2 * w2 / BRDF_PI;
    float ggxv = NdotL * length(vec3(at * dot(T, V), ab * dot(B, V), NdotV));
    float ggxl = NdotV * length(vec3(at * dot(T, L), ab * dot(B, L), NdotL));
    float ggx = ggxv + ggxl;
    float Vis = ggx > 0.0 ? 0.5 / ggx : 0.0;
    return D * Vis;
}
#endif

float brdf_alpha(float roughness) {
    float r = clamp(roughness, BRDF_MIN_ROUGHNESS, 1.0);
    return r * r;
}

// The half vector, or N when L and V are opposite (then N·L > 0 means N·V < 0: grazing anyway).
vec3 brdf_half_vector(vec3 N, vec3 V, vec3 L) {
    vec3 h = V + L;
    float len2 = dot(h, h);
    return len2 > 1e-12 ? h * inversesqrt(len2) : N;
}

// f(V, L) · (N·L): what one unit of irradiance-normal light from L reflects towards V.
// N, V, L normalized; L points towards the light.
vec3 brdf_eval_cos(BrdfInput m, vec3 N, vec3 V, vec3 L) {
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    if (NdotL <= 0.0) return vec3(0.0);
    float NdotV = max(abs(dot(N, V)), BRDF_MIN_NDOTV);
    vec3 H = brdf_half_vector(N, V, L);
    float NdotH = clamp(dot(N, H), 0.0, 1.0);
    float VdotH = clamp(dot(V, H), 0.0, 1.0);

    float alpha = brdf_alpha(m.roughness);
    float metallic = clamp(m.metallic, 0.0, 1.0);
    float spec = brdf_D_GGX(NdotH, alpha) * brdf_V_SmithGGXCorrelated(NdotL, NdotV, alpha);
#ifdef FACET_ANISOTROPY
    spec = brdf_spec_anisotropic(alpha, N, V, L, H, NdotL, NdotV, NdotH);
#endif

    vec3 F_dielectric = brdf_specular_weight * brdf_F_Schlick(brdf_f0_dielectric, VdotH);
    vec3 F_metal = brdf_F_Schlick(m.base_color, VdotH);
    vec3 dielectric = (vec3(1.0) - F_dielectric) * m.base_color * (1.0 / BRDF_PI) + F_dielectric * spec;
    vec3 metal = F_metal * spec;
#ifdef FACET_IRIDESCENCE
    // (Apart from the expressions above, so that a program without the film computes exactly
    // what it did.)
    dielectric = brdf_iridescent_dielectric(dielectric, m.base_color * (1.0 / BRDF_PI), vec3(spec));
    metal = brdf_iridescent_metal(metal, vec3(spec));
#endif
    return mix(dielectric, metal, metallic) * NdotL;
}

#endif
