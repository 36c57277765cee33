// JSON text → PipelineDesc. Checks JSON shape only (types, required fields, names, resource
// descriptions); pass types, slots and params are the compiler's job. Every node keeps its JSON
// pointer and line:column.
#include "graph/pipeline_desc.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graph/errors.h"
#include "graph/json_scan.h"
#include "graph/param_value.h"

namespace facet::graph {
namespace {

using ojson = nlohmann::ordered_json;

constexpr int kMaxJsonDepth = 64;
// Pointers are indexed down to /passes/N/inputs/slot and /resources/x/size/0.
constexpr int kIndexedDepth = 4;

// Forwards to nlohmann's DOM builder but keeps the byte position of an error (a number
// overflow, for one, is otherwise reported without a place).
class PositionedSax {
public:
    explicit PositionedSax(ojson& root) : dom_(root, false) {}
    using number_integer_t = ojson::number_integer_t;
    using number_unsigned_t = ojson::number_unsigned_t;
    using number_float_t = ojson::number_float_t;
    using string_t = ojson::string_t;
    using binary_t = ojson::binary_t;
    bool null() { return dom_.null(); }
    bool boolean(bool v) { return dom_.boolean(v); }
    bool number_integer(number_integer_t v) { return dom_.number_integer(v); }
    bool number_unsigned(number_unsigned_t v) { return dom_.number_unsigned(v); }
    bool number_float(number_float_t v, const string_t& s) { return dom_.number_float(v, s); }
    bool string(string_t& v) { return dom_.string(v); }
    bool binary(binary_t& v) { return dom_.binary(v); }
    bool start_object(std::size_t n) { return dom_.start_object(n); }
    bool key(string_t& v) { return dom_.key(v); }
    bool end_object() { return dom_.end_object(); }
    bool start_array(std::size_t n) { return dom_.start_array(n); }
    bool end_array() { return dom_.end_array(); }
    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::json::exception& e) {
        failed = true;
        // A number overflow is found after the whole token is read: point at its start.
        error_position =
            e.id == 406 && position >= token.size() ? position - token.size() + 1 : position;
        error_text = e.what();
        return false;
    }
    bool failed = false;
    std::size_t error_position = 0;
    std::string error_text;

private:
    nlohmann::detail::json_sax_dom_parser<ojson> dom_;
};

// "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..." →
// "syntax error ...": the place is reported by the diagnostic itself.
std::string strip_nlohmann_prefix(std::string what) {
    if (!what.empty() && what[0] == '[') {
        const auto close = what.find("] ");
        if (close != std::string::npos) what = what.substr(close + 2);
    }
    if (what.rfind("parse error", 0) == 0) {
        const auto colon = what.find(": ");
        if (colon != std::string::npos) what = what.substr(colon + 2);
    }
    return what;
}

std::string json_type_name(const ojson& v) {
    switch (v.type()) {
    case ojson::value_t::null:
        return "null";
    case ojson::value_t::boolean:
        return "a boolean";
    case ojson::value_t::string:
        return "a string";
    case ojson::value_t::array:
        return "an array";
    case ojson::value_t::object:
        return "an object";
    case ojson::value_t::binary:
        return "binary data";
    case ojson::value_t::discarded:
        return "nothing";
    default:
        return "a number";
    }
}

bool valid_name(std::string_view s) {
    if (s.empty()) return false;
    for (const char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-';
        if (!ok) return false;
    }
    return true;
}

// "hdr" or "probe_map[]".
bool valid_resource_ref(std::string_view s) {
    if (s.size() > 2 && s.substr(s.size() - 2) == "[]") s.remove_suffix(2);
    return valid_name(s);
}

// A level reference's suffix: ".mip[k]" or ".mip[a..b]" at the end of `ref`. Returns the
// position of ".mip[" (npos: none) and the levels (first > last or out of 0..kMaxMips-1: bad).
std::size_t mip_suffix(std::string_view ref, int& first, int& last) {
    const std::size_t at = ref.rfind(".mip[");
    if (at == std::string_view::npos) return at;
    first = last = -1;
    std::string_view body = ref.substr(at + 5);
    if (body.empty() || body.back() != ']') return at;
    body.remove_suffix(1);
    auto number = [](std::string_view t, int& out) {
        if (t.empty() || t.size() > 2) return false;
        int v = 0;
        for (const char c : t) {
            if (c < '0' || c > '9') return false;
            v = v * 10 + (c - '0');
        }
        out = v;
        return true;
    };
    const std::size_t dots = body.find("..");
    int a = -1, b = -1;
    const bool ok = dots == std::string_view::npos
                        ? number(body, a) && number(body, b)
                        : number(body.substr(0, dots), a) && number(body.substr(dots + 2), b);
    if (ok && a <= b && b < kMaxMips) {
        first = a;
        last = b;
    }
    return at;
}

std::optional<double> number_of(const ojson& v) {
    if (v.is_number_unsigned()) return double(v.get<std::uint64_t>());
    if (v.is_number_integer()) return double(v.get<std::int64_t>());
    if (v.is_number_float()) return v.get<double>();
    return std::nullopt;
}

std::string number_text(const ojson& v) {
    return v.dump(-1, ' ', false, ojson::error_handler_t::replace);
}

class Converter {
public:
    Converter(DiagnosticSink& sink, const JsonPositions& positions)
        : sink_(sink), positions_(positions) {}

