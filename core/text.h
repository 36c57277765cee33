#pragma once
// Small text helpers shared by the importers and the command line.
#include <cctype>
#include <string>
#include <string_view>

namespace facet {

// ASCII lower case (file extensions, option names): locale-independent by design.
inline std::string ascii_lower(std::string_view s) {
    std::string out(s);
    for (auto& c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace facet
