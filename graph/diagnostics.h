#pragma once
// User-facing errors. Every message comes from the catalogue in errors.cpp (one table of codes,
// names and message templates), names the file and the place (JSON pointer, and line:column
// where known), says what was expected, and may carry a hint ("did you mean 'hdr'?").
#include <string>
#include <vector>

namespace facet::graph {

enum class ErrorCode {
    MalformedJson,         // E001 malformed-json
    SchemaViolation,       // E002 bad-field (wrong JSON type / missing key)
    UnknownPassType,       // E010 unknown-pass-type
    DuplicatePassName,     // E011 duplicate-pass-name
    UnknownSlot,           // E012 unknown-slot
    UnknownParam,          // E013 unknown-param
    ParamType,             // E014 param-type
    ParamRange,            // E015 param-range
    MissingRequiredInput,  // E016 missing-input
    NeverWritten,          // E017 never-written
    Cycle,                 // E018 cycle
    WrongKind,             // E019 wrong-kind (depth vs colour)
    SampleMismatch,        // E020 sample-mismatch (MSAA where single-sampled is needed, ...)
    DescConflict,          // E021 desc-conflict (explicit description contradicts the slot)
    MissingOutput,         // E022 missing-output
    UnknownOutput,         // E023 unknown-output
    DisabledProducer,  // E024 disabled-producer (required input whose only producer is disabled)
    BadRepeat,         // E025 bad-repeat
    BadResource,       // E026 bad-resource (format, size, samples)
    UnknownResource,   // E027 unknown-resource
    LimitExceeded,     // E028 limit (too many passes, too large...)
    ArrayMismatch,   // E029 array-mismatch (name[] where one resource is expected, or the reverse)
    BadOverride,     // E030 bad-override (--set / --disable)
    UnknownPass,     // E031 unknown-pass (--set / --disable naming no pass)
    BadLevel,        // E032 bad-level (a mip level the resource lacks, a level read and written)
    BadHistory,      // E033 bad-history (history nobody writes, .prev of a non-history, ...)
    BufferMismatch,  // E034 buffer-mismatch (a buffer bound to a texture slot, or the reverse)
};

struct Diagnostic {
    ErrorCode code{};
    std::string file;          // as given by the user
    std::string pointer;       // JSON pointer, "" for the whole file
    int line = 0, column = 0;  // 1-based, 0 = unknown
    std::string message;       // what is wrong and what was expected
    std::string hint;          // optional: "did you mean 'hdr'?", "insert an MSAAResolve pass"

    // "pipelines/x.json:12:5: /passes/2/inputs/hdr: error E012 unknown-slot: ... (did you mean
    // 'hdr'?)"
    std::string format() const;
};

const char* code_id(ErrorCode c);    // "E012"
const char* code_name(ErrorCode c);  // "unknown-slot"

// "did you mean" helper: the closest candidate by edit distance, or "" if none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// All diagnostics of one file, formatted one per line.
std::string format_all(const std::vector<Diagnostic>& diagnostics);

}  // namespace facet::graph
