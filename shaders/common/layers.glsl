// The layered glTF materials over the metallic-roughness base (common/brdf.glsl): the lobes each
// draw's variant compiles in (passes/forward_variant.h picks them per material):
//   FACET_SPECULAR_EXT  KHR_materials_ior + KHR_materials_specular (the dielectric's F0 and weight)
//   FACET_CLEARCOAT     KHR_materials_clearcoat (common/clearcoat.glsl)
//   FACET_SHEEN         KHR_materials_sheen (common/sheen.glsl)
//   FACET_TRANSMISSION  KHR_materials_transmission + _volume (common/transmission.glsl)
//   FACET_IRIDESCENCE   KHR_materials_iridescence (common/iridescence.glsl)
//   FACET_ANISOTROPY    KHR_materials_anisotropy (common/anisotropy.glsl; brdf.glsl's GGX)
// Without any of them SHADE_LIGHT / SHADE_IBL are the plain BRDF and split-sum calls, so a scene
// without layered materials compiles the program it always did.
//
// The composition is the Khronos glTF Sample Renderer's (pbr.frag of @khronosgroup/gltf-viewer
// 1.1.0, the conformance reference), per light and for the environment alike:
//   base  = mix(dielectric, metal, metallic)             (dielectric Fresnel × specular weight)
//   base  = sheen + base × (1 − max(sheenColor) × E_sheen)          (albedo scaling)
//   color = mix(base, coat, clearcoat × F_coat(N_coat·V))            (F0 of the coat from ior)
#ifndef FACET_LAYERS_GLSL
#define FACET_LAYERS_GLSL

#if defined(FACET_SPECULAR_EXT) || defined(FACET_CLEARCOAT) || defined(FACET_SHEEN) || defined(FACET_TRANSMISSION) || \
    defined(FACET_IRIDESCENCE) || defined(FACET_ANISOTROPY)
#define FACET_LAYERS

uniform sampler2D u_layer_specular_map;        // A: specular strength
uniform sampler2D u_layer_specular_color_map;  // rgb (sRGB): F0 tint
uniform sampler2D u_layer_clearcoat_map;       // R: clearcoat
uniform sampler2D u_layer_clearcoat_roughness_map;  // G
uniform sampler2D u_layer_clearcoat_normal_map;     // tangent space
uniform sampler2D u_layer_sheen_color_map;     // rgb (sRGB)
uniform sampler2D u_layer_sheen_roughness_map; // A
uniform sampler2D u_layer_transmission_map;    // R
uniform sampler2D u_layer_thickness_map;       // G
uniform sampler2D u_layer_iridescence_map;     // R
uniform sampler2D u_layer_iridescence_thickness_map;  // G
uniform sampler2D u_layer_anisotropy_map;      // rg direction, b strength

// uv of layer slot s (0 specular, 1 specular colour, 2 clearcoat, 3 clearcoat roughness,
// 4 clearcoat normal, 5 sheen colour, 6 sheen roughness, 7 transmission, 8 thickness,
// 9 iridescence, 10 iridescence thickness, 11 anisotropy).
vec2 layer_uv(int s, vec2 uv0, vec2 uv1) {
    float set = s < 4 ? u_material.uv_sets2[s] : s < 8 ? u_material.uv_sets3[s - 4] : u_material.uv_sets4[s - 8];
    vec3 uv = vec3(set > 0.5 ? uv1 : uv0, 1.0);
    if (s >= 7)
        return vec2(dot(u_material.layer_uv_xform2[2 * (s - 7)].xyz, uv),
                    dot(u_material.layer_uv_xform2[2 * (s - 7) + 1].xyz, uv));
    return vec2(dot(u_material.layer_uv_xform[2 * s].xyz, uv), dot(u_material.layer_uv_xform[2 * s + 1].xyz, uv));
}

