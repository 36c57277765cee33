#version 450 core
// The shading floor (`facet bench`, bench/lib/bench_floor.cpp): the per-pixel work a forward pass must
// do for a textured PBR surface lit by two shadow-casting lights, with nothing else — five
// trilinear lookups of 2048² maps (base colour, normal, metallic-roughness, occlusion,
// emissive), a tangent-space normal, the GGX / Smith / Schlick BRDF for two directional lights,
// and a 3×3 grid of hardware shadow-compare taps per light. No branches, no variants to pick:
// the cost any forward pass of the default pipeline pays at least, per shaded pixel.
layout(location = 0) out vec4 o_color;
layout(location = 0) in vec2 v_uv;

uniform sampler2D u_base;
uniform sampler2D u_normal;
uniform sampler2D u_mr;
uniform sampler2D u_occlusion;
uniform sampler2D u_emissive;
uniform sampler2DArrayShadow u_shadow;
uniform vec2 u_uv_scale;  // texture repeats across the screen
uniform vec3 u_light_dir[2];
uniform vec3 u_light_color[2];

const float PI = 3.14159265359;

float shadow3x3(vec3 p, float layer) {
    vec2 texel = 1.0 / vec2(textureSize(u_shadow, 0).xy);
    float sum = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            sum += texture(u_shadow, vec4(p.xy + vec2(x, y) * texel, layer, p.z));
    return sum / 9.0;
}

void main() {
    vec2 uv = v_uv * u_uv_scale;
    vec4 base = texture(u_base, uv);
    vec3 tn = texture(u_normal, uv).xyz * 2.0 - 1.0;
    vec2 mr = texture(u_mr, uv).bg;
    float occlusion = texture(u_occlusion, uv).r;
    vec3 emissive = texture(u_emissive, uv).rgb;
    // A plane facing the viewer, its tangent frame the screen axes.
    vec3 N = normalize(vec3(tn.xy * 0.5, max(tn.z, 0.1)));
    vec3 V = vec3(0.0, 0.0, 1.0);
    float metallic = mr.y, roughness = max(mr.x, 0.05);
    float a = roughness * roughness, a2 = a * a;
    vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
    vec3 diffuse = base.rgb * (1.0 - metallic) / PI;
    float NdotV = max(dot(N, V), 1e-4);
    vec3 color = emissive + 0.03 * base.rgb * occlusion;
    for (int i = 0; i < 2; ++i) {
        vec3 L = normalize(-u_light_dir[i]);
        vec3 H = normalize(L + V);
        float NdotL = max(dot(N, L), 0.0), NdotH = max(dot(N, H), 0.0), VdotH = max(dot(V, H), 0.0);
        float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
        float D = a2 / (PI * d * d);
        float vis = 0.5 / (NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2) + NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2) + 1e-5);
        vec3 F = f0 + (1.0 - f0) * pow(1.0 - VdotH, 5.0);
        vec3 p = vec3(v_uv + 0.01 * tn.xy, 0.5 + 0.1 * tn.z);
        float shadow = shadow3x3(p, float(i));
        color += ((1.0 - F) * diffuse + F * D * vis) * u_light_color[i] * NdotL * shadow;
    }
    o_color = vec4(color, base.a);
}