    SourceLoc loc(const std::string& pointer) const {
        const TextPos p = positions_.find(pointer);
        return {pointer, p.line, p.column};
    }

    void wrong_type(const std::string& pointer, const std::string& what,
                    const std::string& expected, const ojson& got) {
        sink_.add(Msg::WrongType, loc(pointer), {what, expected, json_type_name(got)});
    }

    // Reports unknown keys of an object; keys starting with '_' are comments.
    void check_keys(const ojson& obj, const std::string& pointer, const std::string& what,
                    const std::vector<std::string>& known) {
        for (const auto& [key, value] : obj.items()) {
            (void)value;
            if (!key.empty() && key[0] == '_') continue;
            bool found = false;
            for (const auto& k : known)
                found = found || k == key;
            if (found) continue;
            sink_.add(Msg::UnknownField, loc(pointer_append(pointer, key)),
                      {key, what, join_names(known)}, did_you_mean(key, known));
        }
    }

    bool get_string(const ojson& obj, const char* key, const std::string& pointer,
                    std::string& out) {
        const auto it = obj.find(key);
        if (it == obj.end()) return false;
        if (!it->is_string()) {
            wrong_type(pointer_append(pointer, key), std::string("'") + key + "'", "a string", *it);
            return false;
        }
        out = it->get<std::string>();
        return true;
    }

    void get_bool(const ojson& obj, const char* key, const std::string& pointer, bool& out) {
        const auto it = obj.find(key);
        if (it == obj.end()) return;
        if (!it->is_boolean()) {
            wrong_type(pointer_append(pointer, key), std::string("'") + key + "'", "true or false",
                       *it);
            return;
        }
        out = it->get<bool>();
    }

    std::optional<int> get_count(const ojson& obj, const char* key, const std::string& pointer,
                                 Msg bad, int lo, int hi, bool power_of_two) {
        const auto it = obj.find(key);
        if (it == obj.end()) return std::nullopt;
        const std::string p = pointer_append(pointer, key);
        const auto n = number_of(*it);
        if (!n) {
            wrong_type(p, std::string("'") + key + "'", "a whole number", *it);
            return std::nullopt;
        }
        const double d = *n;
        const bool ok = std::isfinite(d) && d == std::floor(d) && d >= lo && d <= hi &&
                        (!power_of_two || (int(d) & (int(d) - 1)) == 0);
        if (!ok) {
            sink_.add(bad, loc(p), {number_text(*it)});
            return std::nullopt;
        }
        return int(d);
    }

