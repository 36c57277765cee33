#pragma once
// The on-disk cache of IBL products: one file per content key under
// $XDG_CACHE_HOME/facet/ibl (fallback ~/.cache/facet/ibl), holding the texture's every layer in
// its storage format (half floats stay half floats: a load is bit-identical to the bake).
// FACET_NO_CACHE=1 (the host's --no-cache) or a pass's `no_cache` param skips the lookup; the
// fresh result still replaces the entry.
#include <filesystem>
#include <string>

#include "graph/pass.h"

namespace facet::passes {

std::filesystem::path ibl_cache_dir();
// True when FACET_NO_CACHE is set to anything but "" or "0".
bool ibl_cache_disabled_by_env();
std::filesystem::path ibl_cache_file(const std::string& key);

// Fills `tex` (a 2D array resource) from the entry for `key`; false when absent or not matching
// the texture's description (then `tex` is untouched).
bool ibl_cache_load(const std::string& key, const graph::TextureView& tex);
// Writes the entry for `key` (atomically: temp file + rename). Failures only log a warning.
void ibl_cache_store(const std::string& key, const graph::TextureView& tex);

}  // namespace facet::passes
