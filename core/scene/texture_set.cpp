#include "core/scene/texture_set.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "core/log.h"
#include "core/scene/import.h"

namespace facet {

int TextureSet::add_file(const std::filesystem::path& path) {
    const std::string key = path.lexically_normal().string();
    if (auto it = by_key_.find(key); it != by_key_.end()) return it->second;
    Source s;
    s.name = path.string();
    s.path = path;
    sources_.push_back(std::move(s));
    return by_key_[key] = int(sources_.size()) - 1;
}

int TextureSet::add_encoded(const std::string& key, std::vector<std::uint8_t> bytes) {
    if (auto it = by_key_.find(key); it != by_key_.end()) return it->second;
    Source s;
    s.name = key;
    s.bytes = std::move(bytes);
    sources_.push_back(std::move(s));
    return by_key_[key] = int(sources_.size()) - 1;
}

int TextureSet::add_decoded(const std::string& key, Image image) {
    if (auto it = by_key_.find(key); it != by_key_.end()) return it->second;
    Source s;
    s.name = key;
    s.image = std::move(image);
    sources_.push_back(std::move(s));
    return by_key_[key] = int(sources_.size()) - 1;
}

void TextureSet::load(Scene& scene, const std::string& model) {
    // Decode only the sources that some use needs.
    std::vector<char> needed(sources_.size(), 0);
    for (const auto& u : uses_)
        if (u.source >= 0) needed[std::size_t(u.source)] = 1;
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < sources_.size(); ++i)
        if (needed[i] && !sources_[i].image) todo.push_back(i);

    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k; (k = next.fetch_add(1)) < todo.size();) {
            Source& s = sources_[todo[k]];
            try {
                s.image = s.path.empty() ? decode_image(s.bytes, s.name) : load_image(s.path);
                s.bytes.clear();
                s.bytes.shrink_to_fit();
            } catch (const std::exception& e) {
                s.error = e.what();
            }
        }
    };
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = std::min<std::size_t>({todo.size(), hw, 8});
    if (threads <= 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (std::size_t i = 0; i < threads; ++i)
            pool.emplace_back(worker);
        for (auto& t : pool)
            t.join();
    }

    // Report each failed source once, naming the first material that wanted it.
    std::vector<char> reported(sources_.size(), 0);
    for (const auto& u : uses_) {
        const Source& s = sources_[std::size_t(u.source)];
        if (s.error.empty()) continue;
        if (u.strict)
            throw SceneError(log::format("{}: {} map for material '{}': {}", model, u.slot_name,
                                         u.material_name, s.error));
        if (reported[std::size_t(u.source)]) continue;
        reported[std::size_t(u.source)] = 1;
        const auto more = std::count_if(uses_.begin(), uses_.end(), [&](const Use& o) {
            return o.source == u.source && (o.material != u.material || o.slot != u.slot);
        });
        std::string msg =
            log::format("{}: texture for material '{}' ({}{}): {}; using a neutral fallback", model,
                        u.material_name, u.slot_name,
                        more ? log::format(" and {} more uses", more) : std::string(), s.error);
        log::warn("{}", msg);
        scene.warnings.push_back(msg);
    }

    // One TextureData per (source, colour space); the last one made from a source takes its
    // pixels instead of copying them (4k maps are 64 MiB each).
    std::map<std::pair<int, bool>, int> made;
    std::map<int, int> variants_left;
    {
        std::map<std::pair<int, bool>, char> keys;
        for (const auto& u : uses_)
            keys[{u.source, u.srgb}] = 1;
        for (const auto& [k, _] : keys)
            ++variants_left[k.first];
    }
    for (const auto& u : uses_) {
        Source& s = sources_[std::size_t(u.source)];
        if (!s.error.empty() || !s.image) continue;
        if (u.normal_from_bump && s.image->channels < 3) {
            const std::string msg = log::format(
                "{}: material '{}': bump map '{}' has {} channel(s), so it is a height map, not a "
                "normal map; ignored",
                model, u.material_name, s.name, s.image->channels);
            log::info("{}", msg);
            continue;
        }
        const auto key = std::make_pair(u.source, u.srgb);
        int index;
        if (auto it = made.find(key); it != made.end()) {
            index = it->second;
        } else {
            TextureData td;
            td.source = s.name;
            if (--variants_left[u.source] == 0)
                td.image = std::move(*s.image);
            else
                td.image = *s.image;
            td.srgb = u.srgb;
            scene.textures.push_back(std::move(td));
            index = made[key] = int(scene.textures.size()) - 1;
        }
        (scene.materials[std::size_t(u.material)].*(u.slot)).texture = index;
    }
}

}  // namespace facet