    std::optional<SizeSpec> size(const ojson& v, const std::string& pointer) {
        SizeSpec s;
        if (v.is_string()) {
            if (v.get<std::string>() == "screen") return s;
            sink_.add(Msg::BadSize, loc(pointer), {number_text(v)},
                      did_you_mean(v.get<std::string>(), {"screen"}));
            return std::nullopt;
        }
        if (v.is_array() && v.size() == 2) {
            s.kind = SizeSpec::Kind::Fixed;
            int dims[2] = {0, 0};
            bool ok = true;
            for (std::size_t k = 0; k < 2; ++k) {
                const std::string p = pointer_append(pointer, k);
                const auto n = number_of(v[k]);
                const char* what = k == 0 ? "width" : "height";
                if (!n || (std::isfinite(*n) && *n != std::floor(*n))) {
                    wrong_type(p, what, "a whole number", v[k]);
                    ok = false;
                } else if (!(*n >= 1 && *n <= 16384)) {
                    sink_.add(Msg::SizeRange, loc(p), {what, number_text(v[k])});
                    ok = false;
                } else {
                    dims[k] = int(*n);
                }
            }
            if (!ok) return std::nullopt;
            s.width = dims[0];
            s.height = dims[1];
            return s;
        }
        if (v.is_object() && v.contains("scale")) {
            check_keys(v, pointer, "size", {"scale"});
            const auto& sv = v["scale"];
            const auto n = number_of(sv);
            if (!n || !(std::isfinite(*n) && *n > 0 && *n <= 16)) {
                sink_.add(Msg::BadScale, loc(pointer_append(pointer, "scale")), {number_text(sv)});
                return std::nullopt;
            }
            s.kind = SizeSpec::Kind::Scale;
            s.scale = *n;
            return s;
        }
        sink_.add(Msg::BadSize, loc(pointer), {number_text(v).substr(0, 40)});
        return std::nullopt;
    }

    void resource(const std::string& name, const ojson& v, PipelineDesc& out) {
        const std::string pointer = pointer_append("/resources", name);
        if (!valid_resource_ref(name)) {
            sink_.add(Msg::BadName, loc(pointer), {"resource", name});
            return;
        }
        if (!v.is_object()) {
            wrong_type(pointer, "resource '" + name + "'", "an object", v);
            return;
        }
        check_keys(v, pointer, "resource '" + name + "'",
                   {"format", "size", "samples", "layers", "mips", "bytes", "persistent",
                    "imported", "history"});
        ResourceDecl r;
        r.name = name;
        r.loc = loc(pointer);
        std::string format;
        if (get_string(v, "format", pointer, format)) {
            if (const auto f = parse_format(format)) {
                r.format = *f;
            } else {
                std::vector<std::string> names;
                for (const Format x : all_formats())
                    names.emplace_back(format_name(x));
                sink_.add(Msg::UnknownFormat, loc(pointer_append(pointer, "format")),
                          {format, join_names(names)}, did_you_mean(format, names));
            }
        }
        if (const auto it = v.find("size"); it != v.end())
            r.size = size(*it, pointer_append(pointer, "size"));
        r.samples = get_count(v, "samples", pointer, Msg::BadSamples, 1, 8, true);
        r.layers = get_count(v, "layers", pointer, Msg::BadLayers, 1, 2048, false);
        if (const auto it = v.find("mips"); it != v.end()) {
            if (it->is_string() && it->get<std::string>() == "full")
                r.mips = kFullMipChain;
            else if (it->is_string())
                sink_.add(Msg::BadMips, loc(pointer_append(pointer, "mips")), {number_text(*it)},
                          did_you_mean(it->get<std::string>(), {"full"}));
            else
                r.mips = get_count(v, "mips", pointer, Msg::BadMips, 1, kMaxMips, false);
        }
        get_bool(v, "persistent", pointer, r.persistent);
        get_bool(v, "imported", pointer, r.imported);
        get_bool(v, "history", pointer, r.history);
        if (const auto it = v.find("bytes"); it != v.end()) {
            const std::string p = pointer_append(pointer, "bytes");
            const auto n = number_of(*it);
            if (!n) {
                wrong_type(p, "'bytes'", "a whole number", *it);
            } else if (!(std::isfinite(*n) && *n == std::floor(*n) && *n >= 1 &&
                         *n <= double(kMaxBufferBytes))) {
                sink_.add(Msg::BadBufferBytes, loc(p),
                          {name, number_text(*it), std::to_string(kMaxBufferBytes)});
            } else {
                r.bytes = std::uint64_t(*n);
            }
            // A buffer has no texture fields: each one the file gives is reported by name.
            for (const char* field : {"format", "size", "samples", "layers", "mips"})
                if (v.contains(field))
                    sink_.add(Msg::BufferField, loc(pointer_append(pointer, field)), {name, field});
        }
        out.resources.push_back(std::move(r));
    }

