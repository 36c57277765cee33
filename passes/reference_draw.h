#pragma once
// What ReferenceShadow, ReferenceAO and ShadowMask share: drawing the scene's opaque and
// alpha-masked draws (blended ones do not cast and are shaded over what is behind them) with a
// scene.vert program into their framebuffer, which holds a two-layer RGBA8 visibility image or
// the reference passes' G-buffer.
#include <string>
#include <vector>

#include "core/gl/objects.h"
#include "core/gl/shader.h"
#include "graph/pass.h"
#include "graph/pass_registry.h"
#include "passes/scene_draw.h"

namespace facet::passes {

// Visibility images: light i lives in channel i % 4 of layer i / 4 (RGBA8, 2 layers = 8 lights).
inline constexpr int kVisibilityLayers = 2;
graph::ResourceDesc visibility_desc();

// Draws every non-blended draw with `program` (view-projection and camera set by the caller),
// depth-tested, with the same culling rules as PBRForward.
void draw_opaque_scene(const graph::FrameData& frame, const BoundProgram& program);

// The reference passes' G-buffer: world position (RGBA32F, w = 1 where a surface is) and
// geometric normal (RGBA16F) of the nearest opaque surface per pixel, from PBRForward's own
// vertex shader and surface code (reference_shadow/gbuffer.frag), plus its depth buffer. Declared
// as scratch sized like the output `relative_to` and attached to the pass's framebuffer, so the
// plan allocates, aliases and reports it (at 4× supersampling of 1280×720 it is ~400 MB); that
// output must be SlotAccess::Written (the pass uploads it) so the framebuffer holds only these.
void declare_gbuffer_scratch(graph::PassType& type, const std::string& relative_to);
gl::ProgramDesc gbuffer_program(const std::string& pass_type);
// gbuffer_program(pass_type), linked and bound by name (the material's block and maps).
BoundProgram build_gbuffer_program(const graph::PrepareContext& ctx, const std::string& pass_type,
                                   std::vector<std::filesystem::path>& watched);
// Draws the G-buffer into the pass's framebuffer (cleared by the executor) and reads it back,
// rows bottom-up; the vectors are resized to the G-buffer's pixel count. False without a scene
// or G-buffer.
bool render_gbuffer(graph::PassContext& ctx, const BoundProgram& program,
                    std::vector<glm::vec4>& positions, std::vector<glm::vec4>& normals);

}  // namespace facet::passes
