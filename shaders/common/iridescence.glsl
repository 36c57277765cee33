// KHR_materials_iridescence: a thin dielectric film over the base (Belcour & Barla 2017, "A
// Practical Extension to Microfacet Theory for the Modeling of Varying Iridescence"), evaluated as
// the Khronos Sample Renderer does (iridescence.glsl of @khronosgroup/gltf-viewer 1.1.0, the
// conformance reference): once per fragment at n·v, for the dielectric's F0 and for the metal's
// (the base colour); the result replaces F in the specular lobes, weighted by the iridescence
// factor (brdf.glsl's brdf_iridescent_*, ibl_sample.glsl and transmission.glsl read it):
//   dielectric' = mix(dielectric, (1 − max(F_film)) × diffuse + F_film × specular, factor)
//   metal'      = mix(metal, F_film(baseColor) × specular, factor)
// The film's reflectance: the Airy sum of the two interfaces (air → film → base) to second order,
// its phase differences turned into colour by the spectral sensitivity's Gaussian fit in XYZ
// (Belcour & Barla's), then to linear Rec. 709. Included by common/layers.glsl.
#ifndef FACET_IRIDESCENCE_GLSL
#define FACET_IRIDESCENCE_GLSL

const mat3 IRIDESCENCE_XYZ_TO_REC709 = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108,
                                            -0.2040259, -0.4985314, 0.0415560, 1.0572252);

float iridescence_sq(float x) { return x * x; }
vec3 iridescence_sq(vec3 x) { return x * x; }

// Schlick with F90 = 1 (cos clamped to [0, 1]).
float iridescence_schlick(float f0, float c) { return f0 + (1.0 - f0) * pow(clamp(1.0 - c, 0.0, 1.0), 5.0); }
vec3 iridescence_schlick(vec3 f0, float c) { return f0 + (vec3(1.0) - f0) * pow(clamp(1.0 - c, 0.0, 1.0), 5.0); }

// The sensitivity (XYZ, fitted) at optical path difference `opd` (nm) and phase shift `shift`,
// as linear Rec. 709.
vec3 iridescence_sensitivity(float opd, vec3 shift) {
    float phase = 2.0 * BRDF_PI * opd * 1.0e-9;
    vec3 val = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
    vec3 pos = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
    vec3 var = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
    vec3 xyz = val * sqrt(2.0 * BRDF_PI * var) * cos(pos * phase + shift) * exp(-phase * phase * var);
    xyz.x += 9.7470e-14 * sqrt(2.0 * BRDF_PI * 4.5282e+09) * cos(2.2399e+06 * phase + shift[0]) *
             exp(-4.5282e+09 * phase * phase);
    xyz /= 1.0685e-7;
    return IRIDESCENCE_XYZ_TO_REC709 * xyz;
}

// The film's Fresnel for light from a medium of index `outside_ior` at cos θ1 = `cos1`, a film of
// index `film_ior` and `thickness` nm over a base of normal-incidence reflectance `base_f0`.
vec3 iridescence_fresnel(float outside_ior, float film_ior, float cos1, float thickness, vec3 base_f0) {
    // A film thinner than ~30 nm fades into the outside medium (no sudden colour at 0).
    float eta2 = mix(outside_ior, film_ior, smoothstep(0.0, 0.03, thickness));
    float sin2_sq = iridescence_sq(outside_ior / eta2) * (1.0 - cos1 * cos1);
    float cos2_sq = 1.0 - sin2_sq;
    if (cos2_sq < 0.0) return vec3(1.0);  // total internal reflection
    float cos2 = sqrt(cos2_sq);
    // First interface (outside → film).
    float R12 = iridescence_schlick(iridescence_sq((eta2 - outside_ior) / (eta2 + outside_ior)), cos1);
    float T121 = 1.0 - R12;
    float phi12 = eta2 < outside_ior ? BRDF_PI : 0.0;
    float phi21 = BRDF_PI - phi12;
    // Second interface (film → base), the base's index from its F0.
    vec3 sqrt_f0 = sqrt(clamp(base_f0, 0.0, 0.9999));
    vec3 base_ior = (vec3(1.0) + sqrt_f0) / (vec3(1.0) - sqrt_f0);
    vec3 R23 = iridescence_schlick(iridescence_sq((base_ior - vec3(eta2)) / (base_ior + vec3(eta2))), cos2);
    vec3 phi23 = vec3(base_ior.r < eta2 ? BRDF_PI : 0.0, base_ior.g < eta2 ? BRDF_PI : 0.0,
                      base_ior.b < eta2 ? BRDF_PI : 0.0);
    float opd = 2.0 * eta2 * thickness * cos2;
    vec3 phi = vec3(phi21) + phi23;
    // The Airy sum: the m = 0 term, then two orders of interference.
    vec3 R123 = clamp(R12 * R23, 1e-5, 0.9999);
    vec3 r123 = sqrt(R123);
    vec3 Rs = iridescence_sq(T121) * R23 / (vec3(1.0) - R123);
    vec3 I = R12 + Rs;
    vec3 Cm = Rs - T121;
    for (int k = 1; k <= 2; ++k) {
        Cm *= r123;
        I += Cm * 2.0 * iridescence_sensitivity(float(k) * opd, float(k) * phi);
    }
    return max(I, vec3(0.0));
}

// Sets brdf.glsl's film state for this fragment (forward.frag calls it once, after the layers).
void iridescence_prepare(Layers ly, BrdfInput m, vec3 N, vec3 V) {
    float NdotV = clamp(abs(dot(N, V)), 0.0, 1.0);
    brdf_iridescence = ly.iridescence;
    brdf_iridescence_F_dielectric = iridescence_fresnel(1.0, ly.iridescence_ior, NdotV, ly.iridescence_thickness,
                                                        ly.f0_dielectric);
    brdf_iridescence_F_metal = iridescence_fresnel(1.0, ly.iridescence_ior, NdotV, ly.iridescence_thickness,
                                                   m.base_color);
}

#endif
