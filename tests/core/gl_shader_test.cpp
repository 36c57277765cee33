// Shader loading: #include (relative to the including file, then the shader root), injected
// defines, and compile errors that name the real file and line.
#include <cstdlib>
#include <fstream>

#include <doctest/doctest.h>

#include "core/gl/shader.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

const char* kVert = R"(#version 450 core
void main() { gl_Position = vec4(float(gl_VertexID), 0.0, 0.0, 1.0); }
)";

// Sets $FACET_ROOT for the scope of a test.
struct RootOverride {
    std::string saved;
    bool had = false;
    explicit RootOverride(const fs::path& root) {
        if (const char* v = std::getenv("FACET_ROOT")) {
            saved = v;
            had = true;
        }
        setenv("FACET_ROOT", root.c_str(), 1);
    }
    ~RootOverride() {
        if (had)
            setenv("FACET_ROOT", saved.c_str(), 1);
        else
            unsetenv("FACET_ROOT");
    }
};

}  // namespace

TEST_CASE("preprocess: includes are expanded once per #pragma once, defines follow #version") {
    const fs::path root = test::temp_dir("shader-pre");
    RootOverride env(root);
    write(root / "shaders/common/math.glsl",
          "#pragma once\nfloat twice(float x) { return 2.0 * x; }\n");
    write(root / "shaders/pass/local.glsl",
          "#include \"common/math.glsl\"\nfloat local_value = twice(1.0);\n");
    write(root / "shaders/pass/main.frag", "// leading comment\n#version 450 core\n#include "
                                           "\"local.glsl\"\n#include \"common/math.glsl\"\n"
                                           "out vec4 o;\nvoid main() { o = vec4(FOO); }\n");
    CHECK(gl::shader_root() == root / "shaders");

    const auto src = gl::preprocess_shader("pass/main.frag", {"FOO 1.5", "BAR=2", "BAZ"});
    REQUIRE(src.files.size() == 3);
    CHECK(src.files[0].filename() == "main.frag");
    CHECK(src.files[1].filename() == "local.glsl");
    CHECK(src.files[2].filename() == "math.glsl");
    const std::string& t = src.text;
    CHECK(t.find("// leading comment\n#version 450 core\n#define FOO 1.5\n#define BAR 2\n#define "
                 "BAZ\n#line 3 0\n") == 0);
    CHECK(t.find("#line 1 1\n#line 1 2\n\nfloat twice") != std::string::npos);
    CHECK(t.find("#line 2 1\nfloat local_value") != std::string::npos);
    // math.glsl is included once only, although main.frag includes it again.
    CHECK(t.find("float twice") == t.rfind("float twice"));
    CHECK(t.find("#line 4 0\n") != std::string::npos);
}

TEST_CASE("a compile error names the included file and its line") {
    test::GlErrorGuard guard;
    const fs::path root = test::temp_dir("shader-err");
    RootOverride env(root);
    write(root / "shaders/v.vert", kVert);
    write(root / "shaders/lib/helpers.glsl",
          "float ok_fn() { return 1.0; }\n\nfloat bad_fn() { return undefined_thing; }\n");
    write(root / "shaders/f.frag", "#version 450 core\n#include \"lib/helpers.glsl\"\nout vec4 "
                                   "o;\nvoid main() { o = vec4(ok_fn()); }\n");
    try {
        gl::build_program(
            {"test/err", {{GL_VERTEX_SHADER, "v.vert"}, {GL_FRAGMENT_SHADER, "f.frag"}}, {"X 1"}});
        FAIL("expected a ShaderError");
    } catch (const gl::ShaderError& e) {
        const std::string what = e.what();
        MESSAGE(what);
        CHECK(what.find("shaders/lib/helpers.glsl:3") != std::string::npos);
        CHECK(what.find("undefined_thing") != std::string::npos);
        CHECK(what.find("test/err") != std::string::npos);
    }
}

TEST_CASE("an error in the top file after an include and defines still names the right line") {
    test::GlErrorGuard guard;
    const fs::path root = test::temp_dir("shader-err2");
    RootOverride env(root);
    write(root / "shaders/v.vert", kVert);
    write(root / "shaders/inc.glsl", "float a = 1.0;\nfloat b = 2.0;\nfloat c = 3.0;\n");
    write(root / "shaders/f.frag", "#version 450 core\n#include \"inc.glsl\"\nout vec4 o;\nvoid "
                                   "main() {\n    o = vec4(a + nope);\n}\n");
    std::vector<fs::path> read;
    try {
        gl::build_program({"test/err2",
                           {{GL_VERTEX_SHADER, "v.vert"}, {GL_FRAGMENT_SHADER, "f.frag"}},
                           {"A", "B 2"}},
                          &read);
        FAIL("expected a ShaderError");
    } catch (const gl::ShaderError& e) {
        CHECK(std::string(e.what()).find("shaders/f.frag:5") != std::string::npos);
    }
    CHECK(read.size() == 3);  // v.vert, f.frag, inc.glsl
}

TEST_CASE("a program builds from absolute paths, defines reach the code, and it is labelled") {
    test::GlErrorGuard guard;
    const fs::path dir = test::temp_dir("shader-ok");
    write(dir / "v.vert", kVert);
    write(dir / "f.frag", "#version 450 core\nout vec4 o;\nvoid main() { o = vec4(VALUE); }\n");
    std::vector<fs::path> read;
    gl::Program p = gl::build_program(
        {"test/ok",
         {{GL_VERTEX_SHADER, dir / "v.vert"}, {GL_FRAGMENT_SHADER, dir / "f.frag"}},
         {"VALUE 0.5"}},
        &read);
    REQUIRE(p);
    CHECK(read.size() == 2);
    char label[64] = {};
    GLsizei len = 0;
    glGetObjectLabel(GL_PROGRAM, p.id(), sizeof label, &len, label);
    CHECK(std::string(label, std::size_t(len)) == "test/ok");
}

TEST_CASE("include problems are ShaderErrors naming the file and line") {
    const fs::path root = test::temp_dir("shader-inc");
    RootOverride env(root);
    write(root / "shaders/missing.frag", "#version 450 core\n\n#include \"nowhere.glsl\"\n");
    CHECK_THROWS_WITH_AS(
        gl::preprocess_shader("missing.frag", {}),
        doctest::Contains("shaders/missing.frag:3: error: cannot find #include \"nowhere.glsl\""),
        gl::ShaderError);
    write(root / "shaders/a.glsl", "#include \"b.glsl\"\n");
    write(root / "shaders/b.glsl", "\n#include \"a.glsl\"\n");
    write(root / "shaders/cycle.frag", "#version 450 core\n#include \"a.glsl\"\n");
    CHECK_THROWS_WITH_AS(gl::preprocess_shader("cycle.frag", {}),
                         doctest::Contains("shaders/b.glsl:2: error: #include cycle"),
                         gl::ShaderError);
    write(root / "shaders/nover.frag", "void main() {}\n");
    CHECK_THROWS_WITH_AS(gl::preprocess_shader("nover.frag", {}),
                         doctest::Contains("missing #version"), gl::ShaderError);
    CHECK_THROWS_WITH_AS(gl::preprocess_shader("absent.frag", {}), doctest::Contains("cannot read"),
                         gl::ShaderError);
}
