// GLSL loading: `#include` expansion, injected defines and `#line` per file, so a compile error
// names the file and line the author wrote rather than an offset into one big string.
#include "core/gl/shader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/build_paths.h"
#include "core/gl/debug.h"
#include "core/log.h"

namespace facet::gl {
namespace fs = std::filesystem;

fs::path shader_root() {
    if (const char* env = std::getenv("FACET_ROOT"); env && *env) return fs::path(env) / "shaders";
    return fs::path(FACET_SOURCE_ROOT) / "shaders";
}

namespace {

// For the GL compiler, line numbers carry the file too (file i's line n is i * kLineStride + n):
// Mesa reports many errors with source-string number 0 whatever #line said, but keeps the line.
// preprocess_shader() itself emits plain "#line n i" (glslang and other tools read those).
constexpr int kLineStride = 100000;

// How a path is shown in messages: relative to the project root when under it
// ("shaders/pbr/forward.frag"), else as given.
std::string display_path(const fs::path& p) {
    std::error_code ec;
    const fs::path base = shader_root().parent_path();
    fs::path rel = fs::relative(p, base, ec);
    if (!ec && !rel.empty() && *rel.begin() != "..") return rel.generic_string();
    return p.generic_string();
}

fs::path resolve_top(const fs::path& path) {
    return path.is_absolute() ? path : shader_root() / path;
}

std::string read_text(const fs::path& p, bool& ok) {
    std::ifstream in(p, std::ios::binary);
    ok = bool(in);
    if (!ok) return {};
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(line);
    }
    return lines;
}

// "  #  include  "x"" → directive "include", rest "\"x\"". Empty directive if not one.
std::string directive(const std::string& line, std::string& rest) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[i] != '#') return {};
    i = line.find_first_not_of(" \t", i + 1);
    if (i == std::string::npos) return {};
    std::size_t j = i;
    while (j < line.size() && (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '_'))
        ++j;
    std::size_t k = line.find_first_not_of(" \t", j);
    rest = k == std::string::npos ? std::string() : line.substr(k);
    return line.substr(i, j - i);
}

std::string define_line(const std::string& def) {
    // "NAME", "NAME VALUE" or "NAME=VALUE".
    std::string d = def;
    if (auto eq = d.find('='); eq != std::string::npos && d.find(' ') == std::string::npos)
        d[eq] = ' ';
    return "#define " + d;
}

class Preprocessor {
public:
    PreprocessedSource out;
    int stride = 0;  // 0: plain #line numbers; kLineStride: the file index folded into the line

    void run(const fs::path& top, const std::vector<std::string>& defines) {
        bool ok = false;
        const std::string text = read_text(top, ok);
        if (!ok) throw ShaderError(display_path(top) + ": cannot read shader file");
        const auto lines = split_lines(text);
        const int index = add_file(top);
        // Everything up to #version stays first (comments may precede it), then the defines,
        // then a #line so that numbering resumes at the real next line.
        std::size_t version_line = lines.size();
        for (std::size_t i = 0; i < lines.size(); ++i) {
            std::string rest;
            const std::string d = directive(lines[i], rest);
            if (d == "version") {
                version_line = i;
                break;
            }
            if (!d.empty() || lines[i].find_first_not_of(" \t") != std::string::npos) {
                // GLSL allows only comments before #version; a rough check for the common case.
                const auto first = lines[i].find_first_not_of(" \t");
                if (lines[i].compare(first, 2, "//") != 0 &&
                    lines[i].compare(first, 2, "/*") != 0 && lines[i].compare(first, 1, "*") != 0)
                    break;
            }
        }
        if (version_line == lines.size())
            throw ShaderError(display_path(top) +
                              ":1: error: missing #version (it must come first)");
        for (std::size_t i = 0; i <= version_line; ++i)
            out.text += lines[i] + "\n";
        for (const auto& d : defines)
            out.text += define_line(d) + "\n";
        out.text += line_directive(int(version_line) + 2, index);
        stack_.push_back(top);
        emit(lines, version_line + 1, top, index);
        stack_.pop_back();
    }

private:
    std::vector<fs::path> stack_;
    std::vector<fs::path> once_;

