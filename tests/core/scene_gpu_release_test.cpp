// GpuScene(scene, ReleasePixels): `render` frees each map's decoded pixels once it is on the GPU
// (peak memory), keeps the ones the CPU still reads (MASK base colour: the reference pipeline's
// shadow rays), and the GPU copy holds the same texels as an upload that keeps them.
#include <doctest/doctest.h>

#include "core/scene/default_scene.h"
#include "core/scene/gpu_scene.h"
#include "tests/support/gl_fixture.h"

using namespace facet;

namespace {

TextureData checker(const char* name, std::uint8_t a, std::uint8_t b) {
    TextureData t;
    t.source = name;
    t.image.width = t.image.height = 4;
    t.image.channels = 3;
    for (int i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c)
            t.image.u8.push_back(((i + i / 4) % 2 ? a : b) + std::uint8_t(c));
    return t;
}

std::vector<std::uint8_t> level0(GLuint tex) {
    std::vector<std::uint8_t> px(4 * 4 * 4);
    glGetTextureImage(tex, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
    return px;
}

}  // namespace

TEST_CASE("ReleasePixels frees uploaded maps but the ones the CPU reads, with the same texels on "
          "the GPU") {
    test::GlErrorGuard guard;
    Scene scene = make_default_scene();
    scene.textures = {checker("opaque", 200, 10), checker("mask", 90, 250)};
    REQUIRE(scene.materials.size() >= 2);
    scene.materials[0].base_color.texture = 0;
    scene.materials[1].base_color.texture = 1;
    scene.materials[1].alpha_mode = AlphaMode::Mask;
    CHECK(cpu_textures(scene) == std::vector<bool>{false, true});

    const Scene kept_copy = scene;
    const GpuScene keep(kept_copy);
    const GpuScene released(scene, GpuScene::ReleasePixels{});
    CHECK(scene.textures[0].image.u8.empty());
    CHECK(scene.textures[0].image.u8.capacity() == 0);  // the memory is returned, not just cleared
    CHECK(scene.textures[0].image.width == 4);          // what the map was stays known
    CHECK(scene.textures[1].image.u8 == kept_copy.textures[1].image.u8);
    for (std::size_t i = 0; i < 2; ++i) {
        INFO("texture " << i);
        const auto a = level0(keep.texture(i)), b = level0(released.texture(i));
        CHECK(a == b);
        CHECK(int(a[0]) + int(a[4]) > 0);  // not an empty texture on both sides
    }

    // Uploading the released scene again is refused per map (absent), not a read past the end.
    const GpuScene again(scene);
    CHECK(again.texture_count() == 2);
}
