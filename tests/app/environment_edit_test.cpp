// The panel's Environment section as desc edits: the file (or sky) reaches every
// EnvironmentCubemap pass, intensity and rotation move the lighting and the background together,
// and an unusable environment leaves the pipeline as it was.
#include <doctest/doctest.h>

#include "app/desc_edit.h"
#include "app/environment_edit.h"
#include "graph/pipeline_desc.h"
#include "tests/app/app_test_support.h"

using namespace facet;

namespace {
graph::PipelineDesc load(const char* name) {
    std::vector<graph::Diagnostic> diags;
    auto d = graph::load_pipeline((test::source_root() / "pipelines" / name).string(), diags);
    REQUIRE(d);
    return *d;
}
nlohmann::json param(const graph::PipelineDesc& d, const char* pass, const char* name) {
    const int i = app::find_pass(d, pass);
    REQUIRE(i >= 0);
    const auto& params = d.passes[std::size_t(i)].params;
    const auto it = params.find(name);
    return it == params.end() ? nlohmann::json() : it->second.value;
}
}  // namespace

TEST_CASE("environment settings: forward_ibl.json has one, forward.json none") {
    const auto s = app::environment_settings(load("forward_ibl.json"));
    CHECK(s.available);
    CHECK(s.env == "sky");  // file "" → the procedural default
    CHECK(s.intensity == 1.0f);
    CHECK(s.rotation == 0.0f);
    CHECK_FALSE(app::environment_settings(load("forward.json")).available);
}

TEST_CASE("intensity and rotation move PBRForward and Skybox together") {
    auto d = load("forward_ibl.json");
    app::set_environment_intensity(d, 2.5f);
    app::set_environment_rotation(d, -90.0f);
    CHECK(param(d, "forward", "ibl_intensity") == 2.5);
    CHECK(param(d, "skybox", "intensity") == 2.5);
    CHECK(param(d, "forward", "ibl_rotation") == -90.0);
    CHECK(param(d, "skybox", "rotation") == -90.0);
    const auto s = app::environment_settings(d);
    CHECK(s.intensity == 2.5f);
    CHECK(s.rotation == -90.0f);
}

TEST_CASE("set_environment: a file, the sky, and refusals that leave the pipeline unchanged") {
    auto d = load("forward_ibl.json");
    std::string message;
    const auto dir = test::temp_dir("app-env-edit");
    const auto hdr = dir / "tiny.hdr";
    test::write_text(hdr, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\x80\x80\x80\x81");
    REQUIRE(app::set_environment(d, hdr.string(), message));
    CHECK(param(d, "environment", "file") == hdr.string());
    CHECK(app::environment_settings(d).env == hdr.string());
    CHECK(d.passes[std::size_t(app::find_pass(d, "environment"))].params["file"].loc.pointer ==
          "/passes/0/params/file");

    REQUIRE(app::set_environment(d, "uniform", message));
    CHECK(param(d, "environment", "file") == "");
    CHECK(param(d, "environment", "procedural") == "uniform");

    const auto before = graph::to_json(d);
    CHECK_FALSE(app::set_environment(d, (dir / "missing.hdr").string(), message));
    CHECK(message.find("no such file") != std::string::npos);
    CHECK(graph::to_json(d) == before);

    auto plain = load("forward.json");
    CHECK_FALSE(app::set_environment(plain, "sky", message));
    CHECK(message.find("has no EnvironmentCubemap pass") != std::string::npos);

    CHECK(app::is_environment_path("a/b/Venice.HDR"));
    CHECK_FALSE(app::is_environment_path("albedo.png"));
}
