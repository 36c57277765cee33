// KHR_materials_clearcoat: a second GGX lobe (its own roughness and normal) over the base, which it
// attenuates by 1 − clearcoat × F_coat (the Khronos Sample Renderer's composition: its Fresnel
// taken at N_coat·V, F0 from the material's ior, F90 = 1). Included by common/layers.glsl.
#ifndef FACET_CLEARCOAT_GLSL
#define FACET_CLEARCOAT_GLSL

// The coat's share of what leaves towards V: clearcoat × F_coat(N_coat·V).
vec3 clearcoat_weight(Layers ly, vec3 V) {
    float ndotv = clamp(dot(ly.clearcoat_normal, V), 0.0, 1.0);
    return ly.clearcoat * brdf_F_Schlick(ly.clearcoat_f0, ndotv);
}

// The coat's D · V · (N_coat·L) for one light (no Fresnel: clearcoat_weight carries it).
float clearcoat_eval_cos(Layers ly, vec3 V, vec3 L) {
    vec3 N = ly.clearcoat_normal;
    float NdotL = clamp(dot(N, L), 0.0, 1.0);
    if (NdotL <= 0.0) return 0.0;
    float NdotV = max(abs(dot(N, V)), BRDF_MIN_NDOTV);
    float NdotH = clamp(dot(N, brdf_half_vector(N, V, L)), 0.0, 1.0);
    float alpha = brdf_alpha(ly.clearcoat_roughness);
    return brdf_D_GGX(NdotH, alpha) * brdf_V_SmithGGXCorrelated(NdotL, NdotV, alpha) * NdotL;
}

vec3 clearcoat_apply_light(vec3 base, Layers ly, vec3 V, vec3 L) {
    vec3 w = clearcoat_weight(ly, V);
    return base * (vec3(1.0) - w) + vec3(clearcoat_eval_cos(ly, V, L)) * w;
}

#if defined(FACET_IBL) && defined(FACET_IBL_SAMPLE_GLSL)
// The environment: the GGX prefiltered radiance at the coat's roughness along its reflection
// (as the Khronos renderer, without a split-sum factor: clearcoat_weight is the Fresnel), × AO.
vec3 clearcoat_apply_ibl(vec3 base, Layers ly, vec3 V, float ao) {
    vec3 R = reflect(-V, ly.clearcoat_normal);
    vec3 coat = u_ibl_intensity * ibl_prefiltered(ibl_rotate(R), ly.clearcoat_roughness) * ao;
    vec3 w = clearcoat_weight(ly, V);
    return base * (vec3(1.0) - w) + coat * w;
}
#endif

#endif