struct Layers {
    float specular_weight;  // KHR_materials_specular: weights the dielectric's F0 and F90
    vec3 f0_dielectric;     // from ior × specular colour (clamped to 1)
    float clearcoat;        // 0 = no coat
    float clearcoat_roughness;
    vec3 clearcoat_normal;  // world, unit, on the viewer's side
    vec3 clearcoat_f0;      // ((ior − 1) / (ior + 1))²
    vec3 sheen_color;       // 0 = no sheen
    float sheen_roughness;
    float ior;
    float transmission;     // 0 = opaque
    float thickness;        // 0 = thin-walled (mesh units; the node's scale applies)
    vec3 attenuation_color;
    float attenuation_distance;  // 0 = infinite (no absorption)
    vec3 position;          // world position of the fragment (forward.frag sets it)
    float iridescence;      // 0 = no thin film
    float iridescence_ior;
    float iridescence_thickness;  // nm
};

// The F0 of a dielectric of index `ior` against air (the extension allows 0: F0 = 1).
float layers_f0_from_ior(float ior) {
    float r = (ior - 1.0) / (ior + 1.0);
    return r * r;
}

// What the layers of this fragment are. `s` is the evaluated surface (its base F0 and normal),
// world_normal / world_tangent / front_facing as for surface_evaluate.
Layers layers_evaluate(Surface s, vec2 uv0, vec2 uv1, vec3 world_normal, vec4 world_tangent, bool front_facing) {
    Layers ly;
    float ior = u_material.layer_clearcoat.w;
    ly.specular_weight = 1.0;
    ly.f0_dielectric = s.f0_dielectric;
#ifdef FACET_SPECULAR_EXT
    // The extensions extend metallic-roughness only (a specular-glossiness F0 stays as it is).
    if (int(u_material.alpha.w) == FACET_SHADING_METALLIC_ROUGHNESS) {
        ly.f0_dielectric = vec3(layers_f0_from_ior(ior));
        vec3 tint = u_material.layer_specular.rgb;
        float weight = u_material.layer_specular.w;
        if (u_material.has2.x != 0) weight *= texture(u_layer_specular_map, layer_uv(0, uv0, uv1)).a;
        if (u_material.has2.y != 0) tint *= texture(u_layer_specular_color_map, layer_uv(1, uv0, uv1)).rgb;
        ly.f0_dielectric = min(ly.f0_dielectric * tint, vec3(1.0));
        ly.specular_weight = weight;
    }
#endif
    ly.clearcoat = 0.0;
    ly.clearcoat_roughness = 0.0;
    ly.clearcoat_normal = s.normal;
    ly.clearcoat_f0 = vec3(layers_f0_from_ior(ior));
#ifdef FACET_CLEARCOAT
    ly.clearcoat = u_material.layer_clearcoat.x;
    if (u_material.has2.z != 0) ly.clearcoat *= texture(u_layer_clearcoat_map, layer_uv(2, uv0, uv1)).r;
    ly.clearcoat_roughness = u_material.layer_clearcoat.y;
    if (u_material.has2.w != 0)
        ly.clearcoat_roughness *= texture(u_layer_clearcoat_roughness_map, layer_uv(3, uv0, uv1)).g;
    ly.clearcoat = clamp(ly.clearcoat, 0.0, 1.0);
    ly.clearcoat_roughness = clamp(ly.clearcoat_roughness, 0.0, 1.0);
    // The coat's normal: its own map, else the geometric normal (not the base's normal map), as
    // the Khronos renderer does (the coat is a smooth layer over the bumps).
    ly.clearcoat_normal = s.geom_normal;
    if (u_material.has3.x != 0) {
        vec3 n = s.geom_normal;
        vec3 t = world_tangent.xyz - n * dot(n, world_tangent.xyz);
        float tl = length(t);
        t = tl > 1e-6 ? t / tl : normalize(cross(abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0), n));
        // geom_normal is already turned for a double-sided back face, which makes b the turned
        // bitangent too; t turns as in sample_material.
        vec3 b = (world_tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
        if (u_material.alpha.z > 0.5 && !front_facing) t = -t;
        vec3 tn = texture(u_layer_clearcoat_normal_map, layer_uv(4, uv0, uv1)).xyz * 2.0 - 1.0;
        tn.xy *= u_material.layer_clearcoat.z;
        vec3 mapped = mat3(t, b, n) * tn;
        float ml = length(mapped);
        ly.clearcoat_normal = ml > 1e-6 ? mapped / ml : n;
    }
#endif
    ly.sheen_color = vec3(0.0);
    ly.sheen_roughness = 0.0;
#ifdef FACET_SHEEN
    ly.sheen_color = u_material.layer_sheen.rgb;
    if (u_material.has3.y != 0) ly.sheen_color *= texture(u_layer_sheen_color_map, layer_uv(5, uv0, uv1)).rgb;
    ly.sheen_roughness = u_material.layer_sheen.w;
    if (u_material.has3.z != 0)
        ly.sheen_roughness *= texture(u_layer_sheen_roughness_map, layer_uv(6, uv0, uv1)).a;
    ly.sheen_color = clamp(ly.sheen_color, 0.0, 1.0);
    ly.sheen_roughness = clamp(ly.sheen_roughness, 0.0, 1.0);
#endif
    ly.ior = ior;
    ly.transmission = 0.0;
    ly.thickness = 0.0;
    ly.attenuation_color = vec3(1.0);
    ly.attenuation_distance = 0.0;
    ly.position = vec3(0.0);
#ifdef FACET_TRANSMISSION
    ly.transmission = u_material.layer_transmission.x;
    if (u_material.has3.w != 0) ly.transmission *= texture(u_layer_transmission_map, layer_uv(7, uv0, uv1)).r;
    ly.transmission = clamp(ly.transmission, 0.0, 1.0);
    ly.thickness = u_material.layer_transmission.y;
    if (u_material.has4.x != 0) ly.thickness *= texture(u_layer_thickness_map, layer_uv(8, uv0, uv1)).g;
    ly.thickness = max(ly.thickness, 0.0);
    ly.attenuation_distance = u_material.layer_transmission.z;
    ly.attenuation_color = clamp(u_material.layer_attenuation.rgb, 0.0, 1.0);
#endif
    ly.iridescence = 0.0;
    ly.iridescence_ior = 1.3;
    ly.iridescence_thickness = 0.0;
#ifdef FACET_IRIDESCENCE
    ly.iridescence = u_material.layer_iridescence.x;
    if (u_material.has4.y != 0) ly.iridescence *= texture(u_layer_iridescence_map, layer_uv(9, uv0, uv1)).r;
    ly.iridescence = clamp(ly.iridescence, 0.0, 1.0);
    ly.iridescence_ior = max(u_material.layer_iridescence.y, 1.0);
    // Without a thickness map the film is the maximum thick (the extension's rule).
    ly.iridescence_thickness = u_material.layer_iridescence.w;
    if (u_material.has4.z != 0)
        ly.iridescence_thickness = mix(u_material.layer_iridescence.z, u_material.layer_iridescence.w,
                                       texture(u_layer_iridescence_thickness_map, layer_uv(10, uv0, uv1)).g);
    ly.iridescence_thickness = max(ly.iridescence_thickness, 0.0);
    // A film of no thickness is no film (as the Khronos renderer decides).
    if (ly.iridescence_thickness == 0.0) ly.iridescence = 0.0;
#endif
    return ly;
}

