#pragma once
// Small scans over raw JSON text that nlohmann does not offer: nesting depth (checked before
// parsing, so hostile nesting never reaches recursive code), byte offset → line:column, and an
// index from JSON pointer to the place of each node (for messages), which also finds duplicate
// object keys (nlohmann silently keeps the last).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace facet::graph {

struct TextPos {
    int line = 0, column = 0;  // 1-based; 0 = unknown
};

// Maximum nesting of [ and { outside strings; stops counting once above `limit` and returns
// the offset of the bracket that went too deep through `where`.
int json_depth(std::string_view text, int limit, std::size_t& where);

class JsonPositions {
public:
    JsonPositions() = default;
    explicit JsonPositions(std::string_view text);  // line table only; see index()

    // Records the place of every node down to `max_depth` (object members at their key).
    // Text must be valid JSON (parsed by nlohmann before). Duplicate keys are reported through
    // `duplicates` as (pointer, offset).
    void index(std::string_view text, int max_depth,
               std::vector<std::pair<std::string, std::size_t>>& duplicates);

    TextPos at_offset(std::size_t offset) const;
    TextPos find(const std::string& pointer) const;  // {0,0} if unknown

private:
    std::vector<std::size_t> line_starts_;
    std::unordered_map<std::string, std::uint32_t> offsets_;
};

// "/passes/2" + "inputs" → "/passes/2/inputs" with ~ and / escaped as the RFC says.
std::string pointer_append(const std::string& base, std::string_view key);
std::string pointer_append(const std::string& base, std::size_t index);

}  // namespace facet::graph
