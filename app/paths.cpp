#include "app/paths.h"

#include <cstdlib>

#include "core/build_paths.h"

namespace facet::app {

std::filesystem::path facet_root() {
    if (const char* env = std::getenv("FACET_ROOT"); env && *env) return env;
    return FACET_SOURCE_ROOT;
}

std::filesystem::path default_pipeline_path() {
    return facet_root() / "pipelines" / "forward.json";
}

std::string display_path(const std::filesystem::path& p) {
    std::error_code ec;
    const auto rel = std::filesystem::relative(p, std::filesystem::current_path(ec), ec);
    if (!ec && !rel.empty() && rel.native().rfind("..", 0) != 0) return rel.string();
    return p.string();
}

}  // namespace facet::app
