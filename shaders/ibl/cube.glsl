// Cube-map helpers for the IBL compute shaders: the direction through a texel of a face (GL's
// face orientation table, so what imageStore writes at (x, y, face) is what a samplerCube
// returns in that direction), texel solid angles, Hammersley points and GGX half vectors.
#ifndef FACET_IBL_CUBE_GLSL
#define FACET_IBL_CUBE_GLSL

const float IBL_PI = 3.14159265358979323846;

// Face coordinates in [-1, 1] of texel centre (x, y) of an n × n face.
vec2 ibl_face_coord(vec2 texel, int n) { return (texel + 0.5) / float(n) * 2.0 - 1.0; }

vec3 ibl_cube_dir(int face, vec2 texel, int n) {
    vec2 c = ibl_face_coord(texel, n);
    float sc = c.x, tc = c.y;
    vec3 d;
    if (face == 0) d = vec3(1.0, -tc, -sc);
    else if (face == 1) d = vec3(-1.0, -tc, sc);
    else if (face == 2) d = vec3(sc, 1.0, tc);
    else if (face == 3) d = vec3(sc, -1.0, -tc);
    else if (face == 4) d = vec3(sc, -tc, 1.0);
    else d = vec3(-sc, -tc, -1.0);
    return normalize(d);
}

// Exact solid angle of a texel (the integral of the projected area element over it).
float ibl_area_element(float x, float y) { return atan(x * y, sqrt(x * x + y * y + 1.0)); }
float ibl_texel_solid_angle(vec2 texel, int n) {
    vec2 c = ibl_face_coord(texel, n);
    float h = 1.0 / float(n);
    return ibl_area_element(c.x - h, c.y - h) - ibl_area_element(c.x - h, c.y + h) -
           ibl_area_element(c.x + h, c.y - h) + ibl_area_element(c.x + h, c.y + h);
}

vec2 ibl_hammersley(uint i, uint n) {
    return vec2(float(i) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// A GGX-distributed half vector around +Z (pdf D(h)·(n·h)), α = roughness².
vec3 ibl_ggx_half(vec2 xi, float alpha) {
    float a2 = alpha * alpha;
    float phi = 2.0 * IBL_PI * xi.x;
    float cos_t = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
    float sin_t = sqrt(max(0.0, 1.0 - cos_t * cos_t));
    return vec3(sin_t * cos(phi), sin_t * sin(phi), cos_t);
}

// An orthonormal frame with N as its third column.
mat3 ibl_frame(vec3 N) {
    vec3 up = abs(N.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, N));
    return mat3(t, cross(N, t), N);
}

#endif
