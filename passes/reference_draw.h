#pragma once
// What ReferenceShadow and ShadowMask share: drawing the scene's opaque and alpha-masked draws
// (blended ones do not cast and are shaded over what is behind them) with a scene.vert program
// into a framebuffer of their own that holds a two-layer RGBA8 visibility image or a G-buffer.
#include "core/gl/objects.h"
#include "graph/pass.h"
#include "passes/scene_draw.h"

namespace facet::passes {

// Visibility images: light i lives in channel i % 4 of layer i / 4 (RGBA8, 2 layers = 8 lights).
inline constexpr int kVisibilityLayers = 2;
graph::ResourceDesc visibility_desc();

// Draws every non-blended draw with `program` (view-projection and camera set by the caller),
// depth-tested, with the same culling rules as PBRForward.
void draw_opaque_scene(const graph::FrameData& frame, GLuint program);

}  // namespace facet::passes
