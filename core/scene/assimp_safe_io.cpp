#include "core/scene/assimp_safe_io.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/IOStream.hpp>
#include <assimp/MemoryIOWrapper.h>

#include <cctype>
#include <charconv>
#include <cstring>
#include <memory>
#include <string_view>

namespace facet::assimp_safe {

namespace {

bool is_blank(std::uint8_t c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Calls f(first, end) for each line: first = index of its first non-blank byte, end = index of
// its '\n' (or the size).
template <class Text, class F> void for_each_line(Text& text, F&& f) {
    std::size_t i = 0;
    while (i < text.size()) {
        std::size_t end = i;
        while (end < text.size() && text[end] != '\n')
            ++end;
        std::size_t first = i;
        while (first < end && is_blank(text[first]))
            ++first;
        if (!f(first, end)) return;
        i = end + 1;
    }
}

// The line's first token is `word` (followed by a blank or the end of the line).
template <class Text>
bool starts_with_word(const Text& text, std::size_t first, std::size_t end, std::string_view word) {
    if (end - first < word.size()) return false;
    if (std::memcmp(&text[first], word.data(), word.size()) != 0) return false;
    return first + word.size() == end || is_blank(text[first + word.size()]);
}

bool ends_with_mtl(const char* name) {
    const std::size_t n = std::strlen(name);
    if (n < 4) return false;
    std::string ext(name + n - 4);
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".mtl";
}

class SafeIOSystem : public Assimp::DefaultIOSystem {
public:
    SafeIOSystem(std::string replaced, std::vector<std::uint8_t> replacement)
        : replaced_(std::move(replaced)), replacement_(std::move(replacement)) {}

    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (file && !replaced_.empty() && replaced_ == file) {
            auto* copy = new std::uint8_t[replacement_.size() ? replacement_.size() : 1];
            if (!replacement_.empty()) std::memcpy(copy, replacement_.data(), replacement_.size());
            return new Assimp::MemoryIOStream(copy, replacement_.size(), /*own=*/true);
        }
        if (!file || !ends_with_mtl(file)) return DefaultIOSystem::Open(file, mode);
        std::unique_ptr<Assimp::IOStream> in(DefaultIOSystem::Open(file, mode));
        if (!in) return nullptr;
        std::vector<std::uint8_t> text(in->FileSize());
        if (!text.empty() && in->Read(text.data(), 1, text.size()) != text.size()) return nullptr;
        comment_out_orphan_mtl_statements(text);
        auto* copy = new std::uint8_t[text.size() ? text.size() : 1];
        if (!text.empty()) std::memcpy(copy, text.data(), text.size());
        return new Assimp::MemoryIOStream(copy, text.size(), /*own=*/true);
    }

private:
    std::string replaced_;
    std::vector<std::uint8_t> replacement_;
};

}  // namespace

void comment_out_orphan_mtl_statements(std::vector<std::uint8_t>& mtl) {
    for_each_line(mtl, [&](std::size_t first, std::size_t end) {
        if (first == end || mtl[first] == '#') return true;
        if (starts_with_word(mtl, first, end, "newmtl")) return false;  // the rest is safe
        mtl[first] = '#';
        return true;
    });
}

std::string obj_face_index_error(std::span<const std::uint8_t> obj) {
    // Pass 1: how many vertices the file defines (Assimp checks against the final count).
    long long total = 0;
    for_each_line(obj, [&](std::size_t first, std::size_t end) {
        total += starts_with_word(obj, first, end, "v") ? 1 : 0;
        return true;
    });
    // Pass 2: each face corner's vertex index (the number before its first '/').
    std::string error;
    long long so_far = 0, line = 0;
    for_each_line(obj, [&](std::size_t first, std::size_t end) {
        ++line;
        if (starts_with_word(obj, first, end, "v")) {
            ++so_far;
            return true;
        }
        if (!starts_with_word(obj, first, end, "f")) return true;
        std::size_t i = first + 1;
        while (i < end) {
            while (i < end && is_blank(obj[i]))
                ++i;
            if (i == end || obj[i] == '#') break;
            std::size_t token_end = i;
            while (token_end < end && !is_blank(obj[token_end]))
                ++token_end;
            long long index = 0;
            const char* b = reinterpret_cast<const char*>(&obj[i]);
            const char* e = reinterpret_cast<const char*>(obj.data()) + token_end;
            const auto [ptr, ec] = std::from_chars(b, e, index);
            if (ec == std::errc() && (ptr == e || *ptr == '/') && index != 0) {
                const long long resolved = index > 0 ? index - 1 : so_far + index;
                if (resolved < 0 || resolved >= total) {
                    error = "line " + std::to_string(line) + ": a face uses vertex " +
                            std::to_string(index) + ", but the file defines " +
                            std::to_string(total) + " vertices" +
                            (index < 0 ? " (" + std::to_string(so_far) + " before this line)" : "");
                    return false;
                }
            }
            i = token_end;
        }
        return true;
    });
    return error;
}

void comment_out_mtllib(std::vector<std::uint8_t>& obj) {
    for_each_line(obj, [&](std::size_t first, std::size_t end) {
        if (starts_with_word(obj, first, end, "mtllib")) obj[first] = '#';
        return true;
    });
}

Assimp::IOSystem* new_io_system(const std::string& replaced,
                                std::vector<std::uint8_t> replacement) {
    return new SafeIOSystem(replaced, std::move(replacement));
}

}  // namespace facet::assimp_safe