    std::string line_directive(int line, int file) const {
        return "#line " + std::to_string(file * stride + line) + " " + std::to_string(file) + "\n";
    }

    int add_file(const fs::path& p) {
        out.files.push_back(p);
        return int(out.files.size()) - 1;
    }

    fs::path find_include(const fs::path& from, const std::string& name, int line) {
        const fs::path a = from.parent_path() / name;
        if (fs::exists(a)) return fs::weakly_canonical(a);
        const fs::path b = shader_root() / name;
        if (fs::exists(b)) return fs::weakly_canonical(b);
        throw ShaderError(display_path(from) + ":" + std::to_string(line) +
                          ": error: cannot find #include \"" + name + "\" (looked in " +
                          display_path(from.parent_path()) + " and " + display_path(shader_root()) +
                          ")");
    }

    void emit(const std::vector<std::string>& lines, std::size_t begin, const fs::path& file,
              int index) {
        for (std::size_t i = begin; i < lines.size(); ++i) {
            const int line_no = int(i) + 1;
            std::string rest;
            const std::string d = directive(lines[i], rest);
            if (d == "version") {
                throw ShaderError(display_path(file) + ":" + std::to_string(line_no) +
                                  ": error: #version in an included file");
            }
            if (d == "pragma" && rest.rfind("once", 0) == 0) {
                once_.push_back(fs::weakly_canonical(file));
                out.text += "\n";
                continue;
            }
            if (d != "include") {
                out.text += lines[i] + "\n";
                continue;
            }
            const auto q1 = rest.find_first_of("\"<");
            const auto q2 = q1 == std::string::npos ? q1 : rest.find_first_of("\">", q1 + 1);
            if (q1 == std::string::npos || q2 == std::string::npos)
                throw ShaderError(display_path(file) + ":" + std::to_string(line_no) +
                                  ": error: malformed #include (expected #include \"file\")");
            const fs::path inc = find_include(file, rest.substr(q1 + 1, q2 - q1 - 1), line_no);
            if (std::find(once_.begin(), once_.end(), inc) != once_.end()) {
                out.text += "\n";
                continue;
            }
            if (std::find(stack_.begin(), stack_.end(), inc) != stack_.end()) {
                std::string chain;
                for (const auto& s : stack_)
                    chain += display_path(s) + " -> ";
                throw ShaderError(display_path(file) + ":" + std::to_string(line_no) +
                                  ": error: #include cycle: " + chain + display_path(inc));
            }
            bool ok = false;
            const std::string text = read_text(inc, ok);
            if (!ok)
                throw ShaderError(display_path(file) + ":" + std::to_string(line_no) +
                                  ": error: cannot read " + display_path(inc));
            const int inc_index = add_file(inc);
            out.text += line_directive(1, inc_index);
            stack_.push_back(inc);
            emit(split_lines(text), 0, inc, inc_index);
            stack_.pop_back();
            out.text += line_directive(line_no + 1, index);
        }
    }
};

// Rewrites driver log lines that start with a source-string number and line into "file:line:".
// Mesa: "0:12(5): error: ...", NVIDIA: "0(12) : error C0000: ...", AMD/Intel: "ERROR: 0:12: ...".
std::string map_log(const std::string& log, const std::vector<fs::path>& files) {
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$)");
    static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
    static const std::regex amd(R"(^\s*(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$)");
    // "file:line" from a reported line number (the source number is not trusted).
    auto where = [&](const std::string& line_text) {
        const long n = std::stol(line_text);
        const auto i = std::size_t(n / kLineStride);
        const std::string file =
            i < files.size() ? display_path(files[i]) : "<source " + std::to_string(i) + ">";
        return file + ":" + std::to_string(n % kLineStride);
    };
    std::string out;
    for (const auto& line : split_lines(log)) {
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        std::smatch m;
        if (std::regex_match(line, m, mesa))
            out += where(m[2]) + ":" + m[3].str() + ": " + m[4].str();
        else if (std::regex_match(line, m, nvidia))
            out += where(m[2]) + ": " + m[3].str();
        else if (std::regex_match(line, m, amd)) {
            std::string kind = m[1].str() == "ERROR" ? "error" : "warning";
            out += where(m[3]) + ": " + kind + ": " + m[4].str();
        } else
            out += line;
        out += "\n";
    }
    if (!out.empty()) out.pop_back();
    return out;
}

