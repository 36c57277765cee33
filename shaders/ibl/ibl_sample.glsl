// Sampling the IBL products (views the consumer passes bind, by these
// names, to passes/ibl_common.h's units):
// rotation of the environment about +Y, the prefiltered cube at a roughness (its mip levels,
// two of them mixed), and PBRForward's ambient term.
#ifndef FACET_IBL_SAMPLE_GLSL
#define FACET_IBL_SAMPLE_GLSL

uniform samplerCube u_ibl_irradiance;
uniform samplerCube u_ibl_prefiltered;  // roughness l/(levels-1) at mip l
uniform sampler2D u_ibl_brdf_lut;
uniform samplerCube u_ibl_environment;

uniform float u_ibl_intensity;
uniform vec2 u_ibl_rotation;  // cos, sin of the rotation about +Y
uniform float u_ibl_levels;   // prefiltered levels

// World direction → environment direction: the environment is turned by +angle about +Y, so a
// lookup turns the direction by −angle.
vec3 ibl_rotate(vec3 d) {
    float c = u_ibl_rotation.x, s = u_ibl_rotation.y;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

vec3 ibl_prefiltered(vec3 dir, float roughness) {
    float lod = clamp(roughness, 0.0, 1.0) * (u_ibl_levels - 1.0);
    float l0 = floor(lod);
    float l1 = min(l0 + 1.0, u_ibl_levels - 1.0);
    vec3 a = textureLod(u_ibl_prefiltered, dir, l0).rgb;
    vec3 b = textureLod(u_ibl_prefiltered, dir, l1).rgb;
    return mix(a, b, lod - l0);
}

// The split-sum table at (n·v, roughness): its texels sit on a grid that includes both ends.
vec2 ibl_brdf_lut(float ndotv, float roughness) {
    vec2 n = vec2(textureSize(u_ibl_brdf_lut, 0));
    vec2 uv = (vec2(ndotv, roughness) * (n - 1.0) + 0.5) / n;
    return textureLod(u_ibl_brdf_lut, uv, 0.0).rg;
}

#ifdef FACET_BRDF_GLSL
// The split-sum Fresnel of one layer, as the glTF Sample Renderer's getIBLGGXFresnel computes
// it: the single-scatter term F0·A + B with a roughness-dependent Fresnel (Fdez-Agüera 2019,
// F90 → max(1 − roughness, F0)), plus the multiple-scattering term Ems·FssEss·Favg/(1 − Favg·Ems)
// that gives back the energy a single GGX bounce loses (Ems = 1 − A − B). Without that term a
// fully rough white metal reflected A + B ≈ 0.5 of a uniform sky, where the reference (and
// energy conservation) gives 1: BoxVertexColors and SimpleSkin's default material were about
// twice too dark in the conformance harness's IBL mode.
vec3 ibl_ggx_fresnel(vec2 ab, float ndotv, float roughness, vec3 f0, float specular_weight) {
    vec3 fr = max(vec3(1.0 - roughness), f0) - f0;
    vec3 k_s = f0 + fr * pow(1.0 - ndotv, 5.0);
    vec3 fss_ess = specular_weight * (k_s * ab.x + ab.y);
    float ems = 1.0 - (ab.x + ab.y);
    vec3 f_avg = specular_weight * (f0 + (1.0 - f0) / 21.0);
    vec3 fms_ems = ems * fss_ess * f_avg / (1.0 - f_avg * ems);
    return fss_ess + fms_ems;
}

// Split-sum image-based lighting in the layered form of brdf.glsl, mix(dielectric, metal,
// metallic), with each layer's split-sum Fresnel F (ibl_ggx_fresnel) as the glTF Sample
// Renderer weights them:
//   dielectric = mix(c × E/π × AO, prefiltered(r, roughness) × spec AO, F(f0_dielectric))
//   metal      = prefiltered(r, roughness) × spec AO × F(baseColor)
// (specular occlusion from AO and n·v: Lagarde & de Rousiers 2014), × intensity. A uniform
// white sky thus gives 1 for a white dielectric and a white metal at any roughness.
// The split-sum pieces that ibl_ambient and the layered forms (common/layers.glsl) share: the
// irradiance at N, the prefiltered radiance along R × the specular occlusion, and both layers'
// Fresnel.
struct IblTerms {
    vec3 irradiance;
    vec3 specular;
    vec3 fresnel_dielectric;
    vec3 fresnel_metal;
    float metallic;
};

#ifdef FACET_ANISOTROPY
// KHR_materials_anisotropy's environment: the split sum looked up along the reflection of a normal
// bent, the more so the stronger and the smoother, towards the one that faces V in the plane ⊥ B
// (the bitangent of the stretch: the Khronos renderer passes anisotropicB to
// getIBLRadianceAnisotropy, as Filament and three.js do; with T the reflection smears across the
// direction, AnisotropyRotationTest's IBL row 20.7 dB).
vec3 ibl_anisotropic_normal(vec3 N, vec3 V, float roughness) {
    vec3 B = brdf_anisotropy_B;
    vec3 at = cross(B, V);
    vec3 an = cross(at, B);
    float bend = 1.0 - brdf_anisotropy * (1.0 - roughness);
    float bend4 = bend * bend * bend * bend;
    vec3 bent = mix(an, N, bend4);
    float l = length(bent);
    return l > 1e-6 ? bent / l : N;
}
#endif

IblTerms ibl_terms(BrdfInput m, vec3 N, vec3 V, float ao) {
    float ndotv = clamp(abs(dot(N, V)), BRDF_MIN_NDOTV, 1.0);
    float roughness = clamp(m.roughness, 0.0, 1.0);
    IblTerms t;
    t.metallic = clamp(m.metallic, 0.0, 1.0);
    vec3 R = reflect(-V, N);
#ifdef FACET_ANISOTROPY
    R = reflect(-V, ibl_anisotropic_normal(N, V, roughness));
#endif
    t.irradiance = textureLod(u_ibl_irradiance, ibl_rotate(N), 0.0).rgb;
    vec3 prefiltered = ibl_prefiltered(ibl_rotate(R), roughness);
    vec2 ab = ibl_brdf_lut(ndotv, roughness);
    t.fresnel_dielectric = ibl_ggx_fresnel(ab, ndotv, roughness, brdf_f0_dielectric, brdf_specular_weight);
    t.fresnel_metal = ibl_ggx_fresnel(ab, ndotv, roughness, m.base_color, 1.0);
    float spec_ao = clamp(pow(ndotv + ao, exp2(-16.0 * roughness - 1.0)) - 1.0 + ao, 0.0, 1.0);
    t.specular = prefiltered * spec_ao;
    return t;
}

// The dielectric layer with `diffuse` (the lit base colour) under its specular reflection.
vec3 ibl_dielectric(IblTerms t, vec3 diffuse) {
    return mix(diffuse, t.specular, t.fresnel_dielectric);
}

vec3 ibl_ambient(BrdfInput m, vec3 N, vec3 V, float ao) {
    IblTerms t = ibl_terms(m, N, V, ao);
    vec3 diffuse = t.irradiance * m.base_color * ao;
    vec3 dielectric = ibl_dielectric(t, diffuse);
    vec3 metal = t.specular * t.fresnel_metal;
#ifdef FACET_IRIDESCENCE
    // The film's F replaces the split sum's Fresnel (as the Khronos renderer does).
    dielectric = brdf_iridescent_dielectric(dielectric, diffuse, t.specular);
    metal = brdf_iridescent_metal(metal, t.specular);
#endif
    return u_ibl_intensity * mix(dielectric, metal, t.metallic);
}
#endif

#endif
