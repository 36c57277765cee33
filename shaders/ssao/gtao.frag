#version 450 core
// SSAO: ground-truth ambient occlusion (Jimenez et al. 2016, "Practical Realtime Strategies for
// Accurate Indirect Occlusion"; the slice formulation of Intel's XeGTAO). Per pixel, for
// u_directions screen-space slices through the view vector: the highest horizon on each side
// within the world radius (u_steps depth samples a side), the projected normal's angle n in
// the slice, and the cosine-weighted visible arc between the horizons integrated in closed
// form. The mean over slices is the cosine-weighted visibility of the hemisphere — the same
// quantity the ray-traced reference (ReferenceAO) estimates with rays of length u_radius.
layout(location = 0) out vec4 o_ao;

uniform sampler2D u_depth;
uniform sampler2D u_normal;
uniform mat4 u_inv_proj;
uniform mat4 u_view;
uniform float u_radius;       // world units
uniform float u_px_per_unit;  // pixels per world unit at view distance 1
uniform int u_directions;
uniform int u_steps;
uniform float u_intensity;
uniform float u_falloff;      // fraction of the radius the weight fades over
uniform int u_ortho;          // orthographic camera: the radius on screen is constant
uniform vec4 u_depth_to_distance;  // as in blur.frag

const float PI = 3.14159265358979;

vec3 view_position_at(vec2 pos_px, float d, ivec2 size) {
    vec4 ndc = vec4(pos_px / vec2(size) * 2.0 - 1.0, d * 2.0 - 1.0, 1.0);
    vec4 v = u_inv_proj * ndc;
    return v.xyz / v.w;
}

float view_distance(float d) {
    float n = d * 2.0 - 1.0;
    return (u_depth_to_distance.x * n + u_depth_to_distance.y) / (u_depth_to_distance.z * n + u_depth_to_distance.w);
}

