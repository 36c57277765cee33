#version 450 core
// The vertex shader of every pass that draws the scene with materials (PBRForward, DebugView).
// Attribute locations follow core/scene/gpu_scene.h: 0 position, 1 normal, 2 uv0, 3 uv1,
// 4 tangent (xyz + handedness in w), 5 vertex colour (constant white for meshes without): the
// vertex-format contract, the one place numbers stay (with the outputs, the varyings' contract).
// The uniforms are looked up by name (passes/bound_program.h).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv0;
layout(location = 3) in vec2 a_uv1;
layout(location = 4) in vec4 a_tangent;
layout(location = 5) in vec4 a_color;

uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;  // world xyz, w = handedness (mirroring folded in)
layout(location = 3) out vec2 v_uv0;
layout(location = 4) out vec2 v_uv1;
layout(location = 5) out vec4 v_color;  // linear, multiplies the base colour (alpha too)

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world_pos = world.xyz;
    v_normal = u_normal_matrix * a_normal;
    // A mirroring transform flips the bitangent's orientation relative to N × T.
    float mirror = determinant(mat3(u_model)) < 0.0 ? -1.0 : 1.0;
    v_tangent = vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w * mirror);
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_color = a_color;
    gl_Position = u_view_proj * world;
}
