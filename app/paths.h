#pragma once
// Where the host finds Facet's own files (pipelines/, shaders/): $FACET_ROOT when set, else the
// source tree the binary was built from (FACET_SOURCE_ROOT, compiled in).
#include <filesystem>
#include <string>

namespace facet::app {

std::filesystem::path facet_root();
// The default pipeline: <root>/pipelines/forward.json.
std::filesystem::path default_pipeline_path();
// A user-given path as typed (relative to the working directory); "" stays "".
std::string display_path(const std::filesystem::path& p);

}  // namespace facet::app
