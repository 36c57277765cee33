#include "app/render_batch.h"

#include <fstream>
#include <map>

#include "app/errors.h"

namespace facet::app {

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

bool is_png_name(const std::string& s) {
    const std::filesystem::path p(s);
    return p.extension() == ".png" || p.extension() == ".PNG";
}

void replace_all(std::string& s, const std::string& what, const std::string& with) {
    for (auto pos = s.find(what); pos != std::string::npos; pos = s.find(what, pos + with.size()))
        s.replace(pos, what.size(), with);
}

}  // namespace

std::vector<BatchEntry> collect_batch(const std::vector<std::string>& scenes,
                                      const std::optional<std::string>& list) {
    std::vector<BatchEntry> entries;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        if (scenes[i].empty()) throw input_error("--scene: empty path");
        entries.push_back({scenes[i], "--scene #" + std::to_string(i + 1)});
    }
    if (list) {
        if (list->empty()) throw input_error("--scene-list: empty path");
        std::ifstream in(*list, std::ios::binary);
        std::error_code ec;
        if (!in || std::filesystem::is_directory(*list, ec))
            throw input_error("--scene-list " + *list + ": cannot read the file");
        const std::filesystem::path base = std::filesystem::path(*list).parent_path();
        std::string line;
        std::size_t models = 0;
        for (int n = 1; std::getline(in, line); ++n) {
            const std::string text = trim(line);
            if (text.empty() || text[0] == '#') continue;
            std::filesystem::path p = std::filesystem::u8path(text);
            if (p.is_relative()) p = base / p;
            const std::string origin = *list + ":" + std::to_string(n);
            // Checked now, so a typo on line 40 fails before 39 models have rendered.
            if (!std::filesystem::exists(p, ec))
                throw input_error(origin + ": model '" + text + "' not found (looked for " +
                                  p.string() + "; relative paths start at the list's folder)");
            if (!std::filesystem::is_regular_file(p, ec))
                throw input_error(origin + ": '" + text +
                                  "' is not a file (expected one model path per line)");
            entries.push_back({p.string(), origin});
            ++models;
        }
        if (models == 0)
            throw input_error("--scene-list " + *list +
                              ": no models in the file (one path per line; '#' starts a comment)");
    }
    // Several models: a missing one fails before any renders, as in a list. One model keeps
    // the loader's own message.
    for (const auto& e : entries) {
        std::error_code ec;
        if (entries.size() > 1 && e.origin.starts_with("--scene #") &&
            !std::filesystem::exists(e.path, ec))
            throw input_error(e.origin + " " + e.path + ": file not found");
    }
    if (entries.empty()) entries.push_back({"", "the built-in scene"});
    return entries;
}

bool has_placeholder(const std::string& pattern) {
    return pattern.find("{name}") != std::string::npos ||
           pattern.find("{dir}") != std::string::npos ||
           pattern.find("{index}") != std::string::npos;
}

std::string expand_pattern(const std::string& pattern, const BatchEntry& entry, std::size_t index) {
    const std::filesystem::path p(entry.path);
    const std::string name = entry.path.empty() ? "default" : p.stem().string();
    std::string dir = p.parent_path().filename().string();
    if (dir.empty() || dir == "." || dir == "..") dir = "model";
    std::string s = pattern;
    replace_all(s, "{name}", name);
    replace_all(s, "{dir}", dir);
    replace_all(s, "{index}", std::to_string(index + 1));
    return s;
}

std::vector<std::filesystem::path> batch_outputs(const std::vector<BatchEntry>& entries,
                                                 const std::optional<std::string>& out) {
    std::string pattern;
    if (entries.size() <= 1) {
        pattern = out.value_or("out/frame.png");
        if (!is_png_name(pattern))
            throw input_error("--out " + pattern + ": the frame is written as PNG; name it *.png");
    } else if (!out) {
        pattern = "out/{name}.png";
    } else if (!is_png_name(*out)) {
        pattern = (std::filesystem::path(*out) / "{name}.png").string();  // a folder
    } else if (!has_placeholder(*out)) {
        throw input_error("--out " + *out + ": " + std::to_string(entries.size()) +
                          " models would overwrite one file; give a folder or a pattern with "
                          "{name}, {dir} or {index} (e.g. --out out/{name}.png)");
    } else {
        pattern = *out;
    }
    std::vector<std::filesystem::path> paths;
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const std::string path = expand_pattern(pattern, entries[i], i);
        const std::string key = std::filesystem::path(path).lexically_normal().string();
        if (auto it = seen.find(key); it != seen.end())
            throw input_error("--out " + pattern + ": " + entries[it->second].origin + " and " +
                              entries[i].origin + " would both write " + path +
                              " (use {dir} or {index} in the pattern)");
        seen[key] = i;
        paths.emplace_back(path);
    }
    return paths;
}

}  // namespace facet::app
