#version 450 core
// SpecularPrefilter, one roughness level (layers 6·level .. 6·level+5 of the target): the
// split-sum's first factor, ∫ L(l) D(h) (n·l) / ∫ D(h) (n·l) with n = v = r, by GGX importance
// sampling (Hammersley) with filtered importance sampling (Křivánek & Colbert: each sample reads
// the environment mip whose texel matches the sample's solid angle, which removes most noise).
// Weights are normalized, so a uniform environment gives exactly its value at every roughness.
#include "ibl/cube.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform samplerCube u_env;  // mipmapped copy of the environment
layout(binding = 0, rgba16f) uniform writeonly image2DArray u_out;
layout(location = 0) uniform int u_size;
layout(location = 1) uniform int u_level;
layout(location = 2) uniform float u_roughness;  // perceptual
layout(location = 3) uniform int u_samples;
layout(location = 4) uniform int u_src_size;     // environment base size
layout(location = 5) uniform float u_src_max_lod;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= u_size || id.y >= u_size) return;
    vec3 n = ibl_cube_dir(id.z, vec2(id.xy), u_size);
    vec3 c;
    if (u_roughness <= 0.0) {
        // A mirror: the environment itself, at the mip matching this target's resolution.
        c = textureLod(u_env, n, max(0.0, log2(float(u_src_size) / float(u_size)))).rgb;
    } else {
        float alpha = max(u_roughness * u_roughness, 1e-4);
        float a2 = alpha * alpha;
        mat3 frame = ibl_frame(n);
        float texel_sa = 4.0 * IBL_PI / (6.0 * float(u_src_size) * float(u_src_size));
        vec3 sum = vec3(0.0);
        float wsum = 0.0;
        uint count = uint(u_samples);
        for (uint i = 0u; i < count; ++i) {
            vec3 h = frame * ibl_ggx_half(ibl_hammersley(i, count), alpha);
            vec3 l = 2.0 * dot(n, h) * h - n;
            float ndotl = dot(n, l);
            if (ndotl <= 0.0) continue;
            float ndoth = max(dot(n, h), 0.0);
            float f = ndoth * ndoth * (a2 - 1.0) + 1.0;
            float D = a2 / (IBL_PI * f * f);
            float pdf = D * 0.25;  // D(h)(n·h) / (4 v·h) with v = n
            float sample_sa = 1.0 / (float(count) * pdf + 1e-6);
            float lod = clamp(0.5 * log2(sample_sa / texel_sa) + 1.0, 0.0, u_src_max_lod);
            sum += textureLod(u_env, l, lod).rgb * ndotl;
            wsum += ndotl;
        }
        c = sum / max(wsum, 1e-8);
    }
    imageStore(u_out, ivec3(id.xy, id.z + 6 * u_level), vec4(c, 1.0));
}
