// How scene shaders read a Facet material (core/scene/gpu_scene.h is the C++ side).
//
// Vertex attributes (GpuScene::vertex_array()):
//   layout(location = FACET_ATTR_POSITION) in vec3 a_position;   // object space
//   layout(location = FACET_ATTR_NORMAL)   in vec3 a_normal;
//   layout(location = FACET_ATTR_UV0)      in vec2 a_uv0;        // glTF convention: (0,0) = image top-left
//   layout(location = FACET_ATTR_UV1)      in vec2 a_uv1;
//   layout(location = FACET_ATTR_TANGENT)  in vec4 a_tangent;    // xyz along +u, w = handedness
//   layout(location = FACET_ATTR_COLOR)    in vec4 a_color;      // linear rgba, (1,1,1,1) if none
// In the vertex shader: world normal = DrawItem::normal_matrix * a_normal, world tangent =
// vec4(mat3(model) * a_tangent.xyz, a_tangent.w). A vertex shader that only wants the locations
// may `#define FACET_MATERIAL_ATTRIBUTES_ONLY` before including this file.
//
// Material data: uniform block FacetMaterial (GpuScene::bind_material binds one material's
// range) and the maps below. No binding numbers here: the passes bind the block and the samplers
// by these names to GpuScene's units (passes/scene_bindings.cpp, once per program):
//   base colour (sRGB, rgba), metallic-roughness (G rough, B metal), metallic, roughness
//     (a specular-glossiness material: its diffuse map, its specular-glossiness map),
//   normal (tangent space), occlusion (R), emissive (sRGB)
// sRGB textures use sRGB internal formats, so every sample here is linear already.
//
// Use (fragment shader):
//   MaterialSample m = sample_material(v_uv0, v_uv1, v_normal, v_tangent, gl_FrontFacing, v_color);
//   (the vertex colour multiplies base colour and alpha, as glTF's COLOR_0; the overload without
//   it reads as white)
//   if (material_discard(m)) discard;          // alpha MASK
//   // m.base_color, m.alpha, m.metallic, m.roughness, m.normal (world, unit), m.occlusion, m.emissive,
//   // m.f0_dielectric (0.04, or the specular colour), m.unlit
// Shadow / depth passes that only need coverage: material_alpha(uv0, uv1) * vertex colour alpha.
#ifndef FACET_MATERIAL_GLSL
#define FACET_MATERIAL_GLSL

// The vertex-format contract (GpuScene's attribute locations): fixed numbers on purpose, as
// the attachment outputs are; everything else a pass binds by name.
#define FACET_ATTR_POSITION 0
#define FACET_ATTR_NORMAL 1
#define FACET_ATTR_UV0 2
#define FACET_ATTR_UV1 3
#define FACET_ATTR_TANGENT 4
#define FACET_ATTR_COLOR 5

#define FACET_ALPHA_OPAQUE 0
#define FACET_ALPHA_MASK 1
#define FACET_ALPHA_BLEND 2

// ShadingModel (core/scene/scene.h), in FacetMaterial.alpha.w.
#define FACET_SHADING_METALLIC_ROUGHNESS 0
#define FACET_SHADING_SPECULAR_GLOSSINESS 1
#define FACET_SHADING_UNLIT 2

#ifndef FACET_MATERIAL_ATTRIBUTES_ONLY

