// The panel's material editor (under Model): the layered glTF extensions' factors of each material
// (KHR_materials_ior, _specular, _clearcoat, _sheen, _transmission, _volume, _iridescence,
// _anisotropy), edited in place. A change re-uploads the material (Host::material_changed);
// PBRForward picks the draw's lobes from the factors every frame, so raising a clearcoat from 0
// switches that draw to the coated variant (and the first transmission or sheen raised from 0
// recompiles: the opaque scene-colour passes, or SheenPrefilter, join).
#include <cmath>
#include <limits>
#include <string>

#include <imgui.h>

#include "app/panel.h"

namespace facet::app {

void Panel::draw_materials() {
    Scene& scene = host_.scene();
    if (scene.materials.empty() || !ImGui::TreeNode("Materials (layered extensions)")) return;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        Material& m = scene.materials[i];
        if (m.shading != ShadingModel::MetallicRoughness) continue;  // the extensions extend it
        ImGui::PushID(int(i));
        std::string title = m.name.empty() ? "material " + std::to_string(i) : m.name;
        if (m.uses_clearcoat()) title += " [clearcoat]";
        if (m.uses_sheen()) title += " [sheen]";
        if (m.uses_specular_ext()) title += " [specular]";
        if (m.uses_transmission()) title += " [transmission]";
        if (m.uses_iridescence()) title += " [iridescence]";
        if (m.uses_anisotropy()) title += " [anisotropy]";
        if (ImGui::TreeNode("##material", "%s", title.c_str())) {
            bool changed = false;
            // The extensions' ranges (core/scene/gltf_json.cpp refuses values outside them).
            changed |= ImGui::SliderFloat("ior", &m.ior, 1.0f, 3.0f);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("KHR_materials_ior: F0 = ((ior - 1) / (ior + 1))^2");
            changed |= ImGui::SliderFloat("specular", &m.specular_strength, 0.0f, 1.0f);
            changed |= ImGui::ColorEdit3("specular colour", &m.specular_color[0],
                                         ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
            changed |= ImGui::SliderFloat("clearcoat", &m.clearcoat_factor, 0.0f, 1.0f);
            changed |=
                ImGui::SliderFloat("clearcoat roughness", &m.clearcoat_roughness, 0.0f, 1.0f);
            changed |=
                ImGui::ColorEdit3("sheen colour", &m.sheen_color[0], ImGuiColorEditFlags_Float);
            changed |= ImGui::SliderFloat("sheen roughness", &m.sheen_roughness, 0.0f, 1.0f);
            changed |= ImGui::SliderFloat("transmission", &m.transmission_factor, 0.0f, 1.0f);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip(
                    "KHR_materials_transmission: refracts the opaque scene (pipelines "
                    "with the 'opaque' pass: forward, forward_ibl, forward_noshadow)");
            changed |=
                ImGui::SliderFloat("thickness", &m.thickness_factor, 0.0f, 10.0f, "%.3f",
                                   ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip(
                    "KHR_materials_volume: 0 = thin-walled; mesh units (x the node's scale)");
            changed |= ImGui::ColorEdit3("attenuation colour", &m.attenuation_color[0],
                                         ImGuiColorEditFlags_Float);
            bool absorbs = std::isfinite(m.attenuation_distance);
            if (ImGui::Checkbox("absorbs", &absorbs)) {
                m.attenuation_distance = absorbs ? 1.0f : std::numeric_limits<float>::infinity();
                changed = true;
            }
            if (absorbs)
                changed |= ImGui::SliderFloat(
                    "attenuation distance", &m.attenuation_distance, 0.001f, 100.0f, "%.3f",
                    ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
            changed |= ImGui::SliderFloat("iridescence", &m.iridescence_factor, 0.0f, 1.0f);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("KHR_materials_iridescence: the thin film's weight (0 = none)");
            changed |= ImGui::SliderFloat("iridescence ior", &m.iridescence_ior, 1.0f, 3.0f);
            changed |= ImGui::SliderFloat("iridescence thickness min", &m.iridescence_thickness_min,
                                          0.0f, 1200.0f, "%.0f nm");
            changed |= ImGui::SliderFloat("iridescence thickness max", &m.iridescence_thickness_max,
                                          0.0f, 1200.0f, "%.0f nm");
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("the film's thickness without a thickness texture");
            changed |= ImGui::SliderFloat("anisotropy", &m.anisotropy_strength, 0.0f, 1.0f);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip(
                    "KHR_materials_anisotropy: the highlight's stretch (0 = isotropic)");
            changed |=
                ImGui::SliderAngle("anisotropy rotation", &m.anisotropy_rotation, -180.0f, 180.0f);
            if (changed) host_.material_changed(int(i));
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    ImGui::TreePop();
}

}  // namespace facet::app
