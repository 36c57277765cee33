// Sampling the IBL products (views bound by the consumer passes at fixed units 16..19):
// rotation of the environment about +Y, the prefiltered cube array at a roughness (two levels
// mixed), and PBRForward's ambient term.
#ifndef FACET_IBL_SAMPLE_GLSL
#define FACET_IBL_SAMPLE_GLSL

layout(binding = 16) uniform samplerCube u_ibl_irradiance;
layout(binding = 17) uniform samplerCubeArray u_ibl_prefiltered;
layout(binding = 18) uniform sampler2D u_ibl_brdf_lut;
layout(binding = 19) uniform samplerCube u_ibl_environment;

layout(location = 20) uniform float u_ibl_intensity;
layout(location = 21) uniform vec2 u_ibl_rotation;  // cos, sin of the rotation about +Y
layout(location = 22) uniform float u_ibl_levels;   // prefiltered levels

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
    vec3 a = textureLod(u_ibl_prefiltered, vec4(dir, l0), 0.0).rgb;
    vec3 b = textureLod(u_ibl_prefiltered, vec4(dir, l1), 0.0).rgb;
    return mix(a, b, lod - l0);
}

// The split-sum table at (n·v, roughness): its texels sit on a grid that includes both ends.
vec2 ibl_brdf_lut(float ndotv, float roughness) {
    vec2 n = vec2(textureSize(u_ibl_brdf_lut, 0));
    vec2 uv = (vec2(ndotv, roughness) * (n - 1.0) + 0.5) / n;
    return textureLod(u_ibl_brdf_lut, uv, 0.0).rg;
}

#ifdef FACET_BRDF_GLSL
// Split-sum image-based lighting in the layered form of brdf.glsl, mix(dielectric, metal,
// metallic), with the split-sum factor (F0·A + B) as each layer's Fresnel:
//   dielectric = c × E/π × AO + prefiltered(r, roughness) × (f0_dielectric·A + B) × spec AO
//   metal      =                prefiltered(r, roughness) × (baseColor·A + B) × spec AO
// (specular occlusion from AO and n·v: Lagarde & de Rousiers 2014), × intensity. The diffuse
// is not weighted by 1 − Fresnel here (as before the layered form: for metallic 0 and 1 the
// result is unchanged; for f0_dielectric = 0.04 it equals the lerped-F0 form at any metallic,
// the split-sum term being linear in F0).
// The split-sum pieces that ibl_ambient and the layered forms (common/layers.glsl) share: the
// irradiance at N, the prefiltered radiance along R × the specular occlusion, and the BRDF
// table's scale and bias (ab).
struct IblTerms {
    vec3 irradiance;
    vec3 specular;
    vec2 ab;
    float metallic;
};

IblTerms ibl_terms(BrdfInput m, vec3 N, vec3 V, float ao) {
    float ndotv = clamp(abs(dot(N, V)), BRDF_MIN_NDOTV, 1.0);
    float roughness = clamp(m.roughness, 0.0, 1.0);
    IblTerms t;
    t.metallic = clamp(m.metallic, 0.0, 1.0);
    vec3 R = reflect(-V, N);
    t.irradiance = textureLod(u_ibl_irradiance, ibl_rotate(N), 0.0).rgb;
    vec3 prefiltered = ibl_prefiltered(ibl_rotate(R), roughness);
    t.ab = ibl_brdf_lut(ndotv, roughness);
    float spec_ao = clamp(pow(ndotv + ao, exp2(-16.0 * roughness - 1.0)) - 1.0 + ao, 0.0, 1.0);
    t.specular = prefiltered * spec_ao;
    return t;
}

vec3 ibl_ambient(BrdfInput m, vec3 N, vec3 V, float ao) {
    IblTerms t = ibl_terms(m, N, V, ao);
    vec3 irradiance = t.irradiance, specular = t.specular;
    vec2 ab = t.ab;
    float metallic = t.metallic;
    vec3 dielectric = irradiance * m.base_color * ao +
                      specular * (brdf_specular_weight * (brdf_f0_dielectric * ab.x + ab.y));
    vec3 metal = specular * (m.base_color * ab.x + ab.y);
#ifdef FACET_IRIDESCENCE
    // The film's F replaces the split sum's F0·A + B (as the Khronos renderer does).
    dielectric = brdf_iridescent_dielectric(dielectric, irradiance * m.base_color * ao, specular);
    metal = brdf_iridescent_metal(metal, specular);
#endif
    return u_ibl_intensity * mix(dielectric, metal, metallic);
}
#endif

#endif
