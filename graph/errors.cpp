// The error catalogue: one table of codes (id, name, summary) and one of message templates.
// Every user-facing message of the compiler and the parser comes from here, so wording stays
// consistent and tests can match exact texts.
#include "graph/errors.h"

#include <algorithm>
#include <array>
#include <tuple>

#include "graph/pipeline_desc.h"

namespace facet::graph {
namespace {

struct CodeRow {
    ErrorCode code;
    const char* id;
    const char* name;
    const char* summary;
};

constexpr std::array kCodes = {
    CodeRow{ErrorCode::MalformedJson, "E001", "malformed-json",
            "the file is not valid JSON (or cannot be read)"},
    CodeRow{ErrorCode::SchemaViolation, "E002", "bad-field",
            "a field has the wrong JSON type, is missing, unknown or repeated"},
    CodeRow{ErrorCode::UnknownPassType, "E010", "unknown-pass-type",
            "a pass names a type that is not registered"},
    CodeRow{ErrorCode::DuplicatePassName, "E011", "duplicate-pass-name", "two passes share a name"},
    CodeRow{ErrorCode::UnknownSlot, "E012", "unknown-slot",
            "a pass binds a slot its type does not declare"},
    CodeRow{ErrorCode::UnknownParam, "E013", "unknown-param",
            "a pass sets a param its type does not declare"},
    CodeRow{ErrorCode::ParamType, "E014", "param-type", "a param value has the wrong type"},
    CodeRow{ErrorCode::ParamRange, "E015", "param-range",
            "a param value is out of range or not one of the choices"},
    CodeRow{ErrorCode::MissingRequiredInput, "E016", "missing-input",
            "a required slot is not bound"},
    CodeRow{ErrorCode::NeverWritten, "E017", "never-written",
            "a resource is read but no pass writes it"},
    CodeRow{ErrorCode::Cycle, "E018", "cycle", "passes depend on each other in a cycle"},
    CodeRow{ErrorCode::WrongKind, "E019", "wrong-kind",
            "a depth resource is bound to a colour slot or the reverse"},
    CodeRow{ErrorCode::SampleMismatch, "E020", "sample-mismatch",
            "a multisampled resource is bound where single-sampled is needed, or the reverse"},
    CodeRow{ErrorCode::DescConflict, "E021", "desc-conflict",
            "an explicit resource description contradicts what a slot produces"},
    CodeRow{ErrorCode::MissingOutput, "E022", "missing-output", "the pipeline has no output"},
    CodeRow{ErrorCode::UnknownOutput, "E023", "unknown-output",
            "the output names a resource no pass writes"},
    CodeRow{ErrorCode::DisabledProducer, "E024", "disabled-producer",
            "a required input (or the output) is only written by a disabled pass"},
    CodeRow{ErrorCode::BadRepeat, "E025", "bad-repeat", "a pass repeats over an unknown set"},
    CodeRow{ErrorCode::BadResource, "E026", "bad-resource",
            "a resource has a bad or missing format, size, sample count or layer count"},
    CodeRow{ErrorCode::UnknownResource, "E027", "unknown-resource",
            "a described resource is used by no pass"},
    CodeRow{ErrorCode::LimitExceeded, "E028", "limit",
            "the input exceeds a limit (passes, resources, nesting, size, errors)"},
    CodeRow{ErrorCode::ArrayMismatch, "E029", "array-mismatch",
            "an array (name[]) is bound where one resource is expected, or the reverse"},
    CodeRow{ErrorCode::BadOverride, "E030", "bad-override",
            "a --set assignment is malformed or its value does not fit the param"},
    CodeRow{ErrorCode::UnknownPass, "E031", "unknown-pass",
            "--set or --disable names no pass of the pipeline"},
    CodeRow{ErrorCode::BadLevel, "E032", "bad-level",
            "a pass names a mip level its resource does not have, or reads and writes one level"},
    CodeRow{ErrorCode::BadHistory, "E033", "bad-history",
            "a history resource nobody writes or of an unsupported kind, or a bad '.prev' read"},
    CodeRow{ErrorCode::BufferMismatch, "E034", "buffer-mismatch",
            "a buffer is bound to a texture slot, or a texture to a buffer slot"},
};

struct MsgRow {
    Msg msg;
    ErrorCode code;
    const char* text;
};

// {0}..{9} are arguments; "pass {1}" arguments are labels like 'forward' (PBRForward).
constexpr std::array kMessages = {
    MsgRow{Msg::JsonSyntax, ErrorCode::MalformedJson, "malformed JSON: {0}"},
    MsgRow{Msg::Unreadable, ErrorCode::MalformedJson, "cannot read the file: {0}"},
    MsgRow{Msg::WrongType, ErrorCode::SchemaViolation, "{0} must be {1}, not {2}"},
    MsgRow{Msg::MissingField, ErrorCode::SchemaViolation, "missing required field '{0}' in {1}"},
    MsgRow{Msg::UnknownField, ErrorCode::SchemaViolation,
           "unknown field '{0}' in {1}; expected one of {2}"},
    MsgRow{Msg::DuplicateKey, ErrorCode::SchemaViolation, "duplicate key '{0}'"},
    MsgRow{Msg::BadName, ErrorCode::SchemaViolation,
           "invalid {0} name '{1}': use letters, digits, '_' and '-'"},
    MsgRow{Msg::UnknownPassType, ErrorCode::UnknownPassType, "unknown pass type '{0}'"},
    MsgRow{Msg::DuplicatePassName, ErrorCode::DuplicatePassName,
           "duplicate pass name '{0}' (first used at {1})"},
    MsgRow{Msg::UnknownSlot, ErrorCode::UnknownSlot,
           "pass {0} has no {1} slot '{2}'; its {1} slots: {3}"},
    MsgRow{Msg::UnknownParam, ErrorCode::UnknownParam,
           "pass {0} has no param '{1}'; its params: {2}"},
    MsgRow{Msg::ParamType, ErrorCode::ParamType, "param '{0}' of pass {1} must be {2}, not {3}"},
    MsgRow{Msg::ParamRange, ErrorCode::ParamRange, "param '{0}' of pass {1} is {2}, expected {3}"},
    MsgRow{Msg::MissingInput, ErrorCode::MissingRequiredInput,
           "pass {0} has no input for its required slot '{1}'"},
    MsgRow{Msg::NeverWritten, ErrorCode::NeverWritten,
           "resource '{0}' is read by pass '{1}' but no pass writes it"},
    MsgRow{Msg::SelfReadFirst, ErrorCode::NeverWritten,
           "resource '{0}' is read and written by pass '{1}', but no pass before it writes it"},
    MsgRow{Msg::Cycle, ErrorCode::Cycle, "cycle: {0}"},
    MsgRow{Msg::WrongKind, ErrorCode::WrongKind,
           "slot '{0}' of pass {1} takes a {2} resource, but '{3}' is {4}"},
    MsgRow{Msg::NeedsSingleSample, ErrorCode::SampleMismatch,
           "slot '{0}' of pass {1} needs a single-sampled resource, but '{2}' has {3} samples"},
    MsgRow{Msg::NeedsMultiSample, ErrorCode::SampleMismatch,
           "slot '{0}' of pass {1} needs a multisampled resource, but '{2}' has 1 sample"},
    MsgRow{Msg::AttachmentSamples, ErrorCode::SampleMismatch,
           "the attachments of pass {0} differ in samples: {1}"},
    MsgRow{Msg::DescConflict, ErrorCode::DescConflict,
           "resource '{0}' is described with {1} {2}, but slot '{3}' of pass {4} produces {5}"},
    MsgRow{Msg::WriterConflict, ErrorCode::DescConflict,
           "resource '{0}' gets {1} {2} from slot '{3}' of pass {4}, but {5} from slot '{6}' of "
           "pass {7}"},
    MsgRow{Msg::MissingOutput, ErrorCode::MissingOutput, "the pipeline has no \"output\""},
    MsgRow{Msg::UnknownOutput, ErrorCode::UnknownOutput, "output '{0}' is not written by any pass"},
    MsgRow{Msg::OutputArray, ErrorCode::UnknownOutput,
           "output '{0}' names an array; the output is one resource"},
    MsgRow{Msg::DisabledProducer, ErrorCode::DisabledProducer,
           "pass {0} reads '{1}' through its required slot '{2}', but the only pass writing it, "
           "'{3}', is disabled"},
    MsgRow{Msg::DisabledOutput, ErrorCode::DisabledProducer,
           "output '{0}' is only written by the disabled pass '{1}'"},
    MsgRow{Msg::BadRepeat, ErrorCode::BadRepeat, "unknown repeat '{0}'; the host's sets are {1}"},
    MsgRow{Msg::UnknownFormat, ErrorCode::BadResource, "unknown format '{0}'; expected one of {1}"},
    MsgRow{Msg::BadSize, ErrorCode::BadResource,
           "size must be \"screen\", [width, height] or {\"scale\": s}, not {0}"},
    MsgRow{Msg::SizeRange, ErrorCode::BadResource, "{0} is {1}, expected 1..16384"},
    MsgRow{Msg::ResolvedSizeRange, ErrorCode::BadResource,
           "resource '{0}' would be {1}, expected 1..16384 pixels on each side"},
    MsgRow{Msg::BadSamples, ErrorCode::BadResource, "samples must be 1, 2, 4 or 8, not {0}"},
    MsgRow{Msg::BadLayers, ErrorCode::BadResource, "layers must be 1..2048, not {0}"},
    MsgRow{Msg::BadScale, ErrorCode::BadResource, "scale must be a number in (0, 16], not {0}"},
    MsgRow{Msg::NoDescription, ErrorCode::BadResource,
           "resource '{0}' has no format: describe it under \"resources\" (slot '{1}' of pass {2} "
           "does not describe it)"},
    MsgRow{Msg::AttachmentSize, ErrorCode::BadResource,
           "the attachments of pass {0} differ in size: {1}"},
    MsgRow{Msg::WrittenTwice, ErrorCode::BadResource,
           "pass {0} writes '{1}' through two slots, '{2}' and '{3}'"},
    MsgRow{Msg::UnusedResource, ErrorCode::UnknownResource,
           "resource '{0}' is described but no pass reads or writes it"},
    MsgRow{Msg::TooManyPasses, ErrorCode::LimitExceeded, "{0} passes exceed the limit of {1}"},
    MsgRow{Msg::TooManyResources, ErrorCode::LimitExceeded,
           "{0} resources exceed the limit of {1}"},
    MsgRow{Msg::TooManyInstances, ErrorCode::LimitExceeded,
           "repeat expands the pipeline to {0} pass instances, more than the limit of {1}"},
    MsgRow{Msg::FileTooLarge, ErrorCode::LimitExceeded,
           "the file has {0} bytes, more than the limit of {1}"},
    MsgRow{Msg::TooDeep, ErrorCode::LimitExceeded, "JSON nested deeper than {0} levels"},
    MsgRow{Msg::TooManyErrors, ErrorCode::LimitExceeded, "too many errors; stopping after {0}"},
    MsgRow{Msg::BadScreen, ErrorCode::LimitExceeded, "screen size {0} is outside 1..16384"},
    MsgRow{Msg::TooManyElements, ErrorCode::LimitExceeded,
           "repeat set {0} has {1} elements, more than the limit of {2}"},
    MsgRow{Msg::ArrayInputNeedsArray, ErrorCode::ArrayMismatch,
           "slot '{0}' of pass {1} takes an array: write '{2}[]'"},
    MsgRow{Msg::ArrayInputNotArray, ErrorCode::ArrayMismatch,
           "slot '{0}' of pass {1} takes one resource, not the array '{2}[]'"},
    MsgRow{Msg::ArrayOutputNoRepeat, ErrorCode::ArrayMismatch,
           "pass {0} writes the array '{1}[]' but has no \"repeat\""},
    MsgRow{Msg::ArrayOutputNeedsArray, ErrorCode::ArrayMismatch,
           "slot '{0}' of the repeated pass {1} writes one element per instance: write '{2}[]'"},
    MsgRow{Msg::BadOverrideSyntax, ErrorCode::BadOverride,
           "--set expects PASS.PARAM=VALUE, not '{0}'"},
    MsgRow{Msg::BadOverride, ErrorCode::BadOverride, "--set {0}: {1}"},
    MsgRow{Msg::UnknownPass, ErrorCode::UnknownPass, "no pass named '{0}'"},
    MsgRow{Msg::BadMips, ErrorCode::BadResource, "mips must be 1..15 or \"full\", not {0}"},
    MsgRow{Msg::BadLevelRef, ErrorCode::BadLevel,
           "bad mip level reference '{0}': expected NAME.mip[k] or NAME.mip[first..last] with "
           "0 <= first <= last <= {1}"},
    MsgRow{Msg::LevelRange, ErrorCode::BadLevel,
           "'{0}' names levels {1} of '{2}', which has levels 0..{3}"},
    MsgRow{Msg::LevelOfArray, ErrorCode::BadLevel,
           "'{0}' names mip levels of an array; array elements have one level"},
    MsgRow{Msg::LevelFeedback, ErrorCode::BadLevel,
           "pass {0} reads and writes level {1} of '{2}': a level cannot be sampled while it is "
           "rendered"},
    MsgRow{Msg::MipsOverChain, ErrorCode::BadResource,
           "resource '{0}' has {1} mips, but its full chain at {2} has {3}"},
    MsgRow{Msg::MipsMultisample, ErrorCode::BadResource,
           "resource '{0}' has {1} samples and {2} mips; a multisampled texture has one level"},
    MsgRow{Msg::MipsOnArray, ErrorCode::BadResource,
           "resource '{0}' is an array written by a repeated pass and cannot have mips ({1})"},
    MsgRow{Msg::HistoryNotWritten, ErrorCode::BadHistory,
           "resource '{0}' is declared \"history\" but no enabled pass writes it"},
    MsgRow{Msg::PrevOfNonHistory, ErrorCode::BadHistory,
           "pass {0} reads '{1}.prev', but '{1}' is not declared \"history\": true"},
    MsgRow{Msg::PrevWritten, ErrorCode::BadHistory,
           "pass {0} writes '{1}.prev': the previous frame is read-only (write '{1}')"},
    MsgRow{Msg::PrevOfPart, ErrorCode::BadHistory,
           "'{0}' reads the previous frame of {1}; a history resource is one whole texture"},
    MsgRow{Msg::HistoryMultisample, ErrorCode::BadHistory,
           "history resource '{0}' has {1} samples; history is single-sampled (resolve first)"},
    MsgRow{Msg::HistoryShape, ErrorCode::BadHistory,
           "history resource '{0}' cannot be {1}; history is one single-level 2D texture"},
    MsgRow{Msg::BufferMismatch, ErrorCode::BufferMismatch,
           "slot '{0}' of pass {1} takes a {2}, but '{3}' is {4}"},
    MsgRow{Msg::BadBufferBytes, ErrorCode::BadResource,
           "buffer '{0}' has {1} bytes, expected a whole number in 1..{2}"},
    MsgRow{Msg::BufferField, ErrorCode::BadResource,
           "resource '{0}' is a buffer (\"bytes\") and cannot have '{1}'; a buffer has only a "
           "size in bytes (and may be history)"},
};

const CodeRow& code_row(ErrorCode c) {
    for (const auto& r : kCodes)
        if (r.code == c) return r;
    return kCodes[0];
}
const MsgRow& msg_row(Msg m) {
    for (const auto& r : kMessages)
        if (r.msg == m) return r;
    return kMessages[0];
}

// Edit distance counting a swap of neighbours as one edit (optimal string alignment: "hrd" is
// one edit from "hdr"), giving up (returning limit + 1) once it must exceed `limit`.
std::size_t bounded_distance(std::string_view a, std::string_view b, std::size_t limit) {
    const std::size_t n = a.size(), m = b.size();
    if ((n > m ? n - m : m - n) > limit) return limit + 1;
    std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j)
        prev[j] = j;
    std::size_t prev_min = 0;
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        std::size_t row_min = cur[0];
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
            row_min = std::min(row_min, cur[j]);
        }
        // A swap reaches back two rows, so both must be over the limit to give up.
        if (row_min > limit && prev_min > limit) return limit + 1;
        prev_min = row_min;
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[m];
}

