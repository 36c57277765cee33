#pragma once
// `facet render` over several models in one process: which models (--scene repeated,
// --scene-list FILE) and where each image goes (the --out rule). CPU only; cmd_render.cpp
// renders them with one context, one executor (its passes and programs) and one set of IBL
// products.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace facet::app {

struct BatchEntry {
    std::string path;    // the model as the loader gets it ("" = the built-in scene)
    std::string origin;  // where it was named, for messages: "--scene #2", "models.txt:4"
};

// The --scene values, then the --scene-list entries, in order; no --scene and no list: the
// built-in scene. A list has one path per line; blank lines and lines starting with '#' are
// skipped, surrounding spaces trimmed, and a relative path is relative to the list's folder.
// Every entry is checked before anything renders: throws CliError(2) for an unreadable list
// (naming it) and for an entry that is not an existing file (naming LIST:LINE and the path).
std::vector<BatchEntry> collect_batch(const std::vector<std::string>& scenes,
                                      const std::optional<std::string>& list);

// The PNG for each entry. One model: --out FILE.png as given (default out/frame.png). Several:
// --out is a pattern ending in .png holding {name} (the model's file name without extension),
// {dir} (its folder's name) or {index} (its 1-based position), or a folder (no .png ending),
// which means FOLDER/{name}.png; default out/{name}.png. Throws CliError(2) for a fixed file
// name with several models and for two models that would write the same file (naming both).
std::vector<std::filesystem::path> batch_outputs(const std::vector<BatchEntry>& entries,
                                                 const std::optional<std::string>& out);

// {name}, {dir} and {index} of entry `index` (0-based) in `pattern`.
std::string expand_pattern(const std::string& pattern, const BatchEntry& entry, std::size_t index);
bool has_placeholder(const std::string& pattern);

}  // namespace facet::app
