#version 450 core
// SpecularPrefilter, one roughness level (a mip level of the target, bound as its image): the
// split-sum's first factor, ∫ L(l) D(h) (n·l) / ∫ D(h) (n·l) with n = v = r, by GGX importance
// sampling (Hammersley) with filtered importance sampling (Křivánek & Colbert: each sample reads
// the environment mip whose texel matches the sample's solid angle, which removes most noise).
// Weights are normalized, so a uniform environment gives exactly its value at every roughness.
// With IBL_CHARLIE (SheenPrefilter) the half vectors follow KHR_materials_sheen's Charlie
// distribution instead (sin θ = ξ^(α/(2α+1)): pdf D(h)·(n·h)), as the Khronos Sample Renderer's
// ibl_filtering.frag draws them: its sheen cube, one level per sheen roughness.
#include "ibl/cube.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
uniform samplerCube u_env;  // the environment and its mip chain
layout(rgba16f) uniform writeonly image2DArray u_out;  // one level, 6 faces
uniform int u_size;  // this level's face edge
uniform float u_roughness;  // perceptual
uniform int u_samples;
uniform int u_src_size;     // environment base size
uniform float u_src_max_lod;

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
#ifdef IBL_CHARLIE
        float inv_a = 1.0 / alpha;
#endif
        mat3 frame = ibl_frame(n);
        float texel_sa = 4.0 * IBL_PI / (6.0 * float(u_src_size) * float(u_src_size));
        vec3 sum = vec3(0.0);
        float wsum = 0.0;
        uint count = uint(u_samples);
        for (uint i = 0u; i < count; ++i) {
#ifdef IBL_CHARLIE
            vec2 xi = ibl_hammersley(i, count);
            float sin_t = pow(xi.y, alpha / (2.0 * alpha + 1.0));
            float cos_t = sqrt(max(0.0, 1.0 - sin_t * sin_t));
            float phi = 2.0 * IBL_PI * xi.x;
            vec3 h = frame * vec3(sin_t * cos(phi), sin_t * sin(phi), cos_t);
#else
            vec3 h = frame * ibl_ggx_half(ibl_hammersley(i, count), alpha);
#endif
            vec3 l = 2.0 * dot(n, h) * h - n;
            float ndotl = dot(n, l);
            if (ndotl <= 0.0) continue;
            float ndoth = max(dot(n, h), 0.0);
#ifdef IBL_CHARLIE
            // Charlie's D is 0 at h = n (ξ = 0): that sample reads the coarsest mip, as there.
            float D = (2.0 + inv_a) * pow(max(1.0 - ndoth * ndoth, 0.0), 0.5 * inv_a) / (2.0 * IBL_PI);
#else
            float f = ndoth * ndoth * (a2 - 1.0) + 1.0;
            float D = a2 / (IBL_PI * f * f);
#endif
            float pdf = D * 0.25;  // D(h)(n·h) / (4 v·h) with v = n
            float sample_sa = 1.0 / (float(count) * pdf + 1e-6);
            float lod = clamp(0.5 * log2(sample_sa / texel_sa) + 1.0, 0.0, u_src_max_lod);
            sum += textureLod(u_env, l, lod).rgb * ndotl;
            wsum += ndotl;
        }
        c = sum / max(wsum, 1e-8);
    }
    imageStore(u_out, id, vec4(c, 1.0));
}
