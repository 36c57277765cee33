// The generated references in docs/ must match what the code declares (scripts/gen-docs.sh).
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "app/cli.h"
#include "core/build_paths.h"
#include "graph/registry_docs.h"
#include "passes/registry.h"

namespace {
std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST_CASE("docs/passes.md is generated from the current pass registry") {
    const std::string committed = read_file(std::string(FACET_SOURCE_ROOT) + "/docs/passes.md");
    const std::string body = facet::graph::registry_to_markdown(facet::passes::builtin_registry());
    REQUIRE_MESSAGE(!committed.empty(), "docs/passes.md missing: run scripts/gen-docs.sh");
    CHECK_MESSAGE(committed.find(body) != std::string::npos,
                  "docs/passes.md is stale: run scripts/gen-docs.sh");
}

TEST_CASE("docs/cli.md is generated from the current command specs") {
    const std::string committed = read_file(std::string(FACET_SOURCE_ROOT) + "/docs/cli.md");
    REQUIRE_MESSAGE(!committed.empty(), "docs/cli.md missing: run scripts/gen-docs.sh");
    CHECK_MESSAGE(committed.find(facet::app::cli_markdown()) != std::string::npos,
                  "docs/cli.md is stale: run scripts/gen-docs.sh");
}
