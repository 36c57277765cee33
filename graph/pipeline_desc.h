#pragma once
// A pipeline file as data: JSON → PipelineDesc. Every node keeps its JSON pointer (and
// line:column) so later errors can name the place. No validation against pass types here:
// that is the compiler's job; this layer checks only JSON shape.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graph/diagnostics.h"
#include "graph/resource.h"

namespace facet::graph {

struct SourceLoc {
    std::string pointer;  // "/passes/2/inputs/hdr"
    int line = 0, column = 0;
};

struct ResourceDecl {
    std::string name;
    // Each field is optional in the file; what is missing comes from the producing slot.
    std::optional<Format> format;
    std::optional<SizeSpec> size;
    std::optional<int> samples;
    std::optional<int> layers;
    std::optional<int> mips;  // "mips": n, or "full" (kFullMipChain)
    // "bytes": n — a buffer of n bytes, not a texture (no format, size, samples, layers, mips
    // or history). Usually left to the slot that writes it (a pass type knows its record size).
    std::optional<std::uint64_t> bytes;
    bool persistent = false;  // kept across frames, never aliased
    bool imported = false;    // provided by the host (e.g. "backbuffer"), never allocated
    // "history": true — what the passes wrote last frame stays readable this frame as
    // "name.prev" (a second texture, never aliased). After a (re)allocation the previous frame
    // is invalid: the reader gets black and PassContext::history_valid() says so.
    bool history = false;
    SourceLoc loc;
};

struct SlotRef {
    // The name without brackets: the file's "probe_map[]" is resource "probe_map", array true.
    std::string resource;
    bool array = false;  // written with a trailing []
    SourceLoc loc;
    // Mip levels named with ".mip[k]" or ".mip[a..b]" (inclusive); -1: the whole resource
    // (every level). "bloom.mip[2]" is resource "bloom", levels 2..2. Last, so that a positional
    // SlotRef{name, array, loc} written before levels existed keeps meaning the whole resource.
    int level_first = -1, level_last = -1;
    bool has_levels() const { return level_first >= 0; }
    // "taa.prev": the previous frame's value of history resource "taa" (inputs only).
    bool previous = false;
};

struct ParamEntry {
    nlohmann::json value;
    SourceLoc loc;
};

struct PassDesc {
    std::string name;
    std::string type;
    bool enabled = true;
    bool side_effect = false;
    std::string repeat;                              // "" or a set the host registers ("probes")
    std::map<std::string, SlotRef> inputs, outputs;  // slot → resource
    std::map<std::string, ParamEntry> params;
    SourceLoc loc, type_loc, name_loc, repeat_loc;
};

struct PipelineDesc {
    std::string file;  // for messages
    std::string name;
    std::string description;  // free text ("description" in the file)
    std::vector<ResourceDecl> resources;
    std::vector<PassDesc> passes;
    std::string output;
    SourceLoc output_loc;
};

// Limits that bad input cannot exceed.
inline constexpr std::size_t kMaxPasses = 10000;
inline constexpr std::size_t kMaxPipelineBytes = 16u << 20;
inline constexpr std::size_t kMaxResources = 40000;  // described under "resources"

// Parses JSON text; on failure returns nullopt and appends diagnostics (malformed JSON with
// line:column, wrong field types). `file` is only used in messages.
std::optional<PipelineDesc> parse_pipeline(const std::string& text, const std::string& file,
                                           std::vector<Diagnostic>& diagnostics);
// Reads and parses a file (unreadable file → diagnostic).
std::optional<PipelineDesc> load_pipeline(const std::string& path,
                                          std::vector<Diagnostic>& diagnostics);
// Back to JSON (the viewer's Save button); parse(to_json(d)) == d.
nlohmann::json to_json(const PipelineDesc& desc);
// The same as pretty text in the file's key order (pipeline, description, resources, passes,
// output).
std::string to_json_text(const PipelineDesc& desc);

}  // namespace facet::graph
