#version 450 core
// ShadowDepth / PointShadowDepth: scene geometry into a light's depth map (orthographic for a
// directional light, perspective for a spot light or a point light's cube face).
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_uv0;
layout(location = 3) in vec2 a_uv1;
layout(location = 5) in vec4 a_color;  // vertex colour: its alpha multiplies the MASK coverage

uniform mat4 u_light_view_proj;
uniform mat4 u_model;

layout(location = 0) out vec2 v_uv0;
layout(location = 1) out vec2 v_uv1;
layout(location = 2) out float v_alpha;
layout(location = 3) out vec3 v_world;

void main() {
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_alpha = a_color.a;
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    gl_Position = u_light_view_proj * world;
}