char lower(char c) {
    return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
}
std::string lowered(std::string_view s) {
    std::string r(s);
    for (auto& c : r)
        c = lower(c);
    return r;
}

}  // namespace

const char* code_id(ErrorCode c) {
    return code_row(c).id;
}
const char* code_name(ErrorCode c) {
    return code_row(c).name;
}
const char* code_summary(ErrorCode c) {
    return code_row(c).summary;
}
const std::vector<ErrorCode>& all_codes() {
    static const std::vector<ErrorCode> codes = [] {
        std::vector<ErrorCode> v;
        for (const auto& r : kCodes)
            v.push_back(r.code);
        return v;
    }();
    return codes;
}

ErrorCode msg_code(Msg m) {
    return msg_row(m).code;
}
const char* msg_template(Msg m) {
    return msg_row(m).text;
}

std::string render(Msg m, const std::vector<std::string>& args) {
    const std::string_view t = msg_template(m);
    std::string out;
    out.reserve(t.size() + 32);
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] == '{' && i + 2 < t.size() && t[i + 1] >= '0' && t[i + 1] <= '9' &&
            t[i + 2] == '}') {
            const std::size_t k = std::size_t(t[i + 1] - '0');
            if (k < args.size()) out += args[k];
            i += 2;
        } else {
            out += t[i];
        }
    }
    return out;
}

