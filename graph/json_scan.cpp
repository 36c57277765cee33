#include "graph/json_scan.h"

#include <algorithm>
#include <unordered_set>

namespace facet::graph {

int json_depth(std::string_view text, int limit, std::size_t& where) {
    int depth = 0, max_depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
            continue;
        }
        if (c == '"')
            in_string = true;
        else if (c == '[' || c == '{') {
            if (++depth > max_depth) max_depth = depth;
            if (depth > limit) {
                where = i;
                return depth;
            }
        } else if (c == ']' || c == '}') {
            if (depth > 0) --depth;
        }
    }
    return max_depth;
}

std::string pointer_append(const std::string& base, std::string_view key) {
    std::string p = base;
    p.reserve(base.size() + key.size() + 1);
    p += '/';
    for (const char c : key) {
        if (c == '~')
            p += "~0";
        else if (c == '/')
            p += "~1";
        else
            p += c;
    }
    return p;
}

std::string pointer_append(const std::string& base, std::size_t index) {
    return base + "/" + std::to_string(index);
}

JsonPositions::JsonPositions(std::string_view text) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') line_starts_.push_back(i + 1);
}

TextPos JsonPositions::at_offset(std::size_t offset) const {
    if (line_starts_.empty()) return {};
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const std::size_t line = std::size_t(it - line_starts_.begin());  // 1-based
    const std::size_t start = line_starts_[line - 1];
    return {int(line), int(offset - start + 1)};
}

TextPos JsonPositions::find(const std::string& pointer) const {
    const auto it = offsets_.find(pointer);
    return it == offsets_.end() ? TextPos{} : at_offset(it->second);
}

namespace {

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += char(cp);
    } else if (cp < 0x800) {
        out += char(0xC0 | (cp >> 6));
        out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += char(0xE0 | (cp >> 12));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    } else {
        out += char(0xF0 | (cp >> 18));
        out += char(0x80 | ((cp >> 12) & 0x3F));
        out += char(0x80 | ((cp >> 6) & 0x3F));
        out += char(0x80 | (cp & 0x3F));
    }
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

struct Scanner {
    std::string_view t;
    std::size_t p = 0;

    bool at_end() const { return p >= t.size(); }
    void ws() {
        while (p < t.size() && (t[p] == ' ' || t[p] == '\t' || t[p] == '\n' || t[p] == '\r'))
            ++p;
    }
    std::uint32_t hex4() {
        std::uint32_t v = 0;
        for (int k = 0; k < 4 && p < t.size(); ++k, ++p) {
            const int h = hex_value(t[p]);
            v = v * 16 + std::uint32_t(h < 0 ? 0 : h);
        }
        return v;
    }
    // At a '"': returns the decoded string and moves past the closing quote.
    bool string(std::string* out) {
        if (p >= t.size() || t[p] != '"') return false;
        ++p;
        while (p < t.size()) {
            const char c = t[p++];
            if (c == '"') return true;
            if (c != '\\') {
                if (out) *out += c;
                continue;
            }
            if (p >= t.size()) return false;
            const char e = t[p++];
            if (!out) {
                continue;
            }
            switch (e) {
            case 'b':
                *out += '\b';
                break;
            case 'f':
                *out += '\f';
                break;
            case 'n':
                *out += '\n';
                break;
            case 'r':
                *out += '\r';
                break;
            case 't':
                *out += '\t';
                break;
            case 'u': {
                std::uint32_t cp = hex4();
                if (cp >= 0xD800 && cp < 0xDC00 && p + 1 < t.size() && t[p] == '\\' &&
                    t[p + 1] == 'u') {
                    p += 2;
                    const std::uint32_t lo = hex4();
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                }
                append_utf8(*out, cp);
                break;
            }
            default:
                *out += e;
                break;
            }
        }
        return false;
    }
    void scalar() {
        while (p < t.size()) {
            const char c = t[p];
            if (c == ',' || c == ']' || c == '}' || c == ' ' || c == '\t' || c == '\n' || c == '\r')
                break;
            ++p;
        }
    }
};

}  // namespace

void JsonPositions::index(std::string_view text, int max_depth,
                          std::vector<std::pair<std::string, std::size_t>>& duplicates) {
    // Enough for any pipeline; a hostile file just loses positions beyond it.
    constexpr std::size_t kMaxEntries = 500000;
    struct Frame {
        bool object;
        std::size_t index = 0;
        std::size_t base_len;
        std::unordered_set<std::string> keys;
    };
    Scanner s{text};
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") s.p = 3;
    std::vector<Frame> frames;
    std::string ptr;
    auto record = [&](std::size_t offset) {
        if (int(frames.size()) <= max_depth && offsets_.size() < kMaxEntries)
            offsets_.emplace(ptr, std::uint32_t(offset));
    };
    s.ws();
    if (s.at_end()) return;
    record(s.p);
    // The value at s.p: containers push a frame; scalars are skipped.
    auto enter_value = [&]() -> bool {
        if (s.at_end()) return false;
        const char c = s.t[s.p];
        if (c == '{' || c == '[') {
            frames.push_back(Frame{c == '{', 0, ptr.size(), {}});
            ++s.p;
            s.ws();
            if (s.at_end()) return false;
            if (s.t[s.p] == '}' || s.t[s.p] == ']') {
                ++s.p;
                frames.pop_back();
                return true;  // empty container: done with this value
            }
            return true;
        }
        if (c == '"') return s.string(nullptr);
        s.scalar();
        return true;
    };
    // Begins the next element of the innermost container (s.p at its first character).
    auto begin_element = [&]() -> bool {
        Frame& f = frames.back();
        ptr.resize(f.base_len);
        if (f.object) {
            const std::size_t key_at = s.p;
            std::string key;
            if (!s.string(&key)) return false;
            ptr = pointer_append(ptr, key);
            if (!f.keys.insert(key).second) duplicates.emplace_back(ptr, key_at);
            s.ws();
            if (s.at_end() || s.t[s.p] != ':') return false;
            ++s.p;
            s.ws();
            record(key_at);
        } else {
            ptr = pointer_append(ptr, f.index);
            record(s.p);
        }
        return true;
    };
    const std::size_t depth_before = frames.size();
    if (!enter_value()) return;
    // A frame just pushed (non-empty container) needs its first element.
    bool need_element = frames.size() > depth_before;
    while (!frames.empty()) {
        if (need_element) {
            if (!begin_element()) return;
            const std::size_t d = frames.size();
            if (!enter_value()) return;
            need_element = frames.size() > d;
            continue;
        }
        s.ws();
        if (s.at_end()) return;
        Frame& f = frames.back();
        const char c = s.t[s.p++];
        if (c == ',') {
            ++f.index;
            s.ws();
            need_element = true;
        } else {  // '}' or ']'
            ptr.resize(f.base_len);
            frames.pop_back();
        }
    }
}

}  // namespace facet::graph
