// DebugView's view ids (passes/debug_view.cpp's `view` choices, in this order).
#ifndef FACET_DEBUG_COMMON_GLSL
#define FACET_DEBUG_COMMON_GLSL

const int DEBUG_ALBEDO = 0;       // base colour (linear, re-encoded to sRGB: a texture reads back as stored)
const int DEBUG_METALLIC = 1;     // linear value as grey
const int DEBUG_ROUGHNESS = 2;    // linear value as grey
const int DEBUG_NORMAL = 3;       // shading normal, world space, mapped to 0..1
const int DEBUG_AO = 4;           // occlusion as grey
const int DEBUG_EMISSIVE = 5;     // emission (clamped, sRGB-encoded)
const int DEBUG_DEPTH = 6;        // view depth, linear between the camera's near and far
const int DEBUG_WIREFRAME = 7;    // triangle edges
const int DEBUG_SHADOW_MAP = 8;   // shadow map of light `light`, depth as grey
const int DEBUG_SHADOW_MASK = 9;  // visibility of light `light` (1 lit, 0 shadowed)
const int DEBUG_LIGHTING = 10;    // full lighting with a white base colour (clamped, sRGB)
const int DEBUG_NONFINITE = 11;   // NaN (magenta) / +Inf (yellow) / -Inf (cyan) over dim HDR luminance
// The layered materials (the "DebugView/scene layers" program, common/layers.glsl):
const int DEBUG_CLEARCOAT = 12;            // clearcoat factor × texture, grey
const int DEBUG_CLEARCOAT_ROUGHNESS = 13;  // grey
const int DEBUG_SHEEN_COLOR = 14;          // sRGB-encoded
const int DEBUG_SHEEN_ROUGHNESS = 15;      // grey
const int DEBUG_SPECULAR = 16;             // the dielectric's F0 × specular weight as shaded, sRGB-encoded
const int DEBUG_IOR = 17;                  // (ior − 1) / 2 as grey: 1 → black, 1.5 → 0.25, 3 → white
const int DEBUG_TRANSMISSION = 18;         // transmission factor × texture, grey
const int DEBUG_THICKNESS = 19;            // t / (t + 1) as grey, t = thickness × texture: thin-walled → black
const int DEBUG_IRIDESCENCE = 20;          // iridescence factor × texture, grey (0 where the film has no thickness)
const int DEBUG_IRIDESCENCE_THICKNESS = 21;  // film thickness / 1200 nm, grey
const int DEBUG_ANISOTROPY = 22;           // anisotropy strength × texture b, grey
const int DEBUG_ANISOTROPY_DIRECTION = 23; // the stretch's world direction × 0.5 + 0.5

#endif
