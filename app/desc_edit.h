#pragma once
// Editing a PipelineDesc the way the panel does: read a pass's current param value (the file's
// value, or the declared default), write a new one, find passes by name or type. No ImGui here,
// so the rules are testable.
#include <string_view>

#include "graph/params.h"
#include "graph/pass_registry.h"
#include "graph/pipeline_desc.h"

namespace facet::app {

// The value the pass has for `decl`: its params entry if that checks against the declaration,
// else the declared default.
graph::ParamValue param_value(const graph::PassDesc& pass, const graph::ParamDecl& decl);
// Stores `value` as the pass's JSON param (with its JSON pointer, for later diagnostics).
void set_param(graph::PipelineDesc& desc, std::size_t pass_index, const graph::ParamDecl& decl,
               const graph::ParamValue& value);
// Index of the pass named `name` / of the first pass of `type`, or -1.
int find_pass(const graph::PipelineDesc& desc, std::string_view name);
int find_pass_of_type(const graph::PipelineDesc& desc, std::string_view type);

// Appends a pass of `type` named `name` wired to what the pipeline already has: an output slot
// named like the pipeline's output kind writes onto `output` (drawing over the final image),
// an array input takes the first `x[]` some pass writes, a single input the resource of its own
// name when some pass writes it. Other outputs get fresh names ("<name>_<slot>"). The result
// may not compile (the caller compiles and reverts): this is the panel's "add a DebugView".
void append_wired_pass(graph::PipelineDesc& desc, const graph::PassType& type,
                       const std::string& name);

}  // namespace facet::app
