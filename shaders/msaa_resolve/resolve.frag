#version 450 core
// MSAAResolve's shader path (used when a blit cannot: source and target formats differ).
// Colour: the mean of the samples. Depth (RESOLVE_DEPTH): the nearest sample, so a resolved depth
// never lies behind every sample of an edge. SINGLE_SAMPLE: a 1-sample source (plain copy).
layout(location = 0) in vec2 v_uv;

#ifdef SINGLE_SAMPLE
uniform sampler2D u_src;
#else
uniform sampler2DMS u_src;
#endif

#ifndef RESOLVE_DEPTH
layout(location = 0) out vec4 o_color;
#endif

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
#ifdef SINGLE_SAMPLE
    vec4 v = texelFetch(u_src, p, 0);
#ifdef RESOLVE_DEPTH
    gl_FragDepth = v.r;
#else
    o_color = v;
#endif
#else
    int n = textureSamples(u_src);
#ifdef RESOLVE_DEPTH
    float d = 1.0;
    for (int i = 0; i < n; ++i) d = min(d, texelFetch(u_src, p, i).r);
    gl_FragDepth = d;
#else
    vec4 sum = vec4(0.0);
    for (int i = 0; i < n; ++i) sum += texelFetch(u_src, p, i);
    o_color = sum / float(n);
#endif
#endif
}
