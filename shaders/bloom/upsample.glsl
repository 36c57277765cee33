// Bloom, up: a 3×3 tent (weights 1 2 1 / 2 4 2 / 1 2 1, over 16) of bilinear taps `radius`
// source texels apart. A normalized filter of the bilinear interpolant: it keeps energy.
#ifndef FACET_BLOOM_UPSAMPLE_GLSL
#define FACET_BLOOM_UPSAMPLE_GLSL

vec3 bloom_tent(sampler2D src, vec2 uv, vec2 texel, float radius) {
    vec2 o = texel * radius;
    vec3 s = texture(src, uv).rgb * 4.0;
    s += (texture(src, uv + vec2(o.x, 0)).rgb + texture(src, uv - vec2(o.x, 0)).rgb +
          texture(src, uv + vec2(0, o.y)).rgb + texture(src, uv - vec2(0, o.y)).rgb) * 2.0;
    s += texture(src, uv + o).rgb + texture(src, uv - o).rgb + texture(src, uv + vec2(o.x, -o.y)).rgb +
         texture(src, uv + vec2(-o.x, o.y)).rgb;
    return s / 16.0;
}

#endif