    void slots(const ojson& pass, const char* key, const std::string& pointer,
               std::map<std::string, SlotRef>& out) {
        const auto it = pass.find(key);
        if (it == pass.end()) return;
        const std::string p = pointer_append(pointer, key);
        if (!it->is_object()) {
            wrong_type(p, std::string("'") + key + "'", "an object mapping slot names to resources",
                       *it);
            return;
        }
        for (const auto& [slot, value] : it->items()) {
            const std::string sp = pointer_append(p, slot);
            if (!value.is_string()) {
                wrong_type(sp, "slot '" + slot + "'", "a resource name", value);
                continue;
            }
            std::string ref = value.get<std::string>();
            SlotRef r;
            constexpr std::string_view kPrev = ".prev";
            if (ref.size() > kPrev.size() &&
                ref.compare(ref.size() - kPrev.size(), kPrev.size(), kPrev) == 0) {
                r.previous = true;
                ref.resize(ref.size() - kPrev.size());
            }
            if (const std::size_t at = mip_suffix(ref, r.level_first, r.level_last);
                at != std::string::npos) {
                if (r.level_first < 0) {
                    sink_.add(Msg::BadLevelRef, loc(sp), {ref, std::to_string(kMaxMips - 1)});
                    continue;
                }
                ref.resize(at);
            }
            if (!valid_resource_ref(ref)) {
                sink_.add(Msg::BadName, loc(sp), {"resource", ref});
                continue;
            }
            r.array = ref.size() > 2 && ref.compare(ref.size() - 2, 2, "[]") == 0;
            if (r.array) ref.resize(ref.size() - 2);
            r.resource = std::move(ref);
            r.loc = loc(sp);
            out.emplace(slot, std::move(r));
        }
    }

    void pass(std::size_t index, const ojson& v, PipelineDesc& out) {
        const std::string pointer = pointer_append("/passes", index);
        if (!v.is_object()) {
            wrong_type(pointer, "a pass", "an object", v);
            return;
        }
        check_keys(
            v, pointer, "pass",
            {"name", "type", "enabled", "side_effect", "repeat", "inputs", "outputs", "params"});
        PassDesc p;
        p.loc = loc(pointer);
        p.name_loc = loc(pointer_append(pointer, "name"));
        p.type_loc = loc(pointer_append(pointer, "type"));
        p.repeat_loc = loc(pointer_append(pointer, "repeat"));
        const bool has_name = get_string(v, "name", pointer, p.name);
        if (!has_name && !v.contains("name")) sink_.add(Msg::MissingField, p.loc, {"name", "pass"});
        if (has_name && !valid_name(p.name)) sink_.add(Msg::BadName, p.name_loc, {"pass", p.name});
        const std::string what = has_name ? "pass '" + p.name + "'" : std::string("pass");
        if (!get_string(v, "type", pointer, p.type) && !v.contains("type"))
            sink_.add(Msg::MissingField, p.loc, {"type", what});
        get_bool(v, "enabled", pointer, p.enabled);
        get_bool(v, "side_effect", pointer, p.side_effect);
        get_string(v, "repeat", pointer, p.repeat);
        slots(v, "inputs", pointer, p.inputs);
        slots(v, "outputs", pointer, p.outputs);
        if (const auto it = v.find("params"); it != v.end()) {
            const std::string pp = pointer_append(pointer, "params");
            if (!it->is_object()) {
                wrong_type(pp, "'params'", "an object", *it);
            } else {
                for (const auto& [name, value] : it->items()) {
                    const std::string vp = pointer_append(pp, name);
                    p.params.emplace(name, ParamEntry{nlohmann::json(value), loc(vp)});
                }
            }
        }
        out.passes.push_back(std::move(p));
    }

