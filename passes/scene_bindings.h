#pragma once
// The names the scene shaders declare for what the shared scene code binds, each with the C++
// unit or binding point that code uses: GpuScene::bind_material (common/material.glsl,
// common/layers.glsl), LightBlock::bind (common/lights.glsl), the IBL views (ibl/ibl_sample.glsl).
// A pass adds the groups it binds, plus its own inputs, to its programs' ProgramInterface.
#include "passes/bound_program.h"

namespace facet::passes {

// FacetMaterial, the core maps (GpuScene's kUnit*) and the layer maps (kFirstLayerUnit + i).
ProgramInterface material_interface();
// LightBlock, LightBuffer, u_shadow_maps and u_shadow_cubes (passes/light_block.h).
ProgramInterface light_interface();
// u_ibl_irradiance, _prefiltered, _brdf_lut, _environment (passes/ibl_common.h).
ProgramInterface ibl_interface();

}  // namespace facet::passes
