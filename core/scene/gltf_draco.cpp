// Draco payloads to floats and triangle indices (gltf_draco.h).
#include "core/scene/gltf_draco.h"

#include <draco/compression/decode.h>

#include <nlohmann/json.hpp>

#include "core/log.h"
#include "core/scene/import.h"

namespace facet {

DracoPrimitive decode_draco(std::span<const std::uint8_t> payload, const nlohmann::json& attributes,
                            const std::string& name, const std::string& pointer) {
    auto fail = [&](const std::string& what) -> void {
        throw SceneError(name + ": " + pointer + ": " + what);
    };
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(payload.data()), payload.size());
    if (auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
        !type.ok() || type.value() != draco::TRIANGULAR_MESH)
        fail("the KHR_draco_mesh_compression payload is not a Draco triangle mesh");
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok())
        fail("cannot decode the KHR_draco_mesh_compression payload: " +
             decoded.status().error_msg_string());
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();

    DracoPrimitive out;
    const std::size_t points = mesh->num_points();
    if (!attributes.is_object()) fail("'attributes' must be an object");
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        if (!it.value().is_number_unsigned() && !it.value().is_number_integer())
            fail(log::format("attributes/{}: expected a Draco attribute id", it.key()));
        const draco::PointAttribute* att =
            mesh->GetAttributeByUniqueId(it.value().get<std::uint32_t>());
        if (!att)
            fail(log::format("attributes/{}: the payload has no attribute {}", it.key(),
                             it.value().dump()));
        FloatAccessor f;
        f.components = att->num_components();
        f.count = points;
        f.values.resize(points * std::size_t(f.components));
        for (draco::PointIndex p(0); p < mesh->num_points(); ++p)
            if (!att->ConvertValue<float>(att->mapped_index(p), std::int8_t(f.components),
                                          &f.values[p.value() * std::size_t(f.components)]))
                fail(log::format("attributes/{}: values that do not convert to floats", it.key()));
        out.attributes.emplace(it.key(), std::move(f));
    }
    out.indices.reserve(std::size_t(mesh->num_faces()) * 3);
    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
        for (int k = 0; k < 3; ++k)
            out.indices.push_back(mesh->face(f)[k].value());
    return out;
}

}  // namespace facet
