#version 450 core
// AOBlur: a depth-aware (bilateral) box blur of the AO over (2r+1)² pixels. A neighbour's
// weight falls with its view-depth difference relative to the centre's depth, so occlusion
// does not bleed across a silhouette, and the interleaved-gradient noise of SSAO (a 4×4
// pattern) averages out on continuous surfaces.
layout(location = 0) out vec4 o_ao;

uniform sampler2D u_ao;
uniform sampler2D u_depth;
// View distance from window depth d: -(z / w) of inverse(projection) × (0, 0, 2d − 1, 1),
// i.e. (x·n + y) / (z·n + w) with n = 2d − 1 (AOBlur computes the four from the projection).
uniform vec4 u_depth_to_distance;
uniform int u_radius;
uniform float u_sharpness;    // 1 / relative depth difference of weight e^-1

float view_depth(ivec2 p) {
    float n = texelFetch(u_depth, p, 0).r * 2.0 - 1.0;
    return (u_depth_to_distance.x * n + u_depth_to_distance.y) / (u_depth_to_distance.z * n + u_depth_to_distance.w);
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_ao, 0);
    float zc = view_depth(px);
    float sum = 0.0, wsum = 0.0;
    for (int y = -u_radius; y <= u_radius; ++y)
        for (int x = -u_radius; x <= u_radius; ++x) {
            ivec2 q = clamp(px + ivec2(x, y), ivec2(0), size - 1);
            float dz = abs(view_depth(q) - zc) / max(abs(zc), 1e-9);
            float w = exp(-dz * u_sharpness);
            sum += w * texelFetch(u_ao, q, 0).r;
            wsum += w;
        }
    o_ao = vec4(sum / wsum);
}