layout(std140) uniform FacetMaterial {
    vec4 base_color_factor;  // linear rgba
    vec4 emissive;           // rgb = emissive factor * strength (linear), w = strength
    vec4 params;             // x metallic, y roughness, z normal scale, w occlusion strength
    vec4 alpha;              // x mode (FACET_ALPHA_*), y cutoff, z double sided (0/1), w FACET_SHADING_*
    ivec4 has0;              // texture present: x base colour, y metallic-roughness, z metallic, w roughness
    ivec4 has1;              // x normal, y occlusion, z emissive
    ivec4 channels;          // x channel of the metallic map, y channel of the roughness map
    vec4 uv_sets0;           // uv set (0/1) per slot, order as has0
    vec4 uv_sets1;           // order as has1
    vec4 uv_xform[14];       // KHR_texture_transform per slot: rows 2s and 2s+1 of a 2x3 matrix
    vec4 specular_glossiness;  // rgb specular factor, w glossiness factor (specular-glossiness)
    // The layered extensions (common/layers.glsl reads them, in the variants that shade them):
    vec4 layer_specular;     // rgb specular colour factor, w specular factor (KHR_materials_specular)
    vec4 layer_clearcoat;    // x factor, y roughness, z normal scale (KHR_materials_clearcoat), w ior
    vec4 layer_sheen;        // rgb colour, w roughness (KHR_materials_sheen)
    ivec4 has2;              // x specular, y specular colour, z clearcoat, w clearcoat roughness
    ivec4 has3;              // x clearcoat normal, y sheen colour, z sheen roughness, w transmission
    vec4 uv_sets2;           // order as has2
    vec4 uv_sets3;           // order as has3
    vec4 layer_uv_xform[14]; // per layer slot 0-6, as uv_xform
    // KHR_materials_transmission / _volume: x transmission, y thickness, z attenuation distance
    // (0 = infinite), w -; rgb attenuation colour.
    vec4 layer_transmission;
    vec4 layer_attenuation;
    ivec4 has4;              // x thickness, y iridescence, z iridescence thickness, w anisotropy
    vec4 uv_sets4;           // order as has4
    vec4 layer_uv_xform2[10]; // layer slots 7 (transmission), 8 (thickness), 9, 10 (iridescence), 11 (anisotropy)
    // KHR_materials_iridescence: x factor, y film ior, z thickness minimum, w maximum (nm).
    vec4 layer_iridescence;
    // KHR_materials_anisotropy: x strength, y cos and z sin of the rotation, w -.
    vec4 layer_anisotropy;
} u_material;

uniform sampler2D u_base_color_map;
uniform sampler2D u_metallic_roughness_map;
uniform sampler2D u_metallic_map;
uniform sampler2D u_roughness_map;
uniform sampler2D u_normal_map;
uniform sampler2D u_occlusion_map;
uniform sampler2D u_emissive_map;

struct MaterialSample {
    vec3 base_color;  // linear
    float alpha;
    float metallic;
    float roughness;  // perceptual, as authored (0 is possible: clamp in the BRDF)
    vec3 normal;      // world space, unit, facing the viewer's side for double-sided back faces
    float occlusion;  // 1 = unoccluded
    vec3 emissive;    // linear radiance scale (factor * strength * texture)
    // Normal-incidence reflectance of the dielectric layer: 0.04 (glTF's IOR 1.5), or the
    // specular colour of a specular-glossiness material (whose metallic is 0).
    vec3 f0_dielectric;
    bool unlit;       // KHR_materials_unlit: base_color (and alpha) is the output
};

// uv of slot s (0 base, 1 mr, 2 metallic, 3 roughness, 4 normal, 5 occlusion, 6 emissive).
vec2 material_uv(int s, vec2 uv0, vec2 uv1) {
    float set = s < 4 ? u_material.uv_sets0[s] : u_material.uv_sets1[s - 4];
    vec3 uv = vec3(set > 0.5 ? uv1 : uv0, 1.0);
    return vec2(dot(u_material.uv_xform[2 * s].xyz, uv), dot(u_material.uv_xform[2 * s + 1].xyz, uv));
}

float material_alpha(vec2 uv0, vec2 uv1) {
    float a = u_material.base_color_factor.a;
    if (u_material.has0.x != 0) a *= texture(u_base_color_map, material_uv(0, uv0, uv1)).a;
    return a;
}

bool material_discard(MaterialSample m) {
    return int(u_material.alpha.x) == FACET_ALPHA_MASK && m.alpha < u_material.alpha.y;
}

