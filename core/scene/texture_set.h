#pragma once
// Texture loading for an import: every image source (a file or an embedded image) is decoded
// once, in parallel, however many material slots use it; failures become one warning each (or a
// SceneError for strict uses) and leave the slots empty, so the shader's neutral fallback applies.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace facet {

class TextureSet {
public:
    // An image file (deduplicated by its normalized path). The file need not exist: a missing
    // file is reported when load() runs.
    int add_file(const std::filesystem::path& path);
    // Compressed bytes (png/jpg...) embedded in the model, named for messages.
    int add_encoded(const std::string& key, std::vector<std::uint8_t> bytes);
    // Already decoded texels (Assimp's uncompressed embedded textures).
    int add_decoded(const std::string& key, Image image);

    struct Use {
        int source = -1;
        int material = 0;
        TextureSlot Material::*slot = nullptr;
        bool srgb = false;
        bool strict = false;            // failure throws SceneError instead of warning
        bool normal_from_bump = false;  // drop (with a note) if the image has a single channel
        std::string material_name, slot_name;
    };
    void use(Use u) { uses_.push_back(std::move(u)); }

    const std::string& source_name(int source) const { return sources_[std::size_t(source)].name; }

    // Decodes everything, appends to scene.textures and fills the slots. `model` names the file
    // in messages. Throws SceneError for a failed strict use.
    void load(Scene& scene, const std::string& model);

private:
    struct Source {
        std::string name;  // path or "<embedded ...>"
        std::filesystem::path path;
        std::vector<std::uint8_t> bytes;
        std::optional<Image> image;
        std::string error;
    };
    std::vector<Source> sources_;
    std::map<std::string, int> by_key_;
    std::vector<Use> uses_;
};

}  // namespace facet
