#include "app/command_util.h"

#include <fstream>

namespace facet::app {

namespace {
std::vector<std::string> lines_of(const std::vector<graph::Diagnostic>& diagnostics) {
    std::vector<std::string> lines;
    for (const auto& d : diagnostics)
        lines.push_back(d.format());
    return lines;
}
}  // namespace

CliError pipeline_load_error(const std::string& path,
                             const std::vector<graph::Diagnostic>& diagnostics) {
    return input_error("cannot use pipeline '" + path + "'", lines_of(diagnostics));
}

CliError pipeline_compile_error(const std::string& path,
                                const std::vector<graph::Diagnostic>& diagnostics) {
    const std::size_t n = diagnostics.size();
    return input_error("pipeline '" + path + "' does not compile (" + std::to_string(n) +
                           (n == 1 ? " error)" : " errors)"),
                       lines_of(diagnostics));
}

void ensure_parent_dir(const std::filesystem::path& path) {
    const auto parent = path.parent_path();
    if (parent.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) throw runtime_error("cannot create folder '" + parent.string() + "': " + ec.message());
}

void write_output(const std::string& path, const std::string& text, std::ostream& out) {
    if (path == "-") {
        out << text;
        return;
    }
    ensure_parent_dir(path);
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) throw runtime_error("cannot write '" + path + "'");
    out << "wrote " << path << "\n";
}

void write_png(const std::filesystem::path& path, const Image& image, std::ostream& out) {
    ensure_parent_dir(path);
    try {
        save_png(path, image);
    } catch (const std::exception& e) {
        throw runtime_error(std::string("cannot write '") + path.string() + "': " + e.what());
    }
    out << "wrote " << path.string() << "\n";
}

}  // namespace facet::app
