#include "passes/ibl_common.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/gl/debug.h"
#include "core/log.h"
#include "graph/runtime/gl_format.h"
#include "passes/ibl_bake.h"
#include "passes/ibl_cache.h"
#include "passes/pass_common.h"

namespace facet::passes {
namespace {

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex(std::uint64_t h) {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, h >>= 4)
        s[std::size_t(i)] = digits[h & 15];
    return s;
}

}  // namespace

std::string hash_hex(const void* data, std::size_t bytes) {
    return hex(fnv1a(data, bytes));
}
std::string hash_hex(const std::string& s) {
    return hash_hex(s.data(), s.size());
}

std::string file_hash_hex(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": cannot read the environment file");
    std::uint64_t h = 1469598103934665603ull;
    std::vector<char> buf(1 << 16);
    while (in) {
        in.read(buf.data(), std::streamsize(buf.size()));
        h = fnv1a(buf.data(), std::size_t(in.gcount()), h);
    }
    return hex(h);
}

int mip_levels(int size) {
    int n = 1;
    while ((size >> n) > 0)
        ++n;
    return n;
}

std::vector<IblBakeRecord>& ibl_bake_log() {
    static std::vector<IblBakeRecord> log;
    return log;
}

void CubePrefilterPass::prepare_programs(const graph::PrepareContext& ctx) {
    const gl::ProgramDesc desc = desc_();
    program_ = build_pass_program(ctx, desc, watched_);
    uniforms_ = bake_program_uniforms(program_, desc);
}

void CubePrefilterPass::bake(graph::PassContext& ctx, const graph::TextureView& out) {
    const graph::TextureView* env = ctx.input("environment");
    if (!env || env->desc.layers != 6 || !env->cube) return;
    bake_prefilter(uniforms_, *env, out, ctx.params().get_int("samples"));
}

graph::SlotDecl environment_cube_input() {
    graph::SlotDecl in =
        sampled_input("environment", graph::SlotKind::Color, graph::SampleReq::Single, true, "",
                      "the EnvironmentCubemap cube (6 layers, full mip chain)");
    in.cube_view = true;
    return in;
}

graph::SlotDecl cube_input(std::string name, std::string fallback, std::string help) {
    graph::SlotDecl in =
        sampled_input(std::move(name), graph::SlotKind::Color, graph::SampleReq::Single, false,
                      std::move(fallback), std::move(help));
    in.cube_view = true;
    return in;
}

graph::SlotDecl persistent_cube_output(std::string name, std::string help, bool per_level) {
    using namespace graph;
    SlotDecl out = color_output(std::move(name), OutputInit::Overwrite, std::move(help));
    out.persistent = true;
    out.samples = SampleReq::Single;
    out.default_desc = [per_level](const ParamSet& p) {
        ResourceDesc d;
        d.format = Format::RGBA16F;
        d.size = SizeSpec{SizeSpec::Kind::Fixed, p.get_int("size"), p.get_int("size"), 1.0};
        d.layers = 6;
        if (per_level) d.mips = p.get_int("levels");
        return d;
    };
    return out;
}

graph::ParamDecl param_no_cache() {
    return param_bool(
        "no_cache", false,
        "recompute even when the disk cache has this result (env FACET_NO_CACHE=1 too); "
        "the fresh result replaces the cache entry");
}

void IblBakePass::prepare(const graph::PrepareContext& ctx) {
    watched_.clear();
    prepare_programs(ctx);
    done_ = false;  // the pool may have reallocated the output: bake (or load) again
    baked_texture_ = 0;
}

std::string IblBakePass::upstream_keys(const graph::PassContext& ctx, bool* known) const {
    std::string s;
    for (const auto& slot : input_slots_) {
        // The recipe key the producer tagged its output with (PassContext::content_tag).
        const graph::TextureView* in = ctx.input(slot);
        std::string k = in ? ctx.content_tag(slot) : std::string("none");
        if (k.empty()) {
            // Not from an IBL producer: unknown contents, never cached.
            if (known) *known = false;
            k = "texture#" + std::to_string(in->texture);
        }
        s += "|" + slot + "=[" + k + "]";
    }
    return s;
}

bool IblBakePass::needs_execute(const graph::PassContext& ctx) const {
    if (!done_) return true;
    const graph::TextureView* out = ctx.output(output_slot_);
    if (!out || out->texture != baked_texture_) return true;
    return upstream_keys(ctx, nullptr) != baked_upstream_;
}

void IblBakePass::execute(graph::PassContext& ctx) {
    const graph::TextureView* out = ctx.output(output_slot_);
    if (!out || out->texture == 0) return;
    const auto t0 = std::chrono::steady_clock::now();
    bool known = true;
    const std::string upstream = upstream_keys(ctx, &known);
    // The recipe: pass type, output shape, source, params, upstream keys, and the text of every
    // shader file the bake reads (so an edited shader never meets a stale cache entry).
    std::string shaders;
    for (const auto& file : watched_)
        shaders += file_hash_hex(file);
    std::string key = "facet-ibl-v3|" + ctx.pass().type_name + "|" + graph::describe(out->desc) +
                      "|" + source_key(ctx) + "|shaders:" + hash_hex(shaders);
    for (const auto& [name, value] : ctx.params().values())
        // The file's path is not part of the recipe: its content hash (source_key) is, so a
        // moved or copied .hdr still hits the cache.
        if (name != "no_cache" && name != "file")
            key += "|" + name + "=" + graph::format_value(value);
    key += upstream;

    const bool no_cache =
        !known || ctx.params().get_bool("no_cache") || ibl_cache_disabled_by_env();
    bool hit = false;
    if (!no_cache) hit = ibl_cache_load(key, *out);
    if (!hit) {
        reset_gl_state();
        bake(ctx, *out);
        reset_gl_state();
        glMemoryBarrier(GL_ALL_BARRIER_BITS);
        if (known) ibl_cache_store(key, *out);
    }
    glFinish();  // a one-time cost: measure it whole
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    log::info("IBL {} '{}': {} in {} ms", ctx.pass().type_name, ctx.pass().name,
              hit ? "loaded from cache" : "baked", std::round(ms * 10.0) / 10.0);
    ibl_bake_log().push_back({ctx.pass().name, ctx.pass().type_name, key, hit, ms});
    ctx.set_content_tag(output_slot_, key);
    done_ = true;
    baked_texture_ = out->texture;
    baked_upstream_ = upstream;
}

}  // namespace facet::passes
