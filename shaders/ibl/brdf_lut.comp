#version 450 core
// BRDFLut: the split-sum's second factor for the BRDF of common/brdf.glsl (GGX, Smith
// height-correlated visibility, Schlick Fresnel): ∫ f·(n·l) = F0·A + B, with x = n·v and
// y = perceptual roughness on a grid that includes both ends (texel i ↔ i / (size − 1), so
// roughness 1 and n·v 1 are stored exactly; ibl_brdf_lut() remaps the lookup). Importance-sampled
// with Hammersley points.
#include "ibl/cube.glsl"
#include "common/brdf.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rg16f) uniform writeonly image2D u_out;
uniform int u_size;
uniform int u_samples;

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= u_size || id.y >= u_size) return;
    float ndotv = max(float(id.x) / float(u_size - 1), BRDF_MIN_NDOTV);
    float roughness = float(id.y) / float(u_size - 1);
    float alpha = brdf_alpha(roughness);
    vec3 v = vec3(sqrt(1.0 - ndotv * ndotv), 0.0, ndotv);
    float A = 0.0, B = 0.0;
    uint count = uint(u_samples);
    for (uint i = 0u; i < count; ++i) {
        vec3 h = ibl_ggx_half(ibl_hammersley(i, count), alpha);
        float vdoth = dot(v, h);
        vec3 l = 2.0 * vdoth * h - v;
        float ndotl = l.z;
        if (ndotl <= 0.0 || vdoth <= 0.0) continue;
        float ndoth = max(h.z, 1e-6);
        // f·(n·l)/pdf with pdf(l) = D (n·h) / (4 v·h): D cancels.
        float vis = brdf_V_SmithGGXCorrelated(ndotl, ndotv, alpha);
        float g = vis * ndotl * 4.0 * vdoth / ndoth;
        float fc = pow(1.0 - vdoth, 5.0);
        A += (1.0 - fc) * g;
        B += fc * g;
    }
    imageStore(u_out, id, vec4(A / float(count), B / float(count), 0.0, 0.0));
}
