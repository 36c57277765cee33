#pragma once
// KHR_materials_sheen's directional albedo E(μ, roughness) = ∫ f_sheen(V, L) (N·L) dL for a white
// sheen colour: the albedo scaling of the base layer and the sheen's split-sum factor for IBL.
// CPU twin of shaders/common/sheen.glsl (same formulas, float); the table is integrated once per
// process (it depends on nothing but these formulas) and uploaded by PBRForward when a draw needs
// it.
#include <vector>

namespace facet::passes::sheen {

float D_charlie(float roughness, float NdotH);
float V_sheen(float NdotL, float NdotV, float roughness);

// f_sheen · (N·L) for a white sheen colour (V in the x-z plane; the shader's sheen lobe).
float eval_cos(float NdotV, float NdotL, float NdotH, float roughness);

// The table: kLutSize × kLutSize texels, row j = roughness j / (kLutSize − 1), column i = n·v
// i / (kLutSize − 1) (both ends included, as the shader's lookup assumes); row-major.
inline constexpr int kLutSize = 32;
const std::vector<float>& albedo_table();

// E(μ, roughness) integrated directly (the table's entries; tests use it off the grid).
float albedo(float NdotV, float roughness);

}  // namespace facet::passes::sheen
