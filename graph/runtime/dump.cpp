#include "graph/runtime/dump.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "core/log.h"
#include "graph/runtime/readback.h"

namespace facet::graph {
namespace fs = std::filesystem;

std::string sanitize_file_part(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == ']') continue;
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
        out += ok ? c : '_';
    }
    return out;
}

namespace {

// Channel `c` of a raw u8 RGBA readback as an image of `channels` channels.
Image narrow_u8(const Image& rgba, int channels) {
    if (channels == 4) return rgba;
    Image out;
    out.width = rgba.width;
    out.height = rgba.height;
    out.channels = channels;
    out.u8.resize(out.pixel_count() * std::size_t(channels));
    for (std::size_t i = 0; i < out.pixel_count(); ++i)
        for (std::size_t c = 0; c < std::size_t(channels); ++c)
            out.u8[i * std::size_t(channels) + c] = rgba.u8[i * 4 + c];
    return out;
}

Image narrow_f32(const Image& rgba, int channels) {
    if (channels == 4) return rgba;
    Image out;
    out.width = rgba.width;
    out.height = rgba.height;
    out.channels = channels;
    out.is_float = true;
    out.f32.resize(out.pixel_count() * std::size_t(channels));
    for (std::size_t i = 0; i < out.pixel_count(); ++i)
        for (std::size_t c = 0; c < std::size_t(channels); ++c)
            out.f32[i * std::size_t(channels) + c] = rgba.f32[i * 4 + c];
    return out;
}

int format_channels(Format f) {
    switch (f) {
    case Format::R8:
    case Format::R32F:
        return 1;
    case Format::RG16F:
        return 2;
    default:
        return 4;
    }
}

}  // namespace

DumpWriter::DumpWriter(const DumpOptions& options, const CompiledGraph& plan)
    : options_(options), plan_(plan) {
    if (!options_.only_pass.empty()) {
        bool found = false;
        std::string names;
        for (const auto& p : plan.passes) {
            found = found || p.name == options_.only_pass || p.base_name == options_.only_pass;
            names += (names.empty() ? "" : ", ") + p.name;
        }
        if (!found) {
            for (const auto& c : plan.culled)
                if (c.name == options_.only_pass)
                    throw std::runtime_error("--dump-pass '" + options_.only_pass +
                                             "': that pass was culled (" + c.reason + ")");
            throw std::runtime_error("--dump-pass '" + options_.only_pass +
                                     "': no such pass in the plan (passes: " + names + ")");
        }
    }
    std::error_code ec;
    fs::create_directories(options_.dir, ec);
    if (ec || !fs::is_directory(options_.dir))
        throw std::runtime_error("--dump: cannot create directory '" + options_.dir.string() +
                                 "': " + ec.message());
}

bool DumpWriter::wants(const CompiledPass& pass) const {
    return options_.only_pass.empty() || pass.name == options_.only_pass ||
           pass.base_name == options_.only_pass;
}

void DumpWriter::write_pass(int index, const CompiledPass& pass,
                            const std::vector<DumpAttachment>& outputs, const FrameData& frame) {
    char nn[16];
    std::snprintf(nn, sizeof nn, "%02d", index);
    for (const auto& out : outputs) {
        const SlotBinding& b = *out.binding;
        const int resource = b.resources[std::size_t(out.element)];
        const ResolvedDesc& d = out.view.desc;
        std::string base = std::string(nn) + "_" + sanitize_file_part(pass.name) + "." +
                           sanitize_file_part(b.slot);
        if (b.resources.size() > 1) {
            base += '.';
            base += std::to_string(out.element);
        }

        nlohmann::ordered_json e;
        e["pass"] = pass.name;
        e["pass_index"] = index;
        e["type"] = pass.type_name;
        e["slot"] = b.slot;
        e["resource"] = plan_.resources[std::size_t(resource)].name;
        e["format"] = std::string(format_name(d.format));
        e["width"] = d.width;
        e["height"] = d.height;
        e["samples"] = d.samples;
        e["layers"] = d.layers;
        if (d.samples > 1) e["resolved_from_samples"] = d.samples;
        auto& files = e["files"] = nlohmann::ordered_json::array();
        if (out.view.texture == 0) {
            e["skipped"] = "default framebuffer";
            entries_.push_back(std::move(e));
            continue;
        }
        for (int layer = 0; layer < d.layers; ++layer) {
            std::string stem = base;
            if (d.layers > 1) {
                stem += ".layer";
                stem += std::to_string(layer);
            }
            const Image raw = read_texture_raw(out.view, layer);
            if (is_depth(d.format)) {
                const fs::path exr = options_.dir / (stem + ".exr");
                save_exr(exr, raw);
                files.push_back(exr.filename().string());
                files_.push_back(exr);

                // Preview: linear view depth for camera passes, raw for repeated passes
                // (orthographic) ones.
                const float cleared = b.load == LoadOp::Clear ? b.clear_depth : 1.0f;
                const float n = frame.camera.znear, f = frame.camera.zfar;
                const bool linearize = pass.repeat.empty() && n > 0.0f && f > n;
                std::vector<float> v(raw.f32.size());
                float lo = std::numeric_limits<float>::max(), hi = -lo;
                for (std::size_t i = 0; i < v.size(); ++i) {
                    const float depth = raw.f32[i];
                    v[i] = linearize ? n * f / (f - depth * (f - n)) : depth;
                    if (depth != cleared && std::isfinite(v[i])) {
                        lo = std::min(lo, v[i]);
                        hi = std::max(hi, v[i]);
                    }
                }
                std::vector<std::uint16_t> gray(v.size(), 65535);
                for (std::size_t i = 0; i < v.size(); ++i) {
                    if (raw.f32[i] == cleared || !std::isfinite(v[i]) || lo > hi) continue;
                    const float t = hi > lo ? (v[i] - lo) / (hi - lo) : 0.0f;
                    gray[i] = std::uint16_t(std::lround(std::clamp(t, 0.0f, 1.0f) * 65535.0f));
                }
                const fs::path png = options_.dir / (stem + ".preview.png");
                save_png16(png, raw.width, raw.height, gray);
                files.push_back(png.filename().string());
                files_.push_back(png);
                auto& p = e["preview"];
                p["mapping"] = linearize ? "linear-view-z" : "raw";
                if (lo <= hi) {
                    p["min"] = lo;
                    p["max"] = hi;
                }
            } else if (raw.is_float) {
                const fs::path exr = options_.dir / (stem + ".exr");
                save_exr(exr, narrow_f32(raw, format_channels(d.format)));
                files.push_back(exr.filename().string());
                files_.push_back(exr);
            } else {
                const fs::path png = options_.dir / (stem + ".png");
                save_png(png, narrow_u8(raw, format_channels(d.format)));
                files.push_back(png.filename().string());
                files_.push_back(png);
            }
        }
        entries_.push_back(std::move(e));
    }
}

std::vector<fs::path> DumpWriter::finish(const FrameData& frame) {
    nlohmann::ordered_json m;
    m["pipeline"] = plan_.pipeline_name;
    m["file"] = plan_.file;
    m["frame"] = frame.frame_index;
    m["screen"] = {frame.screen.width, frame.screen.height};
    m["only_pass"] = options_.only_pass;
    m["attachments"] = entries_;
    const fs::path path = options_.dir / "manifest.json";
    std::ofstream out(path);
    out << m.dump(2) << "\n";
    if (!out) throw std::runtime_error("--dump: cannot write " + path.string());
    files_.push_back(path);
    log::info("dump: {} files in {}", files_.size(), options_.dir.string());
    return files_;
}

}  // namespace facet::graph
