#pragma once
// The error catalogue's message side: every user-facing message is one of these templates
// (errors.cpp holds the one table of codes, names and templates). Code that reports an error
// picks a Msg and supplies the arguments; the wording lives only in the table.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "graph/diagnostics.h"

namespace facet::graph {

struct SourceLoc;

enum class Msg {
    // E001
    JsonSyntax,
    Unreadable,
    // E002
    WrongType,
    MissingField,
    UnknownField,
    DuplicateKey,
    BadName,
    // E010 .. E034
    UnknownPassType,
    DuplicatePassName,
    UnknownSlot,
    UnknownParam,
    ParamType,
    ParamRange,
    MissingInput,
    NeverWritten,
    SelfReadFirst,
    Cycle,
    WrongKind,
    NeedsSingleSample,
    NeedsMultiSample,
    AttachmentSamples,
    DescConflict,
    WriterConflict,
    MissingOutput,
    UnknownOutput,
    OutputArray,
    DisabledProducer,
    DisabledOutput,
    BadRepeat,
    UnknownFormat,
    BadSize,
    SizeRange,
    ResolvedSizeRange,
    BadSamples,
    BadLayers,
    BadScale,
    NoDescription,
    AttachmentSize,
    WrittenTwice,
    UnusedResource,
    TooManyPasses,
    TooManyResources,
    TooManyInstances,
    FileTooLarge,
    TooDeep,
    TooManyErrors,
    BadScreen,
    TooManyElements,
    ArrayInputNeedsArray,
    ArrayInputNotArray,
    ArrayOutputNoRepeat,
    ArrayOutputNeedsArray,
    BadOverrideSyntax,
    BadOverride,
    UnknownPass,
    BadMips,
    BadLevelRef,
    LevelRange,
    LevelOfArray,
    LevelFeedback,
    MipsOverChain,
    MipsMultisample,
    MipsOnArray,
    HistoryNotWritten,
    PrevOfNonHistory,
    PrevWritten,
    PrevOfPart,
    HistoryMultisample,
    HistoryShape,
    BufferMismatch,
    BadBufferBytes,
    BufferField,
};

// The catalogue row of one message: which code it reports and its template ("{0}", "{1}", ...).
ErrorCode msg_code(Msg m);
const char* msg_template(Msg m);
// Fills a template: "{0}" .. "{9}" are replaced by args; "{{" is a literal brace.
std::string render(Msg m, const std::vector<std::string>& args);

// One-line description of a code for the generated docs ("a pass names a slot its type lacks").
const char* code_summary(ErrorCode c);
// Every code, in catalogue order (for docs and tests).
const std::vector<ErrorCode>& all_codes();

// Collects the diagnostics of one file, caps their number (a hostile file cannot make millions)
// and drops exact repeats (the instances of a repeated pass report the same problem once).
class DiagnosticSink {
public:
    static constexpr std::size_t kMaxDiagnostics = 100;
    DiagnosticSink(std::vector<Diagnostic>& out, std::string file);
    // Returns the added diagnostic (or a dummy once the cap is reached) so callers can set a hint.
    Diagnostic& add(Msg m, const SourceLoc& loc, const std::vector<std::string>& args,
                    std::string hint = {});
    Diagnostic& add(Msg m, const std::string& pointer, int line, int column,
                    const std::vector<std::string>& args, std::string hint = {});
    std::size_t count() const { return out_.size() - start_; }
    bool full() const { return full_; }
    const std::string& file() const { return file_; }
    // Removes exact duplicates (same code, place, message and hint), keeping the first.
    void dedupe();

private:
    std::vector<Diagnostic>& out_;
    std::string file_;
    std::size_t start_;
    bool full_ = false;
    Diagnostic dummy_;
};

// "did you mean 'x'?" or "" when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// "a, b, c" (at most `max` names, then "...").
std::string join_names(const std::vector<std::string>& names, std::size_t max = 12);
// Concatenation without `"literal" + std::string&&`, which GCC 12 at -O3 misreports as an
// overlapping memcpy (-Wrestrict, a known false positive).
template <typename... Parts> std::string cat(const Parts&... parts) {
    std::string s;
    (s.append(std::string_view(parts)), ...);
    return s;
}
// 'x' quoted for messages.
std::string squote(std::string_view s);

}  // namespace facet::graph