// world_normal / world_tangent: interpolated, need not be normalized. front_facing: gl_FrontFacing.
MaterialSample sample_material(vec2 uv0, vec2 uv1, vec3 world_normal, vec4 world_tangent,
                               bool front_facing, vec4 vertex_color) {
    MaterialSample m;
    vec4 base = u_material.base_color_factor * vertex_color;
    if (u_material.has0.x != 0) base *= texture(u_base_color_map, material_uv(0, uv0, uv1));
    m.base_color = base.rgb;
    m.alpha = base.a;

    int shading = int(u_material.alpha.w);
    m.unlit = shading == FACET_SHADING_UNLIT;
    m.f0_dielectric = vec3(0.04);
    // Separate maps (OBJ / FBX downloads) take precedence over the packed glTF map.
    float metallic = 1.0, roughness = 1.0;
    if (shading == FACET_SHADING_SPECULAR_GLOSSINESS) {
        // KHR_materials_pbrSpecularGlossiness as the Khronos sample renderer shades it: a
        // dielectric with F0 = specular, roughness = 1 − glossiness, the diffuse colour as albedo.
        // The map's rgb is sRGB (decoded by the texture format), its alpha linear.
        vec4 sg = u_material.specular_glossiness;
        if (u_material.has0.y != 0) sg *= texture(u_metallic_roughness_map, material_uv(1, uv0, uv1));
        m.f0_dielectric = clamp(sg.rgb, 0.0, 1.0);
        metallic = 0.0;
        roughness = 1.0 - clamp(sg.a, 0.0, 1.0);
    } else if (u_material.has0.y != 0) {
        vec4 mr = texture(u_metallic_roughness_map, material_uv(1, uv0, uv1));
        roughness = mr.g;
        metallic = mr.b;
    }
    if (shading == FACET_SHADING_SPECULAR_GLOSSINESS) {
        m.metallic = 0.0;
        m.roughness = roughness;
    } else {
        if (u_material.has0.z != 0)
            metallic = texture(u_metallic_map, material_uv(2, uv0, uv1))[u_material.channels.x];
        if (u_material.has0.w != 0)
            roughness = texture(u_roughness_map, material_uv(3, uv0, uv1))[u_material.channels.y];
        m.metallic = clamp(metallic * u_material.params.x, 0.0, 1.0);
        m.roughness = clamp(roughness * u_material.params.y, 0.0, 1.0);
    }

    vec3 n = normalize(world_normal);
    vec3 t = world_tangent.xyz - n * dot(n, world_tangent.xyz);
    float tl = length(t);
    // Degenerate interpolated tangent: any perpendicular keeps the frame finite.
    t = tl > 1e-6 ? t / tl : normalize(cross(abs(n.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0), n));
    vec3 b = (world_tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
    if (u_material.alpha.z > 0.5 && !front_facing) {
        // Back face of a double-sided surface: the whole frame turns around.
        n = -n;
        t = -t;
        b = -b;
    }
    if (u_material.has1.x != 0) {
        vec3 tn = texture(u_normal_map, material_uv(4, uv0, uv1)).xyz * 2.0 - 1.0;
        tn.xy *= u_material.params.z;
        vec3 mapped = mat3(t, b, n) * tn;
        float ml = length(mapped);
        m.normal = ml > 1e-6 ? mapped / ml : n;
    } else {
        m.normal = n;
    }

    m.occlusion = 1.0;
    if (u_material.has1.y != 0)
        m.occlusion = 1.0 + u_material.params.w * (texture(u_occlusion_map, material_uv(5, uv0, uv1)).r - 1.0);

    m.emissive = u_material.emissive.rgb;
    if (u_material.has1.z != 0) m.emissive *= texture(u_emissive_map, material_uv(6, uv0, uv1)).rgb;
    return m;
}

MaterialSample sample_material(vec2 uv0, vec2 uv1, vec3 world_normal, vec4 world_tangent,
                               bool front_facing) {
    return sample_material(uv0, uv1, world_normal, world_tangent, front_facing, vec4(1.0));
}

#endif  // FACET_MATERIAL_ATTRIBUTES_ONLY
#endif  // FACET_MATERIAL_GLSL
