// EXT_meshopt_compression views decoded with libmeshoptimizer (gltf_meshopt.h).
#include "core/scene/gltf_meshopt.h"

#include <meshoptimizer.h>

#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/gltf_accessor.h"
#include "core/scene/import.h"

namespace facet {

std::vector<std::uint8_t> decode_meshopt_view(const nlohmann::json& ext, const GltfBuffers& buffers,
                                              const std::string& name, const std::string& pointer) {
    auto fail = [&](const std::string& what) {
        throw SceneError(name + ": " + pointer + ": " + what);
    };
    if (!ext.is_object()) fail("expected an object");
    auto integer = [&](const char* key, std::int64_t def) {
        auto it = ext.find(key);
        if (it == ext.end()) return def;
        if (!it->is_number_integer() && !it->is_number_unsigned())
            fail(log::format("'{}' must be an integer", key));
        const auto v = it->get<std::int64_t>();
        if (v < 0) fail(log::format("'{}' must not be negative", key));
        return v;
    };
    const std::int64_t buffer = integer("buffer", -1), offset = integer("byteOffset", 0),
                       length = integer("byteLength", -1), stride = integer("byteStride", -1),
                       count = integer("count", -1);
    if (buffer < 0 || std::size_t(buffer) >= buffers.data.size() ||
        buffers.missing[std::size_t(buffer)])
        fail("'buffer' must name a buffer that has data");
    if (length < 0 || stride <= 0 || count < 0) fail("expected byteLength, byteStride and count");
    const auto& src = buffers.data[std::size_t(buffer)];
    if (std::uint64_t(offset) + std::uint64_t(length) > src.size())
        fail(log::format("bytes {}..{} lie outside buffer {} ({} bytes)", offset, offset + length,
                         buffer, src.size()));
    if (std::uint64_t(count) * std::uint64_t(stride) > (std::uint64_t(1) << 31))
        fail("the decoded view is larger than 2 GiB");
    const std::string mode = ext.value("mode", std::string());
    const std::string filter = ext.value("filter", std::string("NONE"));
    std::vector<std::uint8_t> out(std::size_t(count) * std::size_t(stride));
    const unsigned char* in = src.data() + offset;
    int rc = -1;
    if (mode == "ATTRIBUTES") {
        if (stride % 4 || stride > 256)
            fail("ATTRIBUTES need a byteStride that is a multiple of 4, at most 256");
        rc = meshopt_decodeVertexBuffer(out.data(), std::size_t(count), std::size_t(stride), in,
                                        std::size_t(length));
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4) fail(mode + " need a byteStride of 2 or 4");
        if (mode == "TRIANGLES" && count % 3)
            fail("TRIANGLES need a count that is a multiple of 3");
        rc = mode == "TRIANGLES"
                 ? meshopt_decodeIndexBuffer(out.data(), std::size_t(count), std::size_t(stride),
                                             in, std::size_t(length))
                 : meshopt_decodeIndexSequence(out.data(), std::size_t(count), std::size_t(stride),
                                               in, std::size_t(length));
    } else {
        fail("'mode' must be ATTRIBUTES, TRIANGLES or INDICES, not '" + mode + "'");
    }
    if (rc != 0)
        fail(log::format("the {} data does not decode (libmeshoptimizer returned {})", mode, rc));
    if (filter == "OCTAHEDRAL" || filter == "QUATERNION" || filter == "EXPONENTIAL") {
        if (mode != "ATTRIBUTES") fail("filters apply to ATTRIBUTES only");
        if (filter == "OCTAHEDRAL" && stride != 4 && stride != 8)
            fail("OCTAHEDRAL needs a byteStride of 4 or 8");
        if (filter == "QUATERNION" && stride != 8) fail("QUATERNION needs a byteStride of 8");
        if (filter == "OCTAHEDRAL")
            meshopt_decodeFilterOct(out.data(), std::size_t(count), std::size_t(stride));
        else if (filter == "QUATERNION")
            meshopt_decodeFilterQuat(out.data(), std::size_t(count), std::size_t(stride));
        else
            meshopt_decodeFilterExp(out.data(), std::size_t(count), std::size_t(stride));
    } else if (filter != "NONE") {
        fail("'filter' must be NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL, not '" + filter + "'");
    }
    return out;
}

}  // namespace facet
