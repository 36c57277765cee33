#version 450 core
// GroundShadow: the ground quad from gl_VertexID alone (a 4-vertex triangle strip), a square in
// the plane y = u_ground.y centred on (u_ground.x, u_ground.z) with half-width u_ground.w,
// counter-clockwise seen from above (+Y), so culling hides it from below.
uniform mat4 u_view_proj;
uniform vec4 u_ground;  // centre x, height y, centre z, half-width

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec2 v_local;  // -1..1 across the square

void main() {
    const vec2 corners[4] = vec2[](vec2(-1.0, 1.0), vec2(1.0, 1.0), vec2(-1.0, -1.0), vec2(1.0, -1.0));
    vec2 c = corners[gl_VertexID & 3];
    v_local = c;
    v_world_pos = vec3(u_ground.x + c.x * u_ground.w, u_ground.y, u_ground.z + c.y * u_ground.w);
    gl_Position = u_view_proj * vec4(v_world_pos, 1.0);
}
