// Every program a built-in pass builds (each define variant) is preprocessed exactly as the
// loader does it and checked offline by glslangValidator (compile + link), and every file
// under shaders/ is reached by some program. Needs no GL context.
#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include <doctest/doctest.h>

#include "core/gl/shader.h"
#include "passes/registry.h"
#include "tests/support/gl_fixture.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {

struct RunResult {
    int status = -1;
    std::string output;
};

RunResult run_command(const std::string& cmd) {
    RunResult r;
    FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), int(buf.size()), p))
        r.output += buf.data();
    r.status = ::pclose(p);
    return r;
}

bool have_glslang() {
    return run_command("glslangValidator --version").status == 0;
}

const char* stage_extension(GLenum stage) {
    switch (stage) {
    case GL_VERTEX_SHADER:
        return "vert";
    case GL_FRAGMENT_SHADER:
        return "frag";
    case GL_GEOMETRY_SHADER:
        return "geom";
    case GL_COMPUTE_SHADER:
        return "comp";
    case GL_TESS_CONTROL_SHADER:
        return "tesc";
    case GL_TESS_EVALUATION_SHADER:
        return "tese";
    default:
        return "glsl";
    }
}

std::string sanitize(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

// glslang reports "ERROR: <source>:<line>: ..." with the source numbers of our #line
// directives; turn them back into file names.
std::string map_glslang_log(const std::string& log, const std::vector<fs::path>& files) {
    static const std::regex re(R"((ERROR|WARNING): (\d+):(\d+):)");
    std::string out;
    std::smatch m;
    std::string rest = log;
    while (std::regex_search(rest, m, re)) {
        out += m.prefix().str();
        const auto idx = std::size_t(std::stoul(m[2].str()));
        const std::string name =
            idx < files.size() ? files[idx].string() : "<source " + m[2].str() + ">";
        // The loader numbers file i's line n as i * 100000 + n (core/gl/shader.h).
        const long line = std::stol(m[3].str()) % 100000;
        out += m[1].str() + ": " + name + ":" + std::to_string(line) + ":";
        rest = m.suffix().str();
    }
    return out + rest;
}

}  // namespace

TEST_CASE("glslangValidator accepts every program of every built-in pass") {
    REQUIRE_MESSAGE(have_glslang(),
                    "glslangValidator not found (Debian: apt-get install glslang-tools; "
                    "scripts/install-deps.sh installs it)");
    const auto programs = passes::builtin_programs();
    REQUIRE(!programs.empty());
    const fs::path dir = test::temp_dir("glslang");
    int checked = 0;
    for (const auto& prog : programs) {
        CAPTURE(prog.pass_type);
        CAPTURE(prog.desc.label);
        std::string link_cmd = "glslangValidator -l";
        bool stages_ok = true;
        for (const auto& stage : prog.desc.stages) {
            gl::PreprocessedSource src;
            try {
                src = gl::preprocess_shader(stage.path, prog.desc.defines);
            } catch (const std::exception& e) {
                FAIL_CHECK("preprocessing " << stage.path << ": " << std::string(e.what()));
                stages_ok = false;
                continue;
            }
            const fs::path out =
                dir / (sanitize(prog.desc.label) + "." + stage_extension(stage.stage));
            std::ofstream(out) << src.text;
            link_cmd += " '" + out.string() + "'";
            const RunResult r = run_command("glslangValidator '" + out.string() + "'");
            CHECK_MESSAGE(r.status == 0,
                          "glslangValidator: " << stage.path.string() << " in " << prog.desc.label
                                               << ":\n"
                                               << map_glslang_log(r.output, src.files));
            stages_ok = stages_ok && r.status == 0;
        }
        if (stages_ok) {
            const RunResult r = run_command(link_cmd);
            CHECK_MESSAGE(r.status == 0, "glslangValidator link of " << prog.desc.label << ":\n"
                                                                     << r.output);
        }
        ++checked;
    }
    MESSAGE(checked << " programs checked");
}

TEST_CASE("every file under shaders/ belongs to some program") {
    std::set<fs::path> reached;
    for (const auto& prog : passes::builtin_programs())
        for (const auto& stage : prog.desc.stages) {
            try {
                for (const auto& f : gl::preprocess_shader(stage.path, prog.desc.defines).files)
                    reached.insert(fs::weakly_canonical(f));
            } catch (const std::exception& e) {
                FAIL_CHECK(stage.path << ": " << std::string(e.what()));
            }
        }
    const fs::path root = gl::shader_root();
    REQUIRE(fs::is_directory(root));
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        const auto ext = entry.path().extension().string();
        if (ext != ".glsl" && ext != ".vert" && ext != ".frag" && ext != ".geom" && ext != ".comp")
            continue;
        ++files;
        CHECK_MESSAGE(reached.count(fs::weakly_canonical(entry.path())) == 1,
                      fs::relative(entry.path(), root).string() << " is used by no program");
    }
    CHECK(files > 0);
}

TEST_CASE("the offline check catches a broken shader and names its file and line") {
    REQUIRE(have_glslang());
    const fs::path dir = test::temp_dir("glslang-broken");
    std::ofstream(dir / "inc.glsl") << "// line 1\nfloat broken() { return undefined_thing; }\n";
    std::ofstream(dir / "main.frag")
        << "#version 450 core\n#include \"inc.glsl\"\n"
           "layout(location = 0) out vec4 o;\nvoid main() { o = vec4(broken()); }\n";
    const auto src = gl::preprocess_shader(dir / "main.frag", {});
    const fs::path out = dir / "pre.frag";
    std::ofstream(out) << src.text;
    const RunResult r = run_command("glslangValidator '" + out.string() + "'");
    CHECK(r.status != 0);
    const std::string log = map_glslang_log(r.output, src.files);
    CHECK_MESSAGE(log.find("inc.glsl:2:") != std::string::npos, log);
    CHECK_MESSAGE(log.find("undefined_thing") != std::string::npos, log);
}
