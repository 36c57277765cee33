#include "graph/registry_docs.h"

#include <algorithm>

#include "graph/errors.h"
#include "graph/param_value.h"

namespace facet::graph {
namespace {

// Table cells: a '|' would end the cell, a newline the row.
std::string cell(std::string_view s) {
    std::string out;
    for (const char c : s) {
        if (c == '|')
            out += "\\|";
        else if (c == '\n')
            out += ' ';
        else
            out += c;
    }
    return out.empty() ? std::string("") : out;
}

const char* init_name(OutputInit i) {
    switch (i) {
    case OutputInit::Clear:
        return "clear";
    case OutputInit::Preserve:
        return "preserve";
    case OutputInit::Overwrite:
        return "overwrite";
    }
    return "?";
}

const char* samples_name(SampleReq s) {
    switch (s) {
    case SampleReq::Any:
        return "any";
    case SampleReq::Single:
        return "single";
    case SampleReq::Multi:
        return "multi";
    }
    return "?";
}

std::string code(std::string_view s) {
    return s.empty() ? std::string() : cat("`", cell(s), "`");
}

}  // namespace

std::string registry_to_markdown(const PassRegistry& registry) {
    std::vector<const PassType*> types;
    for (const auto& t : registry.types())
        types.push_back(&t);
    std::sort(types.begin(), types.end(),
              [](const PassType* a, const PassType* b) { return a->name < b->name; });
    std::string s;
    if (!registry.sets().empty()) {
        // The sets a pass may "repeat" over: the host's, not the graph's.
        s += "### Repeat sets\n\nA pass with `\"repeat\": \"SET\"` runs once per element of the "
             "set (its "
             "`name[]` outputs become the layers of one array texture).\n\n| set | elements "
             "|\n|---|---|\n";
        for (const auto& set : registry.sets())
            s += cat("| ", code(set.name), " | ", cell(set.help), " |\n");
        s += "\n";
    }
    for (const PassType* t : types) {
        s += cat("### ", t->name, "\n\n");
        if (!t->help.empty()) s += cat(t->help, "\n\n");
        if (t->side_effect) s += "Side effect: never culled.\n\n";
        if (t->jitter)
            s += "Jitter: a pipeline with this pass gets a sub-pixel (Halton 2,3) offset of the "
                 "projection every frame.\n\n";
        if (!t->slots.empty()) {
            s += "| slot | direction | kind | access | samples | required | array | init / "
                 "fallback | help |\n";
            s += "|---|---|---|---|---|---|---|---|---|\n";
            for (const auto& sl : t->slots) {
                const bool in = sl.dir == SlotDir::Input;
                std::string extra;
                if (in)
                    extra = sl.required
                                ? std::string("-")
                                : cat("fallback: ", sl.fallback.empty() ? "none" : sl.fallback);
                else
                    extra = cat(init_name(sl.init), sl.persistent ? ", persistent" : "");
                s += cat("| ", code(sl.name), " | ", in ? "input" : "output", " | ",
                         sl.kind == SlotKind::Depth    ? "depth"
                         : sl.kind == SlotKind::Buffer ? "buffer"
                                                       : "colour",
                         " | ",
                         // A buffer is read or written whole: no sampling, no sample count.
                         sl.kind == SlotKind::Buffer && in ? "read" : slot_access_name(sl.access),
                         " | ", sl.kind == SlotKind::Buffer ? "-" : samples_name(sl.samples), " | ",
                         sl.required ? "yes" : "no", " | ", sl.array ? "yes" : "no", " | ",
                         cell(extra), " | ", cell(sl.help), " |\n");
            }
            s += "\n";
        }
        if (!t->scratch.empty()) {
            s += "| scratch | format | size | when | help |\n|---|---|---|---|---|\n";
            for (const auto& sc : t->scratch) {
                if (sc.buffer) {
                    const std::string size =
                        cat(sc.bytes || !sc.bytes_per_element ? cat(std::to_string(sc.bytes), " B")
                                                              : std::string(),
                            sc.bytes && sc.bytes_per_element ? " + " : "",
                            sc.bytes_per_element ? cat(std::to_string(sc.bytes_per_element),
                                                       " B × `", sc.per_element_of, "` (at least ",
                                                       std::to_string(sc.min_elements), ")")
                                                 : std::string());
                    s += cat("| ", code(sc.name), " | buffer | ", cell(size), " | always | ",
                             cell(sc.help), " |\n");
                    continue;
                }
                const std::string size =
                    !sc.size_param.empty() ? cat("`", sc.size_param, "`² (param)")
                    : sc.width > 0
                        ? cat(std::to_string(sc.width), "x", std::to_string(sc.height))
                        : cat(sc.scale == 1.0
                                  ? std::string()
                                  : cat(format_value(ParamValue(float(sc.scale))), " × "),
                              sc.relative_to.empty() ? "the screen"
                                                     : cat("`", sc.relative_to, "`"));
                std::string when = sc.unless_bound.empty() ? std::string("always")
                                                           : cat("`", sc.unless_bound, "` unbound");
                if (!sc.only_with_set.empty())
                    when = cat(sc.unless_bound.empty() ? std::string() : cat(when, ", "), "set `",
                               sc.only_with_set, "` not empty");
                if (sc.attach) when += ", attached";
                if (sc.persistent) when += ", persistent";
                s += cat("| ", code(sc.name), " | ", format_name(sc.format), " | ", cell(size),
                         " | ", cell(when), " | ", cell(sc.help), " |\n");
            }
            s += "\n";
        }
        if (!t->params.empty()) {
            s += "| param | type | default | range | help |\n";
            s += "|---|---|---|---|---|\n";
            for (const auto& p : t->params) {
                const std::string range = range_text(p);
                s += cat("| ", code(p.name), " | ", param_type_name(p.type), " | ",
                         code(format_value(p.default_value)), " | ",
                         range.empty() ? std::string("-") : cell(range), " | ", cell(p.help),
                         " |\n");
            }
            s += "\n";
        }
    }
    // The resource kinds the file can name beyond plain textures (the compiler's, not a type's).
    s += R"(### Mip levels

A resource with `"mips"` (a count, or `"full"`: every level down to 1x1 at the resolved size) is a
chain of levels, each a sub-resource of its own: `"x.mip[k]"` names level k, `"x.mip[a..b]"`
levels a to b (inclusive), plain `"x"` the whole chain. Each level is versioned and ordered on its
own, so a downsample chain (pass k reads level k-1, writes level k) orders itself; the levels share
one texture, which the memory plan aliases as a whole. An output attaches the first level it names
(the viewport is that level's size); an input naming some levels reads a view of exactly those
(level 0 of the view is the first level named). A pass type's declared output may describe mips
too (`ResourceDesc::mips`). Errors: a level past the chain or malformed (E032), a pass reading and
writing one level (E032), mips on a multisampled or array resource, more mips than the chain
(E026).

```json
"resources": {"bloom": {"format": "rgba16f", "size": {"scale": 0.5}, "mips": 5}},
"passes": [
  {"name": "bright", "type": "...", "inputs": {"src": "hdr"},          "outputs": {"dst": "bloom.mip[0]"}},
  {"name": "down1",  "type": "...", "inputs": {"src": "bloom.mip[0]"}, "outputs": {"dst": "bloom.mip[1]"}},
  {"name": "down2",  "type": "...", "inputs": {"src": "bloom.mip[1]"}, "outputs": {"dst": "bloom.mip[2]"}},
  {"name": "use",    "type": "...", "inputs": {"bloom": "bloom.mip[0..2]"}, "outputs": {"dst": "out"}}
]
```

### Scratch textures

A pass type's `scratch` table (above, per type) lists the textures it uses only inside its own
pass. The plan allocates each as a transient resource `PASS/NAME` alive during that pass only,
aliased with other transients and counted in the memory report; `facet graph` shows it under the
pass (`scratch NAME: PASS/NAME`). An attached scratch joins the pass's framebuffer, cleared.
A persistent scratch is kept for the plan's life instead (never aliased, counted as persistent:
a table the pass fills once per plan); one with a set ("when": set `S` not empty) exists only
when the scene gives that repeat set elements, so a scene that does not need it pays nothing.
A scratch `buffer` is a GL buffer instead, mapped like a buffer output (PassContext::
scratch_buffer): fixed bytes plus bytes per element of a repeat set, counted for the plan's scene
(at least a minimum), one buffer per pass instance, never aliased, in the memory report's
buffers. A scene with more elements than the plan was compiled for needs a recompile (the host
recompiles when the set counts change).

### History resources

A resource described with `"history": true` keeps what the passes left in it at the end of a
frame for the next frame, where a pass reads it as `"x.prev"`. The plan gives `x.prev` a texture
of its own with x's description (both persistent, never aliased, counted as `history` in the
memory report); the executor copies x into it after each frame, and the last writer of x is kept
while a kept pass reads `x.prev`. After every new plan (the first frame, a resize, a recompile)
`x.prev` is black and `PassContext::history_valid(slot)` is false: the reading pass implements
its slot's fallback. A buffer may be history too: `x.prev` is a second buffer of x's bytes (both
in the memory report's buffers), filled with x's bytes after each frame and zeros after every new
plan. Errors (E033): a history no enabled pass writes, a multisampled, mip-chained,
layered or imported history, `.prev` of a resource that is not a history, of an array or of mip
levels, and a pass writing `x.prev`.

```json
"resources": {"taa": {"format": "rgba16f", "history": true}},
"passes": [
  {"name": "taa", "type": "TAA", "inputs": {"color": "hdr", "depth": "depth", "history": "taa.prev"},
   "outputs": {"color": "taa"}},
  {"name": "tonemap", "type": "Tonemap", "inputs": {"hdr": "taa"}, "outputs": {"ldr": "ldr"}}
]
```

### Buffers

A slot of kind `buffer` writes or reads a buffer resource instead of a texture: a few bytes of
data one pass leaves for the passes after it (a view matrix, a record of parameters, a counter;
the shipped types' buffer slots are in their tables above). Its size in bytes comes from the
writing slot; the file may describe it with `"bytes": n` (1..67108864) and nothing else. A
repeated pass writes `x[]`, one buffer per instance, so an array of records can go next to an
array of maps (element k with element k). Buffers have lifetimes like textures, each its own GL
buffer (mapped for the CPU, persistent and coherent; never aliased, with textures or each
other), counted as `buffers` in the memory report and listed with their bytes by `facet graph`
(text, `--dot`, `--json`). A buffer input takes no texture unit; the pass reads it with
`PassContext::input_buffer` / `input_buffers`. Errors: a buffer bound to a texture slot or a
texture to a buffer slot (E034), a buffer read nobody writes (E017), a bad `"bytes"`, or
`"bytes"` with a texture field (E026), mip levels of a buffer (E032).

```json
"resources": {"probe_view[]": {"bytes": 144}},
"passes": [
  {"name": "probe", "type": "...", "repeat": "probes",
   "outputs": {"depth": "probe_map[]", "view": "probe_view[]"}},
  {"name": "use", "type": "...",
   "inputs": {"maps": "probe_map[]", "views": "probe_view[]"}, "outputs": {"color": "hdr"}}
]
```

### Error codes

Every compile error names the file, the JSON pointer (and line:column) and one of these codes.

)";
    s += errors_to_markdown();
    return s;
}

std::string errors_to_markdown() {
    std::string s = "| code | name | meaning |\n|---|---|---|\n";
    for (const ErrorCode c : all_codes())
        s += cat("| ", code_id(c), " | `", code_name(c), "` | ", cell(code_summary(c)), " |\n");
    return s;
}

}  // namespace facet::graph