    void pipeline(const ojson& root, PipelineDesc& out) {
        if (!root.is_object()) {
            wrong_type("", "the pipeline", "an object", root);
            return;
        }
        check_keys(root, "", "the pipeline",
                   {"pipeline", "description", "resources", "passes", "output"});
        get_string(root, "pipeline", "", out.name);
        get_string(root, "description", "", out.description);
        if (const auto it = root.find("resources"); it != root.end()) {
            if (!it->is_object()) {
                wrong_type("/resources", "'resources'", "an object", *it);
            } else if (it->size() > kMaxResources) {
                sink_.add(Msg::TooManyResources, loc("/resources"),
                          {std::to_string(it->size()), std::to_string(kMaxResources)});
            } else {
                for (const auto& [name, value] : it->items())
                    resource(name, value, out);
            }
        }
        const auto passes = root.find("passes");
        if (passes == root.end()) {
            sink_.add(Msg::MissingField, loc(""), {"passes", "the pipeline"});
        } else if (!passes->is_array()) {
            wrong_type("/passes", "'passes'", "an array", *passes);
        } else if (passes->size() > kMaxPasses) {
            sink_.add(Msg::TooManyPasses, loc("/passes"),
                      {std::to_string(passes->size()), std::to_string(kMaxPasses)});
        } else {
            out.passes.reserve(passes->size());
            for (std::size_t i = 0; i < passes->size(); ++i)
                pass(i, (*passes)[i], out);
        }
        out.output_loc = loc("/output");
        if (!get_string(root, "output", "", out.output)) out.output_loc = loc("");
    }

private:
    DiagnosticSink& sink_;
    const JsonPositions& positions_;
};

}  // namespace

std::optional<PipelineDesc> parse_pipeline(const std::string& text, const std::string& file,
                                           std::vector<Diagnostic>& diagnostics) {
    DiagnosticSink sink(diagnostics, file);
    if (text.size() > kMaxPipelineBytes) {
        sink.add(Msg::FileTooLarge, "", 0, 0,
                 {std::to_string(text.size()), std::to_string(kMaxPipelineBytes)});
        return std::nullopt;
    }
    JsonPositions positions(text);
    std::size_t deep_at = 0;
    if (json_depth(text, kMaxJsonDepth, deep_at) > kMaxJsonDepth) {
        const TextPos p = positions.at_offset(deep_at);
        sink.add(Msg::TooDeep, "", p.line, p.column, {std::to_string(kMaxJsonDepth)});
        return std::nullopt;
    }
    ojson root;
    PositionedSax sax(root);
    bool parsed = false;
    try {
        parsed = ojson::sax_parse(text, &sax) && !sax.failed;
    } catch (const std::exception& e) {  // defensive: the SAX handler does not throw
        sax.failed = true;
        sax.error_text = e.what();
    }
    if (!parsed) {
        // nlohmann counts the character it failed on; offsets here are 0-based.
        const std::size_t offset = sax.error_position > 0 ? sax.error_position - 1 : 0;
        const TextPos p = positions.at_offset(std::min(offset, text.size()));
        sink.add(Msg::JsonSyntax, "", p.line, p.column, {strip_nlohmann_prefix(sax.error_text)});
        return std::nullopt;
    }
    std::vector<std::pair<std::string, std::size_t>> duplicates;
    positions.index(text, kIndexedDepth, duplicates);
    for (const auto& [pointer, offset] : duplicates) {
        const TextPos p = positions.at_offset(offset);
        const auto slash = pointer.rfind('/');
        std::string key = pointer.substr(slash + 1);
        sink.add(Msg::DuplicateKey, pointer, p.line, p.column, {key});
    }
    PipelineDesc desc;
    desc.file = file;
    Converter(sink, positions).pipeline(root, desc);
    if (sink.count() > 0) return std::nullopt;
    return desc;
}

