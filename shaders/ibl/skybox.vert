#version 450 core
// One triangle covering the viewport at the far plane (depth 1): with GL_LEQUAL it only lands
// where the forward pass left the cleared depth. v_ndc is the clip-space xy.
layout(location = 0) out vec2 v_ndc;

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    v_ndc = p;
    gl_Position = vec4(p, 1.0, 1.0);
}