#ifdef FACET_CLEARCOAT
#include "common/clearcoat.glsl"
#endif
#ifdef FACET_SHEEN
#include "common/sheen.glsl"
#endif
#ifdef FACET_TRANSMISSION
#include "common/transmission.glsl"
#endif
#ifdef FACET_IRIDESCENCE
#include "common/iridescence.glsl"
#endif
#ifdef FACET_ANISOTROPY
#include "common/anisotropy.glsl"
#endif

// The fragment's layers (forward.frag sets them once, before the lights).
Layers g_layers;

// One light: f(V, L) · (N·L) of every lobe.
vec3 layers_eval_cos(BrdfInput m, Layers ly, vec3 N, vec3 V, vec3 L) {
    brdf_f0_dielectric = ly.f0_dielectric;
    brdf_specular_weight = ly.specular_weight;
#ifdef FACET_TRANSMISSION
    vec3 color = transmission_eval_cos(m, N, V, L, ly.transmission, ly.ior, ly.thickness,
                                       ly.attenuation_color, ly.attenuation_distance);
#else
    vec3 color = brdf_eval_cos(m, N, V, L);
#endif
#ifdef FACET_SHEEN
    color = sheen_apply_light(color, ly, N, V, L);
#endif
#ifdef FACET_CLEARCOAT
    color = clearcoat_apply_light(color, ly, V, L);
#endif
    return color;
}

