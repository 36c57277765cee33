#include "core/scene/legacy_maps.h"

#include <algorithm>
#include <cctype>

#include "core/text.h"

namespace facet {
namespace {

// Words of a file stem: split at non-alphanumerics and lower→Upper steps ("baseColor").
std::vector<std::string> words(std::string_view stem) {
    std::vector<std::string> out;
    std::string cur;
    for (std::size_t i = 0; i < stem.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(stem[i]);
        if (!std::isalnum(c)) {
            if (!cur.empty()) out.push_back(ascii_lower(cur));
            cur.clear();
            continue;
        }
        if (!cur.empty() && std::isupper(c) &&
            std::islower(static_cast<unsigned char>(cur.back()))) {
            out.push_back(ascii_lower(cur));
            cur.clear();
        }
        cur += char(c);
    }
    if (!cur.empty()) out.push_back(ascii_lower(cur));
    return out;
}

bool is_image_ext(std::string ext) {
    ext = ascii_lower(ext);
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga" || ext == ".bmp" ||
           ext == ".psd" || ext == ".gif" || ext == ".hdr" || ext == ".pic" || ext == ".pnm" ||
           ext == ".ppm" || ext == ".pgm";
}

struct Keyword {
    const char* text;
    MapSlot slot;
};
// Multi-word keywords are matched on the joined words, single short ones on whole words.
// Order matters: packed metallic-roughness before either; emissive before colour.
const Keyword kJoined[] = {
    {"occlusionroughnessmetallic", MapSlot::MetallicRoughness},
    {"metallicroughness", MapSlot::MetallicRoughness},
    {"metalroughness", MapSlot::MetallicRoughness},
    {"roughnessmetallic", MapSlot::MetallicRoughness},
    {"emissive", MapSlot::Emissive},
    {"emission", MapSlot::Emissive},
    {"ambientocclusion", MapSlot::Ao},
    {"occlusion", MapSlot::Ao},
    {"normal", MapSlot::Normal},
    {"metallic", MapSlot::Metallic},
    {"metalness", MapSlot::Metallic},
    {"roughness", MapSlot::Roughness},
    {"basecolor", MapSlot::Albedo},
    {"basecolour", MapSlot::Albedo},
    {"albedo", MapSlot::Albedo},
    {"diffuse", MapSlot::Albedo},
};
const Keyword kWords[] = {
    {"orm", MapSlot::MetallicRoughness},
    {"emit", MapSlot::Emissive},
    {"glow", MapSlot::Emissive},
    {"ao", MapSlot::Ao},
    {"nrm", MapSlot::Normal},
    {"nor", MapSlot::Normal},
    {"norm", MapSlot::Normal},
    {"metal", MapSlot::Metallic},
    {"rough", MapSlot::Roughness},
    {"diff", MapSlot::Albedo},
    {"color", MapSlot::Albedo},
    {"colour", MapSlot::Albedo},
    {"col", MapSlot::Albedo},
};

}  // namespace

std::optional<MapSlot> classify_map_name(std::string_view file_stem) {
    const auto w = words(file_stem);
    std::string joined;
    for (const auto& s : w)
        joined += s;
    for (const auto& k : kJoined)
        if (joined.find(k.text) != std::string::npos) return k.slot;
    for (const auto& k : kWords)
        if (std::find(w.begin(), w.end(), k.text) != w.end()) return k.slot;
    return std::nullopt;
}

std::string map_name_remainder(std::string_view file_stem) {
    static const char* kSlotWords[] = {
        "occlusion", "roughness", "metallic", "metalness", "metal",  "rough",     "emissive",
        "emission",  "emit",      "glow",     "ambient",   "ao",     "normal",    "nrm",
        "nor",       "norm",      "base",     "color",     "colour", "basecolor", "albedo",
        "diffuse",   "diff",      "col",      "orm",       "map",    "tex",       "texture"};
    std::string out;
    for (const auto& w : words(file_stem)) {
        if (std::find_if(std::begin(kSlotWords), std::end(kSlotWords),
                         [&](const char* k) { return w == k; }) != std::end(kSlotWords))
            continue;
        if (!out.empty()) out += '_';
        out += w;
    }
    return out;
}

SiblingMaps::SiblingMaps(const std::filesystem::path& dir) {
    std::error_code ec;
    std::vector<std::filesystem::path> dirs{dir};
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_directory(ec)) continue;
        const std::string name = ascii_lower(it->path().filename().string());
        if (name == "textures" || name == "texture" || name == "tex" || name == "maps")
            dirs.push_back(it->path());
    }
    for (const auto& d : dirs)
        for (std::filesystem::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec))
            if (it->is_regular_file(ec) && is_image_ext(it->path().extension().string()))
                files_.push_back(it->path());
    std::sort(files_.begin(), files_.end());
}

std::optional<std::filesystem::path>
SiblingMaps::find(MapSlot slot, const std::vector<std::filesystem::path>& known) const {
    std::vector<std::filesystem::path> candidates;
    for (const auto& f : files_) {
        if (classify_map_name(f.stem().string()) != slot) continue;
        const bool used = std::any_of(known.begin(), known.end(), [&](const auto& k) {
            return k.lexically_normal() == f.lexically_normal();
        });
        if (!used) candidates.push_back(f);
    }
    if (candidates.empty()) return std::nullopt;
    std::set<std::string> remainders;
    for (const auto& k : known)
        if (classify_map_name(k.stem().string()))
            remainders.insert(map_name_remainder(k.stem().string()));
    for (const auto& c : candidates)
        if (remainders.count(map_name_remainder(c.stem().string()))) return c;
    if (candidates.size() == 1) return candidates.front();
    return std::nullopt;
}

std::filesystem::path resolve_texture_path(const std::filesystem::path& model_dir,
                                           const std::string& written) {
    std::string s = written;
    std::replace(s.begin(), s.end(), '\\', '/');
    std::vector<std::filesystem::path> tries;
    auto add = [&](const std::filesystem::path& p) { tries.push_back(p); };
    const std::filesystem::path as_written = std::filesystem::u8path(s);
    add(as_written.is_absolute() ? as_written : model_dir / as_written);
    // %-escapes (glTF uris written by some exporters).
    if (s.find('%') != std::string::npos) {
        std::string dec;
        for (std::size_t i = 0; i < s.size(); ++i) {
            if (s[i] == '%' && i + 2 < s.size() &&
                std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
                std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
                dec += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
                i += 2;
            } else {
                dec += s[i];
            }
        }
        add(model_dir / std::filesystem::u8path(dec));
    }
    // Absolute paths from the author's machine ("C:/Users/x/textures/a.png"): by file name.
    const std::filesystem::path file = as_written.filename();
    if (!file.empty()) {
        add(model_dir / file);
        add(model_dir / "textures" / file);
        add(model_dir / "Textures" / file);
    }
    std::error_code ec;
    for (const auto& t : tries)
        if (std::filesystem::is_regular_file(t, ec)) return t;
    // Case-insensitive match by file name in the folder and its texture folders.
    const std::string want = ascii_lower(file.string());
    if (!want.empty()) {
        const SiblingMaps listing(model_dir);
        for (const auto& f : listing.files())
            if (ascii_lower(f.filename().string()) == want) return f;
        for (std::filesystem::directory_iterator it(model_dir, ec), end; !ec && it != end;
             it.increment(ec))
            if (it->is_regular_file(ec) && ascii_lower(it->path().filename().string()) == want)
                return it->path();
    }
    return tries.front();
}

}  // namespace facet
