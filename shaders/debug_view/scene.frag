#version 450 core
// DebugView views that draw the scene again: material channels, depth, wireframe, shadow mask
// and lighting only. Shares the surface, BRDF and shadow code with PBRForward.
#include "debug_view/debug_common.glsl"
#include "common/surface.glsl"
#include "common/brdf.glsl"
#include "common/shadow.glsl"
#include "common/tonemap.glsl"
#include "common/layers.glsl"

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv0;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;  // vertex colour (white without)

layout(location = 0) out vec4 o_color;

uniform vec3 u_camera_pos;
uniform int u_view;
uniform int u_light;
uniform vec2 u_near_far;  // camera znear, zfar
uniform mat4 u_view_matrix;
uniform float u_opacity;
uniform vec3 u_wire_color;

void main() {
    Surface s = surface_evaluate(v_world_pos, v_normal, v_tangent, v_uv0, v_uv1, gl_FrontFacing, v_color);
    if (s.alpha_mode == SURFACE_ALPHA_MASK && s.alpha < s.alpha_cutoff) discard;

    vec3 c = vec3(0.0);
    if (u_view == DEBUG_ALBEDO) c = encode_srgb(clamp(s.base_color, 0.0, 1.0));
    else if (u_view == DEBUG_METALLIC) c = vec3(s.metallic);
    else if (u_view == DEBUG_ROUGHNESS) c = vec3(s.roughness);
    else if (u_view == DEBUG_NORMAL) c = s.normal * 0.5 + 0.5;
    else if (u_view == DEBUG_AO) c = vec3(s.occlusion);
    else if (u_view == DEBUG_EMISSIVE) c = encode_srgb(clamp(s.emissive, 0.0, 1.0));
    else if (u_view == DEBUG_DEPTH) {
        float z = -(u_view_matrix * vec4(v_world_pos, 1.0)).z;
        c = vec3(clamp((z - u_near_far.x) / (u_near_far.y - u_near_far.x), 0.0, 1.0));
    } else if (u_view == DEBUG_WIREFRAME) c = u_wire_color;
    else if (u_view == DEBUG_SHADOW_MASK || u_view == DEBUG_LIGHTING) {
        // Every light by its group (common/lights.glsl); the mask shows scene light u_light.
        vec3 V = normalize(u_camera_pos - v_world_pos);
        BrdfInput m = BrdfInput(vec3(1.0), s.metallic, s.roughness);
        vec3 l = u_ambient.x * s.occlusion * vec3(1.0);
        float mask = 1.0;
        int n_map = u_light_config.x, n_cube = u_light_config.y;
        for (int i = 0; i < u_light_config.w; ++i) {
            vec3 L;
            vec3 E = light_incident(u_lights[i], v_world_pos, L);
            float vis = i < n_map ? shadow_map_visibility(SHADOW_MAP_RECORD(i, v_world_pos), v_world_pos, s.geom_normal, L, gl_FragCoord.xy)
                      : i < n_map + n_cube
                          ? shadow_cube_visibility(u_lights[i], v_world_pos, s.geom_normal, L, gl_FragCoord.xy)
                          : 1.0;
            if (int(u_lights[i].radiance.a) == u_light) mask = vis;
            l += brdf_eval_cos(m, s.normal, V, L) * E * vis;
        }
        c = u_view == DEBUG_SHADOW_MASK ? vec3(mask) : encode_srgb(clamp(l, 0.0, 1.0));
    }
#ifdef FACET_LAYERS
    else if (u_view >= DEBUG_CLEARCOAT) {
        Layers ly = layers_evaluate(s, v_uv0, v_uv1, v_normal, v_tangent, gl_FrontFacing);
        if (u_view == DEBUG_CLEARCOAT) c = vec3(ly.clearcoat);
        else if (u_view == DEBUG_CLEARCOAT_ROUGHNESS) c = vec3(ly.clearcoat_roughness);
        else if (u_view == DEBUG_SHEEN_COLOR) c = encode_srgb(ly.sheen_color);
        else if (u_view == DEBUG_SHEEN_ROUGHNESS) c = vec3(ly.sheen_roughness);
        else if (u_view == DEBUG_SPECULAR) c = encode_srgb(clamp(ly.f0_dielectric * ly.specular_weight, 0.0, 1.0));
        else if (u_view == DEBUG_IOR) c = vec3(clamp((u_material.layer_clearcoat.w - 1.0) * 0.5, 0.0, 1.0));
        else if (u_view == DEBUG_TRANSMISSION) c = vec3(ly.transmission);
        else if (u_view == DEBUG_THICKNESS) c = vec3(ly.thickness / (ly.thickness + 1.0));
        else if (u_view == DEBUG_IRIDESCENCE) c = vec3(ly.iridescence);
        else if (u_view == DEBUG_IRIDESCENCE_THICKNESS) c = vec3(clamp(ly.iridescence_thickness / 1200.0, 0.0, 1.0));
#ifdef FACET_ANISOTROPY
        else if (u_view == DEBUG_ANISOTROPY || u_view == DEBUG_ANISOTROPY_DIRECTION) {
            anisotropy_prepare(s, v_uv0, v_uv1, v_tangent, gl_FrontFacing);
            c = u_view == DEBUG_ANISOTROPY ? vec3(brdf_anisotropy) : brdf_anisotropy_T * 0.5 + 0.5;
        }
#endif
    }
#endif
    o_color = vec4(c, u_opacity);
}
