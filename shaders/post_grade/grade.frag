#version 450 core
// PostGrade: the display-space post filters, fused into one pass. Each filter is compiled in
// only when its POST_* define is set (passes/post_grade.cpp sets it when the filter's params are
// away from identity), so a filter that is off costs nothing and all-off is a plain copy.
// Input and output are display-encoded (after Tonemap): grading, like Sketchfab's, works on
// the values the viewer sees; luma is Rec.709 on those encoded values (Y').
layout(location = 0) out vec4 o_color;

uniform sampler2D u_src;
uniform float u_brightness;
uniform float u_contrast;
uniform float u_saturation;
uniform vec3 u_lift;
uniform vec3 u_gamma;
uniform vec3 u_gain;
uniform float u_sharpen;
uniform float u_aberration;
uniform float u_vignette;
uniform float u_vignette_radius;
uniform float u_vignette_softness;
uniform float u_grain;
uniform uint u_frame;

const vec3 kRec709 = vec3(0.2126, 0.7152, 0.0722);

// PCG hash (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering"): uniform 32-bit output.
uint pcg(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_src, 0);
    vec4 src = texelFetch(u_src, px, 0);
    vec3 c = src.rgb;

#ifdef POST_ABERRATION
    // Lateral chromatic aberration: red scaled outwards from the centre, blue inwards, by
    // u_aberration × the distance from the centre (a fraction of it: 0.01 = 1 %).
    vec2 uv = (vec2(px) + 0.5) / vec2(size);
    vec2 d = uv - 0.5;
    c.r = texture(u_src, 0.5 + d * (1.0 + u_aberration)).r;
    c.b = texture(u_src, 0.5 + d * (1.0 - u_aberration)).b;
#endif

#ifdef POST_SHARPEN
    // Unsharp mask with the 4-neighbour Laplacian (edges clamp): zero on a flat image.
    vec3 n = texelFetch(u_src, clamp(px + ivec2(0, 1), ivec2(0), size - 1), 0).rgb;
    vec3 s = texelFetch(u_src, clamp(px - ivec2(0, 1), ivec2(0), size - 1), 0).rgb;
    vec3 e = texelFetch(u_src, clamp(px + ivec2(1, 0), ivec2(0), size - 1), 0).rgb;
    vec3 w = texelFetch(u_src, clamp(px - ivec2(1, 0), ivec2(0), size - 1), 0).rgb;
    c += u_sharpen * (4.0 * src.rgb - n - s - e - w) * 0.25;
#endif

#ifdef POST_GRADE
    c += u_brightness;
    c = (c - 0.5) * u_contrast + 0.5;
    float luma = dot(c, kRec709);
    c = mix(vec3(luma), c, u_saturation);
    // Lift-gamma-gain (the colour corrector's three wheels: shadows, midtones, highlights):
    // lift raises black towards 1 - (1 - lift), gain scales white, gamma bends the middle.
    c = clamp(c, 0.0, 1.0);
    c = u_gain * (c + u_lift * (1.0 - c));
    c = pow(max(c, 0.0), 1.0 / u_gamma);
#endif

#ifdef POST_VIGNETTE
    // Darkening by the distance from the centre in pixels over the half-diagonal: a circle,
    // whatever the aspect ratio (radially symmetric).
    float r = length(vec2(px) + 0.5 - 0.5 * vec2(size)) / (0.5 * length(vec2(size)));
    c *= 1.0 - u_vignette * smoothstep(u_vignette_radius, u_vignette_radius + u_vignette_softness, r);
#endif

#ifdef POST_GRAIN
    // Monochrome grain, zero mean, standard deviation u_grain: a uniform variate on
    // [-0.5, 0.5) scaled by sqrt(12), new for every pixel and every frame.
    uint h = pcg(uint(px.x) + pcg(uint(px.y) + pcg(u_frame)));
    float u = float(h >> 8u) * (1.0 / 16777216.0) - 0.5;
    c += u_grain * 3.4641016 * u;
#endif

    o_color = vec4(clamp(c, 0.0, 1.0), src.a);
}
