#version 450 core
// Downsample: the mean of each factor × factor block of the source (box reconstruction of a
// supersampled image). Non-finite samples are averaged as they are: the reference must show
// what the shading produced.
layout(location = 0) out vec4 o_color;

uniform sampler2D u_src;
uniform int u_factor;

void main() {
    ivec2 size = textureSize(u_src, 0);
    ivec2 base = ivec2(gl_FragCoord.xy) * u_factor;
    vec4 sum = vec4(0.0);
    for (int y = 0; y < u_factor; ++y)
        for (int x = 0; x < u_factor; ++x)
            sum += texelFetch(u_src, min(base + ivec2(x, y), size - 1), 0);
    o_color = sum / float(u_factor * u_factor);
}
