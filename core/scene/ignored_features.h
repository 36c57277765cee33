#pragma once
// What a model file uses that Facet ignores or only partly supports (issue 16: "nothing dropped
// in silence"). The importer fills Scene::features with one entry per name per file (never one
// per primitive); the summary line, the warnings and `facet info` read it.
#include <string>
#include <vector>

namespace facet {

enum class Support { Supported, Partial, Ignored };

struct FileFeature {
    std::string
        kind;  // "extension", "attribute", "light", "skin", "morph targets", "animation", "camera"
    std::string name;  // "KHR_materials_sheen", "COLOR_0", "point", ...
    int count = 0;     // how many `unit`s use it
    std::string unit;  // "materials", "primitives", "lights", ...
    Support support = Support::Ignored;
    std::string effect;       // what Facet does instead: "rendered without sheen"
    int required_index = -1;  // glTF: index in extensionsRequired, -1 if not required
    // Listed by `facet info` but not warned about: another entry already says it (JOINTS_0 and
    // WEIGHTS_0 belong to the skins).
    bool quiet = false;
};

// "extension KHR_materials_sheen (3 materials)", "2 point lights", "1 animation".
std::string describe(const FileFeature& f);
// The short form for the summary line: "KHR_materials_sheen", "COLOR_0", "2 point lights".
std::string short_label(const FileFeature& f);
// "<file>: extension KHR_materials_sheen (3 materials) is not supported: rendered without sheen".
std::string warning_text(const std::string& file, const FileFeature& f);
const char* support_name(Support s);  // "supported", "partly", "ignored"

// "; ignored: KHR_materials_sheen, COLOR_0, 2 point lights", or "" when nothing is ignored.
std::string ignored_suffix(const std::vector<FileFeature>& features);

// How Facet treats a glTF extension (name known or not): support and effect.
FileFeature gltf_extension_support(const std::string& name);

}  // namespace facet

struct aiScene;

namespace facet {

// OBJ / FBX / other non-glTF formats: what Assimp imported that Facet does not draw
// (animations, bones, morph targets, vertex colours, uv sets beyond 1, non-directional lights).
std::vector<FileFeature> scan_assimp_features(const aiScene* scene);

}  // namespace facet