std::string Diagnostic::format() const {
    std::string s;
    if (!file.empty()) {
        s += file;
        if (line > 0) s += cat(":", std::to_string(line), ":", std::to_string(column));
        s += ": ";
    }
    if (!pointer.empty()) s += cat(pointer, ": ");
    s += "error ";
    s += code_id(code);
    s += " ";
    s += code_name(code);
    s += ": ";
    s += message;
    if (!hint.empty()) {
        s += " (";
        s += hint;
        s += ')';
    }
    return s;
}

std::string format_all(const std::vector<Diagnostic>& diagnostics) {
    std::string s;
    for (const auto& d : diagnostics) {
        s += d.format();
        s += '\n';
    }
    return s;
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
    // Long words are not typos of short names, and bounding the length bounds the work.
    if (word.empty() || word.size() > 64) return {};
    const std::size_t limit = word.size() <= 3 ? 1 : word.size() <= 6 ? 2 : 3;
    const std::string w = lowered(word);
    std::string best;
    std::size_t best_d = limit + 1;
    for (const auto& c : candidates) {
        if (c.empty() || c.size() > 64) continue;
        const std::size_t d = bounded_distance(w, lowered(c), limit);
        if (d < best_d || (d == best_d && d <= limit && c < best)) {
            best_d = d;
            best = c;
        }
    }
    return best_d <= limit ? best : std::string{};
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string m = closest_match(word, candidates);
    if (m.empty()) return {};
    std::string s = "did you mean ";
    s += squote(m);
    s += '?';
    return s;
}

