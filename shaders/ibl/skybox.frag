#version 450 core
// Skybox: the environment in the view direction (sharp, or the prefiltered map at a blur
// roughness), or a solid colour, × intensity, behind everything the forward pass drew.
#include "ibl/ibl_sample.glsl"

layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 o_color;

uniform mat4 u_inv_proj;
uniform mat3 u_inv_view_rot;  // view space → world (rotation only)
uniform int u_mode;           // 0 sharp environment, 1 blurred, 2 colour
uniform vec3 u_color;
uniform float u_blur;

void main() {
    vec4 p = u_inv_proj * vec4(v_ndc, 1.0, 1.0);
    vec3 dir = normalize(u_inv_view_rot * (p.xyz / p.w));
    vec3 c;
    if (u_mode == 0) c = textureLod(u_ibl_environment, ibl_rotate(dir), 0.0).rgb;
    else if (u_mode == 1) c = ibl_prefiltered(ibl_rotate(dir), u_blur);
    else c = u_color;
    o_color = vec4(u_mode == 2 ? c : c * u_ibl_intensity, 1.0);
}
