#version 450 core
// DiffuseIrradiance: E(n)/π for each output direction n, by summing every texel of a small mip
// of the environment (exact texel solid angles) weighted by max(0, n·l). Stored normalized by
// the weights' own sum (≈ π), so a uniform environment L gives exactly L: diffuse = c_diff × this.
#include "ibl/cube.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
uniform samplerCube u_env;  // the environment and its mip chain
layout(rgba16f) uniform writeonly image2DArray u_out;
uniform int u_size;
uniform int u_src_size;  // size of the mip read
uniform float u_src_lod;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size) return;
    vec3 n = ibl_cube_dir(id.z, vec2(id.xy), u_size);
    vec3 sum = vec3(0.0);
    float wsum = 0.0;
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < u_src_size; ++y)
            for (int x = 0; x < u_src_size; ++x) {
                vec3 l = ibl_cube_dir(face, vec2(x, y), u_src_size);
                float w = max(dot(n, l), 0.0) * ibl_texel_solid_angle(vec2(x, y), u_src_size);
                if (w <= 0.0) continue;
                sum += textureLod(u_env, l, u_src_lod).rgb * w;
                wsum += w;
            }
    imageStore(u_out, id, vec4(sum / max(wsum, 1e-8), 1.0));
}