// The view-space point seen at the screen position pos_px (in pixels, not snapped to a texel
// centre), false for the background. On one surface the depth is interpolated bilinearly:
// NDC depth is affine in screen position over a plane, so a flat surface's samples land exactly
// on it and on the slice's line, and a flat plane finds its own tangent as the horizon (AO 1).
// Across a depth discontinuity (the four texels not on one plane, or 25 % apart in distance) the
// nearest texel is taken, so no point floats between a silhouette and what is behind it.
bool sample_position(vec2 pos_px, ivec2 size, out vec3 pos) {
    vec2 f = pos_px - 0.5;
    // The 2×2 footprint moved inside the image at its border: an affine depth extrapolates
    // exactly (t outside [0, 1]), where a clamped gather would repeat a row.
    vec2 base = clamp(floor(f), vec2(0.0), vec2(size) - 2.0);
    vec2 t = f - base;
    // x: (0,1), y: (1,1), z: (1,0), w: (0,0) relative to base (clamped at the borders).
    vec4 g = textureGather(u_depth, (base + 1.0) / vec2(size), 0);
    float dmin = min(min(g.x, g.y), min(g.z, g.w)), dmax = max(max(g.x, g.y), max(g.z, g.w));
    // One surface: the four depths nearly affine (d01 + d10 = d00 + d11 on a plane, 5 % of
    // their range allowed for curvature) and within 25 % in view distance.
    // (plus 8 float ulps of the depth, its storage precision).
    bool affine = abs(g.x + g.z - g.y - g.w) <= 0.05 * (dmax - dmin) + 8.0 * 1.2e-7 * dmax;
    if (dmax < 1.0 && affine && view_distance(dmax) < 1.25 * view_distance(dmin)) {
        pos = view_position_at(pos_px, mix(mix(g.w, g.z, t.x), mix(g.x, g.y, t.x), t.y), size);
        return true;
    }
    // The nearest texel, at its own centre: a point on its surface (beside the slice's line).
    ivec2 texel = clamp(ivec2(floor(pos_px)), ivec2(0), size - 1);
    float d = texelFetch(u_depth, texel, 0).r;
    if (d >= 1.0) return false;  // the background occludes nothing
    pos = view_position_at(vec2(texel) + 0.5, d, size);
    return true;
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel offset that a 4×4 blur averages well.
float ign(vec2 p) { return fract(52.9829189 * fract(dot(p, vec2(0.06711056, 0.00583715)))); }

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_depth, 0);
    vec4 nw = texelFetch(u_normal, px, 0);
    if (nw.w < 0.5) {  // background: nothing to occlude
        o_ao = vec4(1.0);
        return;
    }
    vec2 centre = vec2(px) + 0.5;
    vec3 P = view_position_at(centre, texelFetch(u_depth, px, 0).r, size);
    vec3 N = normalize(mat3(u_view) * nw.xyz);
    vec3 V = normalize(-P);
    // The radius on screen at this depth, in pixels; under a pixel there is nothing to find.
    float radius_px = u_radius * u_px_per_unit / (u_ortho != 0 ? 1.0 : max(-P.z, 1e-6));
    if (radius_px < 1.0) {
        o_ao = vec4(1.0);
        return;
    }
    float step_px = radius_px / float(u_steps);
    float jitter_dir = ign(vec2(px));
    float jitter_step = ign(vec2(px) + vec2(5.588238, 1.0));
    float fade = max(u_falloff * u_radius, 1e-6 * u_radius);

    // A basis of the plane perpendicular to V (V is never near view-space +y in a frustum).
    vec3 T1 = normalize(cross(vec3(0.0, 1.0, 0.0), V));
    vec3 T2 = cross(V, T1);
    float visibility = 0.0;
    for (int i = 0; i < u_directions; ++i) {
        // Slices evenly spaced in rotation about V (not in screen angle: away from the
        // image centre those differ, and a flat plane would read a few % occluded), and the
        // screen direction along which the slice's plane is seen.
        float phi = (float(i) + jitter_dir) * PI / float(u_directions);
        vec3 ortho = cos(phi) * T1 + sin(phi) * T2;
        vec2 dir = normalize(vec2(P.x * ortho.z - P.z * ortho.x, P.y * ortho.z - P.z * ortho.y));
        vec3 axis = cross(V, ortho);  // normal of the slice plane
        vec3 projN = N - axis * dot(N, axis);
        float projLen = length(projN);
        if (projLen < 1e-6) {  // the normal is the slice's normal: the slice carries no weight
            continue;
        }
        float cosN = clamp(dot(projN, V) / projLen, -1.0, 1.0);
        float n = sign(dot(ortho, projN)) * acos(cosN);
        // Horizons start at the hemisphere's edges (nothing found: fully open).
        float low1 = cos(n + 0.5 * PI), low0 = cos(n - 0.5 * PI);
        float hcos1 = low1, hcos0 = low0;  // +dir side, -dir side
        for (int s = 0; s < u_steps; ++s) {
            vec2 o = dir * max((float(s) + jitter_step) * step_px, 1.0);
            for (int side = 0; side < 2; ++side) {
                vec2 q = centre + (side == 0 ? o : -o);
                if (any(lessThan(q, vec2(0.0))) || any(greaterThanEqual(q, vec2(size)))) continue;
                vec3 S;
                if (!sample_position(q, size, S)) continue;
                vec3 D = S - P;
                float len = length(D);
                if (len < 1e-9) continue;
                float c = dot(D, V) / len;
                float w = clamp((u_radius - len) / fade, 0.0, 1.0);
                if (side == 0) hcos1 = max(hcos1, mix(low1, c, w));
                else hcos0 = max(hcos0, mix(low0, c, w));
            }
        }
        float h1 = acos(clamp(hcos1, -1.0, 1.0)), h0 = -acos(clamp(hcos0, -1.0, 1.0));
        h0 = n + max(h0 - n, -0.5 * PI);
        h1 = n + min(h1 - n, 0.5 * PI);
        float sinN = sin(n);
        float arc0 = cosN + 2.0 * h0 * sinN - cos(2.0 * h0 - n);
        float arc1 = cosN + 2.0 * h1 * sinN - cos(2.0 * h1 - n);
        visibility += projLen * 0.25 * (arc0 + arc1);
    }
    visibility = clamp(visibility / float(u_directions), 0.0, 1.0);
    o_ao = vec4(pow(visibility, u_intensity));
}
