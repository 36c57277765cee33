#pragma once
// Reading realized textures back to the CPU (read_back, dumps). Debug paths: a multisampled
// texture is resolved into a temporary texture (GL allocation), so never call these per frame.
#include "core/image/image.h"
#include "graph/pass.h"

namespace facet::graph {

// One layer as stored, rows top to bottom:
//   8-bit colour (rgba8, srgba8, r8) → u8 RGBA (missing channels 0, alpha 255);
//   float colour                    → f32 RGBA (missing channels 0, alpha 1);
//   depth                           → f32, 1 channel.
// A texture of 0 reads the default framebuffer's back buffer (8-bit RGBA).
Image read_texture_raw(const TextureView& view, int layer);

// read_texture_raw as float RGBA (8-bit values k/255, depth replicated to RGB, alpha 1).
Image to_float_rgba(const Image& raw);

}  // namespace facet::graph
