#pragma once
// An equirectangular radiance image resampled into the faces of a cube map, on the CPU: what
// EnvironmentCubemap uploads into its output for a .hdr file, so the decoded image never becomes
// a GL texture of its own (a bake-only copy outside the plan). The same mapping as
// shaders/ibl/environment.comp's procedural modes use for directions (shaders/ibl/cube.glsl: GL's
// face orientation table) and as a GPU would sample the image: u = longitude (atan(x, −z)),
// v = 0 at +Y; bilinear with u wrapping and v clamped, between the two box-filtered mip levels
// around `lod` (trilinear).
#include <vector>

#include <glm/glm.hpp>

#include "core/image/image.h"

namespace facet::passes {

// The direction through the centre of texel (x, y) of cube face `face` (0..5: +X −X +Y −Y +Z
// −Z) of an n × n face, normalised (cube.glsl's ibl_cube_dir).
glm::vec3 cube_texel_direction(int face, int x, int y, int n);

// The equirect's level of detail whose texels match an n-texel face: four faces span its width.
float equirect_lod(int equirect_width, int face_size);

class EquirectSampler {
public:
    // `image`: RGBA float (load_image(path, 4) of a .hdr). Builds the mip levels `lod` needs.
    EquirectSampler(const Image& image, float lod);
    // Radiance in direction `d` (unit length), RGB.
    glm::vec3 sample(const glm::vec3& d) const;

private:
    struct Level {
        int width = 0, height = 0;
        std::vector<glm::vec3> texels;
    };
    glm::vec3 bilinear(const Level& level, float u, float v) const;
    std::vector<Level> levels_;
    float lod_ = 0.0f;
};

// Face `face` of an n × n cube from `sampler`, × intensity, as RGBA floats (alpha 1), row-major
// from texel (0, 0): what glTextureSubImage3D uploads into layer `face` of the output.
std::vector<float> equirect_face(const EquirectSampler& sampler, int face, int n, float intensity);

}  // namespace facet::passes