#if defined(FACET_IBL) && defined(FACET_IBL_SAMPLE_GLSL) && defined(FACET_TRANSMISSION)
// ibl_ambient with the dielectric's diffuse mixed, by the transmission, with the refracted scene
// (which the environment's intensity does not scale: it is lit already).
vec3 layers_ibl_transmission(BrdfInput m, Layers ly, vec3 N, vec3 V, float ao) {
    IblTerms t = ibl_terms(m, N, V, ao);
    vec3 refracted = transmission_refraction(m.base_color, m.roughness, N, V, ly.position, ly.ior, ly.thickness,
                                             ly.attenuation_color, ly.attenuation_distance);
    // The refracted scene is lit already: it enters unscaled by the environment's intensity.
    vec3 base = mix(u_ibl_intensity * t.irradiance * m.base_color * ao, refracted, ly.transmission);
    vec3 dielectric = mix(base, u_ibl_intensity * t.specular, t.fresnel_dielectric);
    vec3 metal = u_ibl_intensity * t.specular * t.fresnel_metal;
#ifdef FACET_IRIDESCENCE
    dielectric = brdf_iridescent_dielectric(dielectric, base, u_ibl_intensity * t.specular);
    metal = brdf_iridescent_metal(metal, u_ibl_intensity * t.specular);
#endif
    return mix(dielectric, metal, t.metallic);
}
#endif

// The constant ambient (the variants without IBL): ambient × albedo × AO, with the dielectric's
// part mixed, by the transmission, with the refracted scene.
vec3 layers_ambient(BrdfInput m, Layers ly, vec3 N, vec3 V, float ao, float ambient) {
    vec3 color = ambient * m.base_color * ao;
#ifdef FACET_TRANSMISSION
    brdf_f0_dielectric = ly.f0_dielectric;
    brdf_specular_weight = ly.specular_weight;
    float k = ly.transmission * (1.0 - clamp(m.metallic, 0.0, 1.0));
    vec3 refracted = transmission_refraction(m.base_color, m.roughness, N, V, ly.position, ly.ior, ly.thickness,
                                             ly.attenuation_color, ly.attenuation_distance);
    color = color * (1.0 - k) + k * refracted;
#endif
    return color;
}

#if defined(FACET_IBL) && defined(FACET_IBL_SAMPLE_GLSL)
// The environment: the split-sum base, then each lobe's own lookup.
vec3 layers_ibl(BrdfInput m, Layers ly, vec3 N, vec3 V, float ao) {
    brdf_f0_dielectric = ly.f0_dielectric;
    brdf_specular_weight = ly.specular_weight;
#ifdef FACET_TRANSMISSION
    vec3 color = layers_ibl_transmission(m, ly, N, V, ao);
#else
    vec3 color = ibl_ambient(m, N, V, ao);
#endif
#ifdef FACET_SHEEN
    color = sheen_apply_ibl(color, ly, N, V, ao);
#endif
#ifdef FACET_CLEARCOAT
    color = clearcoat_apply_ibl(color, ly, V, ao);
#endif
    return color;
}
#endif

#define SHADE_LIGHT(M, N, V, L) layers_eval_cos(M, g_layers, N, V, L)
#define SHADE_IBL(M, N, V, AO) layers_ibl(M, g_layers, N, V, AO)
#define SHADE_AMBIENT(M, N, V, AO, K) layers_ambient(M, g_layers, N, V, AO, K)
#else
#define SHADE_LIGHT(M, N, V, L) brdf_eval_cos(M, N, V, L)
#define SHADE_IBL(M, N, V, AO) ibl_ambient(M, N, V, AO)
#define SHADE_AMBIENT(M, N, V, AO, K) ((K) * (M).base_color * (AO))
#endif

#endif
