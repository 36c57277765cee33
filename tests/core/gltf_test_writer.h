#pragma once
// Builds small glTF files for the geometry tests: one buffer (a base64 data uri), views and
// accessors added from typed vectors, the rest of the document edited as JSON by the test.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/core/scene_test_util.h"

namespace facet::test {

// A 1x1 white PNG, for materials that need a texture to name a texCoord set.
inline const char* kWhitePng =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAAC0lEQVR4nGP4DwQACfsD/"
    "fteaysAAAAASUVORK5CYII=";

class GltfWriter {
public:
    nlohmann::json doc;

    GltfWriter() {
        doc = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}};
    }

    template <class T> static std::vector<std::uint8_t> bytes_of(const std::vector<T>& v) {
        std::vector<std::uint8_t> out(v.size() * sizeof(T));
        if (!v.empty()) std::memcpy(out.data(), v.data(), out.size());
        return out;
    }

    int view(const std::vector<std::uint8_t>& bytes, int stride = 0) {
        while (bin_.size() % 4)
            bin_.push_back(0);
        nlohmann::json v = {
            {"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}};
        if (stride) v["byteStride"] = stride;
        bin_.insert(bin_.end(), bytes.begin(), bytes.end());
        doc["bufferViews"].push_back(v);
        return int(doc["bufferViews"].size()) - 1;
    }

    int accessor(int view, int component_type, const std::string& type, std::size_t count,
                 bool normalized = false) {
        nlohmann::json a = {{"componentType", component_type}, {"type", type}, {"count", count}};
        if (view >= 0) a["bufferView"] = view;
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }

    // Float accessors straight from the values (`n` components each).
    int floats(const std::vector<float>& v, const std::string& type, int n) {
        return accessor(view(bytes_of(v)), 5126, type, v.size() / std::size_t(n));
    }
    int indices(const std::vector<std::uint16_t>& v) {
        return accessor(view(bytes_of(v)), 5123, "SCALAR", v.size());
    }

    std::string text() {
        nlohmann::json d = doc;
        d["buffers"] = {{{"byteLength", bin_.size()},
                         {"uri", "data:application/octet-stream;base64," + base64(bin_)}}};
        return d.dump();
    }
    std::filesystem::path write(const std::filesystem::path& dir, const std::string& name) {
        const auto p = dir / name;
        write_text(p, text());
        return p;
    }

private:
    std::vector<std::uint8_t> bin_;

    static std::string base64(const std::vector<std::uint8_t>& b) {
        static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < b.size(); i += 3) {
            const std::uint32_t n = (std::uint32_t(b[i]) << 16) |
                                    (i + 1 < b.size() ? std::uint32_t(b[i + 1]) << 8 : 0) |
                                    (i + 2 < b.size() ? b[i + 2] : 0);
            out += k[(n >> 18) & 63];
            out += k[(n >> 12) & 63];
            out += i + 1 < b.size() ? k[(n >> 6) & 63] : '=';
            out += i + 2 < b.size() ? k[n & 63] : '=';
        }
        return out;
    }
};

}  // namespace facet::test