std::optional<PipelineDesc> load_pipeline(const std::string& path,
                                          std::vector<Diagnostic>& diagnostics) {
    DiagnosticSink sink(diagnostics, path);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) {
        sink.add(Msg::Unreadable, "", 0, 0, {ec.message()});
        return std::nullopt;
    }
    if (size > kMaxPipelineBytes) {
        sink.add(Msg::FileTooLarge, "", 0, 0,
                 {std::to_string(size), std::to_string(kMaxPipelineBytes)});
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        sink.add(Msg::Unreadable, "", 0, 0, {std::strerror(errno)});
        return std::nullopt;
    }
    std::ostringstream buf;
    buf << in.rdbuf();
    return parse_pipeline(buf.str(), path, diagnostics);
}

namespace {

ojson size_json(const SizeSpec& s) {
    switch (s.kind) {
    case SizeSpec::Kind::Screen:
        return "screen";
    case SizeSpec::Kind::Fixed:
        return ojson::array({s.width, s.height});
    case SizeSpec::Kind::Scale:
        return ojson{{"scale", s.scale}};
    case SizeSpec::Kind::ScreenPow2:
        return ojson{{"screen_pow2", ojson::array({s.scale, s.width, s.height})}};
    }
    return "screen";
}

std::string ref_text(const SlotRef& r) {
    std::string s = r.array ? r.resource + "[]" : r.resource;
    if (r.has_levels())
        s += r.level_first == r.level_last ? ".mip[" + std::to_string(r.level_first) + "]"
                                           : ".mip[" + std::to_string(r.level_first) + ".." +
                                                 std::to_string(r.level_last) + "]";
    if (r.previous) s += ".prev";
    return s;
}

ojson ordered(const PipelineDesc& desc) {
    ojson j = ojson::object();
    if (!desc.name.empty()) j["pipeline"] = desc.name;
    if (!desc.description.empty()) j["description"] = desc.description;
    if (!desc.resources.empty()) {
        ojson res = ojson::object();
        for (const auto& r : desc.resources) {
            ojson o = ojson::object();
            if (r.format) o["format"] = std::string(format_name(*r.format));
            if (r.size) o["size"] = size_json(*r.size);
            if (r.samples) o["samples"] = *r.samples;
            if (r.layers) o["layers"] = *r.layers;
            if (r.mips) o["mips"] = *r.mips == kFullMipChain ? ojson("full") : ojson(*r.mips);
            if (r.bytes) o["bytes"] = *r.bytes;
            if (r.persistent) o["persistent"] = true;
            if (r.imported) o["imported"] = true;
            if (r.history) o["history"] = true;
            res[r.name] = std::move(o);
        }
        j["resources"] = std::move(res);
    }
    ojson passes = ojson::array();
    for (const auto& p : desc.passes) {
        ojson o = ojson::object();
        o["name"] = p.name;
        o["type"] = p.type;
        if (!p.enabled) o["enabled"] = false;
        if (p.side_effect) o["side_effect"] = true;
        if (!p.repeat.empty()) o["repeat"] = p.repeat;
        if (!p.inputs.empty()) {
            ojson in = ojson::object();
            for (const auto& [slot, ref] : p.inputs)
                in[slot] = ref_text(ref);
            o["inputs"] = std::move(in);
        }
        if (!p.outputs.empty()) {
            ojson out = ojson::object();
            for (const auto& [slot, ref] : p.outputs)
                out[slot] = ref_text(ref);
            o["outputs"] = std::move(out);
        }
        if (!p.params.empty()) {
            ojson params = ojson::object();
            for (const auto& [name, entry] : p.params)
                params[name] = ojson(entry.value);
            o["params"] = std::move(params);
        }
        passes.push_back(std::move(o));
    }
    j["passes"] = std::move(passes);
    if (!desc.output.empty()) j["output"] = desc.output;
    return j;
}

}  // namespace

nlohmann::json to_json(const PipelineDesc& desc) {
    return nlohmann::json(ordered(desc));
}

std::string to_json_text(const PipelineDesc& desc) {
    return ordered(desc).dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

}  // namespace facet::graph
