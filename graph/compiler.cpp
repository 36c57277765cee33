// compile(): runs the phases of compile_state.h in order. Checks that need a sound structure
// (order, culling, memory) run only when the earlier ones found nothing, but every check that
// can run does, so one compile reports all the errors of a file.
#include "graph/compiler.h"

#include <cstddef>
#include <memory_resource>
#include <vector>

#include "graph/compile_state.h"

namespace facet::graph {

CompileResult compile(const PipelineDesc& desc, const PassRegistry& registry,
                      const CompileOptions& options) {
    CompileResult result;
    DiagnosticSink sink(result.diagnostics, desc.file);
    // The working state lives in one arena, released at once; its first block is a buffer kept
    // per thread and grown to the largest compile seen, so steady recompiles touch warm memory
    // and call malloc only for the result.
    static thread_local std::vector<std::byte> buffer;
    static thread_local bool buffer_in_use = false;  // a compile from inside a compile gets its own
    const std::size_t want = 64 * 1024 + desc.passes.size() * 3072;
    std::vector<std::byte> own;
    std::vector<std::byte>& block = buffer_in_use ? own : buffer;
    if (block.size() < want) block.resize(want);
    struct InUse {
        bool& flag;
        bool was;
        ~InUse() { flag = was; }
    } in_use{buffer_in_use, buffer_in_use};
    buffer_in_use = true;
    std::pmr::monotonic_buffer_resource arena(block.data(), block.size());
    detail::CompileState s(desc, registry, options, sink, &arena);
    if (!detail::check_limits(s)) return result;
    detail::check_passes(s);
    if (!detail::expand(s)) {
        sink.dedupe();
        return result;
    }
    detail::check_history(s);
    detail::build_versions(s);
    detail::check_output(s);
    detail::describe_resources(s);
    detail::check_unused(s);
    detail::order_instances(s, nullptr, true);  // reports cycles
    if (sink.count() > 0) {
        sink.dedupe();
        return result;
    }
    const detail::Vec<char> keep = detail::cull(s);
    const detail::Vec<int> order = detail::order_instances(s, &keep, false);
    result.graph = detail::build_graph(s, order);
    return result;
}

}  // namespace facet::graph
