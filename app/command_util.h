#pragma once
// Small pieces the commands share: error construction and writing output files.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "app/errors.h"
#include "core/image/image.h"
#include "graph/diagnostics.h"

namespace facet::app {

// CliError(2) with every Diagnostic::format() line: "cannot use pipeline 'P'" (unreadable,
// malformed, a bad --set/--disable) and "pipeline 'P' does not compile (N errors)".
CliError pipeline_load_error(const std::string& path,
                             const std::vector<graph::Diagnostic>& diagnostics);
CliError pipeline_compile_error(const std::string& path,
                                const std::vector<graph::Diagnostic>& diagnostics);

// Creates the parent folder of `path` if needed. Throws CliError(1) when it cannot.
void ensure_parent_dir(const std::filesystem::path& path);

// Writes text to `path` ("-" = `out`) and reports "wrote PATH" on `out`. Throws CliError(1).
void write_output(const std::string& path, const std::string& text, std::ostream& out);

// Saves a PNG (parent folders created) and reports "wrote PATH". Throws CliError(1).
void write_png(const std::filesystem::path& path, const Image& image, std::ostream& out);

}  // namespace facet::app