const char* stage_name(GLenum stage) {
    switch (stage) {
    case GL_VERTEX_SHADER:
        return "vertex";
    case GL_FRAGMENT_SHADER:
        return "fragment";
    case GL_GEOMETRY_SHADER:
        return "geometry";
    case GL_COMPUTE_SHADER:
        return "compute";
    case GL_TESS_CONTROL_SHADER:
        return "tess-control";
    case GL_TESS_EVALUATION_SHADER:
        return "tess-evaluation";
    default:
        return "unknown";
    }
}

std::string info_log(GLuint object, bool program) {
    GLint len = 0;
    program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len)
            : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
    if (len <= 1) return {};
    std::string log(std::size_t(len), '\0');
    program ? glGetProgramInfoLog(object, len, nullptr, log.data())
            : glGetShaderInfoLog(object, len, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

PreprocessedSource preprocess(const fs::path& path, const std::vector<std::string>& defines,
                              int stride) {
    Preprocessor p;
    p.stride = stride;
    p.run(fs::weakly_canonical(resolve_top(path)), defines);
    return std::move(p.out);
}

}  // namespace

PreprocessedSource preprocess_shader(const fs::path& path,
                                     const std::vector<std::string>& defines) {
    return preprocess(path, defines, 0);
}

Program build_program(const ProgramDesc& desc, std::vector<fs::path>* files_read) {
    if (desc.stages.empty()) throw ShaderError("program '" + desc.label + "': no shader stages");
    std::vector<GLuint> shaders;
    auto cleanup = [&] {
        for (GLuint s : shaders)
            glDeleteShader(s);
    };
    std::vector<fs::path> all_files;
    try {
        for (const auto& stage : desc.stages) {
            PreprocessedSource src = preprocess(stage.path, desc.defines, kLineStride);
            for (const auto& f : src.files)
                if (std::find(all_files.begin(), all_files.end(), f) == all_files.end())
                    all_files.push_back(f);
            GLuint s = glCreateShader(stage.stage);
            shaders.push_back(s);
            const char* text = src.text.c_str();
            glShaderSource(s, 1, &text, nullptr);
            glCompileShader(s);
            GLint ok = 0;
            glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
            const std::string log = info_log(s, false);
            if (!ok) {
                throw ShaderError(
                    map_log(log.empty() ? "0:0(0): error: compile failed (no log)" : log,
                            src.files) +
                    "\n(" + stage_name(stage.stage) + " shader of program '" + desc.label + "')");
            }
            if (!log.empty())
                log::debug("shader {}: {}", display_path(src.files[0]), map_log(log, src.files));
        }
    } catch (...) {
        if (files_read) *files_read = all_files;
        cleanup();
        throw;
    }
    if (files_read) *files_read = all_files;
    GLuint id = glCreateProgram();
    Program program = Program::adopt(id);
    for (GLuint s : shaders)
        glAttachShader(id, s);
    glLinkProgram(id);
    GLint linked = 0;
    glGetProgramiv(id, GL_LINK_STATUS, &linked);
    for (GLuint s : shaders)
        glDetachShader(id, s);
    cleanup();
    if (!linked) {
        std::string files;
        for (const auto& st : desc.stages)
            files += (files.empty() ? "" : ", ") + display_path(resolve_top(st.path));
        throw ShaderError("program '" + desc.label + "' (" + files +
                          "): link error: " + info_log(id, true));
    }
    label(GL_PROGRAM, id, desc.label);
    return program;
}

}  // namespace facet::gl
