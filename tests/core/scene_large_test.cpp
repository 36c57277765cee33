// Very large inputs load without quadratic slow-downs: a 1M-triangle OBJ grid with a 4k×4k
// texture beside it, against a quarter of that (250k triangles, 2k×2k). Linear work scales by
// 4; the test allows 8 (timing noise on a shared machine) where a quadratic step would give 16.
#include <doctest/doctest.h>

#include <cstdio>
#include <ctime>
#include <fstream>

#include "core/image/image.h"
#include "core/scene/import.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

// An n×n-quad grid (2n² triangles) with uvs, and a size² albedo map named by the .mtl.
fs::path write_grid(const fs::path& dir, int n, int texture_size) {
    fs::create_directories(dir);
    Image img;
    img.width = img.height = texture_size;
    img.channels = 3;
    img.u8.resize(std::size_t(texture_size) * std::size_t(texture_size) * 3);
    for (std::size_t i = 0; i < img.u8.size(); ++i)
        img.u8[i] = std::uint8_t((i * 2654435761u) >> 24);
    save_png(dir / "albedo.png", img);
    std::ofstream mtl(dir / "grid.mtl");
    mtl << "newmtl grid\nKd 1 1 1\nmap_Kd albedo.png\n";
    std::ofstream obj(dir / "grid.obj");
    obj << "mtllib grid.mtl\nusemtl grid\n";
    char line[96];
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            std::snprintf(line, sizeof(line), "v %d %d 0\nvt %.6f %.6f\n", x, y, double(x) / n,
                          double(y) / n);
            obj << line;
        }
    obj << "vn 0 0 1\n";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            std::snprintf(line, sizeof(line), "f %d/%d/1 %d/%d/1 %d/%d/1 %d/%d/1\n", a, a, b, b, c,
                          c, d, d);
            obj << line;
        }
    return dir / "grid.obj";
}

// CPU seconds of this process, not wall time: ctest runs other tests beside this one on a
// 2-core machine, and wall time then measured their load (a ratio of 9.1 once, against the 4 of
// linear scaling).
double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double import_seconds(const fs::path& path, std::size_t expect_triangles) {
    const double t0 = process_cpu_seconds();
    const Scene s = import_scene(path);
    const double sec = process_cpu_seconds() - t0;
    CHECK(s.triangle_count() == expect_triangles);
    REQUIRE(s.materials.size() == 1);
    CHECK(s.materials[0].base_color.valid());
    CHECK(s.textures.at(std::size_t(s.materials[0].base_color.texture)).image.width > 0);
    return sec;
}

}  // namespace

TEST_CASE("large inputs: a 1M-triangle mesh and a 4k texture import in linear time") {
    const fs::path dir = test::temp_dir("large-input");
    const fs::path small = write_grid(dir / "small", 354, 2048);  // 250 632 triangles
    const fs::path large = write_grid(dir / "large", 708, 4096);  // 1 002 528 triangles
    const double t_small = import_seconds(small, 2u * 354u * 354u);
    const double t_large = import_seconds(large, 2u * 708u * 708u);
    MESSAGE("import 250k triangles + 2k² texture: "
            << t_small << " s CPU; 1M triangles + 4k² texture: " << t_large << " s CPU (ratio "
            << t_large / t_small << ")");
    CHECK(t_large < 8.0 * t_small);
    CHECK(t_large < 120.0);
    fs::remove_all(dir);
}
