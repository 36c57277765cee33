#pragma once
// `--dump DIR`: every attachment a pass wrote, captured right after that pass (before aliasing
// can reuse its texture), as NN_pass.slot.ext plus manifest.json:
//   8-bit / sRGB colour → PNG; float colour → EXR (32-bit float, exact);
//   depth → EXR of the raw values plus NN_pass.slot.preview.png (16-bit, linearized view depth
//   for camera passes, raw for repeated passes (orthographic views of their own); normalized to
//   min..max of the non-cleared values, cleared pixels white); multisampled → a resolved copy
//   (resolved_from_samples); layered → one file per layer (.layerK).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graph/pass.h"
#include "graph/runtime/executor.h"

namespace facet::graph {

// "probe[1]" → "probe_1"; anything but [A-Za-z0-9_.-] becomes '_'.
std::string sanitize_file_part(const std::string& s);

struct DumpAttachment {
    const SlotBinding* binding = nullptr;
    int element = 0;  // index in binding->resources
    TextureView view;
};

class DumpWriter {
public:
    // Creates `options.dir`. Throws std::runtime_error when only_pass names no pass of `plan`.
    DumpWriter(const DumpOptions& options, const CompiledGraph& plan);
    bool wants(const CompiledPass& pass) const;
    // Reads back and writes the attachments of pass `index` (right after it executed).
    void write_pass(int index, const CompiledPass& pass, const std::vector<DumpAttachment>& outputs,
                    const FrameData& frame);
    // Writes manifest.json; returns every file written (manifest last).
    std::vector<std::filesystem::path> finish(const FrameData& frame);

private:
    DumpOptions options_;
    const CompiledGraph& plan_;
    nlohmann::ordered_json entries_ = nlohmann::ordered_json::array();
    std::vector<std::filesystem::path> files_;
};

}  // namespace facet::graph
