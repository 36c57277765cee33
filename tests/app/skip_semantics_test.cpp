// A test that cannot find its shared asset is a skip, never a pass: run one of test_core's
// asset tests against an empty assets folder and check what ctest would see (exit code 77, its
// SKIP_RETURN_CODE, and the case named as skipped), and that FACET_REQUIRE_ASSETS=1 — what CI
// sets — turns the same run into a failure naming the file.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "tests/support/gl_fixture.h"

namespace fs = std::filesystem;

namespace {

struct Run {
    int code = -1;
    std::string out;
};

Run run_shell(const std::string& command) {
    Run r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), int(buf.size()), pipe))
        r.out += buf.data();
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string asset_test_command(const fs::path& assets, bool require) {
    const fs::path binary = fs::path(FACET_TEST_BIN_DIR) / "test_core";
    return std::string(require ? "FACET_REQUIRE_ASSETS=1" : "FACET_REQUIRE_ASSETS=0") +
           " FACET_ASSETS='" + assets.string() + "' '" + binary.string() +
           "' '-tc=import DamagedHelmet*'";
}

}  // namespace

TEST_CASE(
    "a missing shared asset makes its test case skip (exit 77), or fail when assets are required") {
    const fs::path empty = facet::test::temp_dir("empty-assets");
    const fs::path binary = fs::path(FACET_TEST_BIN_DIR) / "test_core";
    REQUIRE_MESSAGE(fs::exists(binary), binary.string() << " is not built");

    const Run skipped = run_shell(asset_test_command(empty, false));
    INFO(skipped.out);
    CHECK(skipped.code == 77);
    CHECK(skipped.out.find(
              "SKIPPED: shared asset 'damaged_helmet/glTF/DamagedHelmet.gltf' not found") !=
          std::string::npos);
    // Both forms of the helmet are looked for (the loop goes on past the first missing one).
    CHECK(skipped.out.find("'damaged_helmet/glTF-Binary/DamagedHelmet.glb' not found") !=
          std::string::npos);
    CHECK(skipped.out.find("1 test case(s) SKIPPED (not passed)") != std::string::npos);
    CHECK(skipped.out.find("import DamagedHelmet (.gltf and .glb): full glTF PBR set") !=
          std::string::npos);

    const Run required = run_shell(asset_test_command(empty, true));
    INFO(required.out);
    CHECK(required.code == 1);
    CHECK(required.out.find("shared asset 'damaged_helmet/glTF/DamagedHelmet.gltf' is required "
                            "(FACET_REQUIRE_ASSETS=1)") != std::string::npos);
    CHECK(required.out.find("SKIPPED") == std::string::npos);
}

TEST_CASE("with the assets present the same test case runs and passes") {
    if (facet::test::asset_or_skip("damaged_helmet/glTF/DamagedHelmet.gltf").empty()) return;
    const Run ran = run_shell(asset_test_command(facet::test::assets_dir(), true));
    INFO(ran.out);
    CHECK(ran.code == 0);
    CHECK(ran.out.find("SKIPPED") == std::string::npos);
}