std::string join_names(const std::vector<std::string>& names, std::size_t max) {
    if (names.empty()) return "none";
    std::string s;
    for (std::size_t i = 0; i < names.size() && i < max; ++i) {
        if (i) s += ", ";
        s += names[i];
    }
    if (names.size() > max) s += ", ...";
    return s;
}

std::string squote(std::string_view s) {
    std::string q;
    q.reserve(s.size() + 2);
    q += '\'';
    q += s;
    q += '\'';
    return q;
}

DiagnosticSink::DiagnosticSink(std::vector<Diagnostic>& out, std::string file)
    : out_(out), file_(std::move(file)), start_(out.size()) {}

Diagnostic& DiagnosticSink::add(Msg m, const SourceLoc& loc, const std::vector<std::string>& args,
                                std::string hint) {
    return add(m, loc.pointer, loc.line, loc.column, args, std::move(hint));
}

Diagnostic& DiagnosticSink::add(Msg m, const std::string& pointer, int line, int column,
                                const std::vector<std::string>& args, std::string hint) {
    if (full_) return dummy_ = Diagnostic{};
    if (count() >= kMaxDiagnostics) {
        dedupe();  // repeats of a repeated pass may have filled it
        if (count() >= kMaxDiagnostics) {
            full_ = true;
            Diagnostic d;
            d.code = msg_code(Msg::TooManyErrors);
            d.file = file_;
            d.message = render(Msg::TooManyErrors, {std::to_string(kMaxDiagnostics)});
            out_.push_back(std::move(d));
            return dummy_ = Diagnostic{};
        }
    }
    Diagnostic d;
    d.code = msg_code(m);
    d.file = file_;
    d.pointer = pointer;
    d.line = line;
    d.column = column;
    d.message = render(m, args);
    d.hint = std::move(hint);
    out_.push_back(std::move(d));
    return out_.back();
}

void DiagnosticSink::dedupe() {
    std::vector<Diagnostic> kept;
    kept.reserve(out_.size() - start_);
    for (std::size_t i = start_; i < out_.size(); ++i) {
        const auto& d = out_[i];
        const bool seen = std::any_of(kept.begin(), kept.end(), [&](const Diagnostic& k) {
            return std::tie(k.code, k.pointer, k.message, k.hint) ==
                   std::tie(d.code, d.pointer, d.message, d.hint);
        });
        if (!seen) kept.push_back(d);
    }
    out_.resize(start_);
    for (auto& d : kept)
        out_.push_back(std::move(d));
}

}  // namespace facet::graph
