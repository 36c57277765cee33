// The panel's Environment section: one place for what image-based lighting needs, on top of the
// generic per-pass params (which still show every IBL pass's own settings under "Passes").
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/desc_edit.h"
#include "app/environment_edit.h"
#include "app/environment_setup.h"
#include "app/panel.h"
#include "passes/registry.h"

namespace facet::app {

void Panel::open_environment(const std::string& env) {
    graph::PipelineDesc before = host_.desc();
    std::string message;
    if (!set_environment(host_.desc(), env, message)) {
        set_status(message, true);
        return;
    }
    if (!host_.recompile()) {
        // E.g. the file cannot be decoded: keep the last good environment.
        const std::string why = host_.errors().empty() ? "" : host_.errors().front().message;
        host_.desc() = std::move(before);
        host_.recompile();
        set_status("cannot use environment '" + env + "': " + why, true);
        return;
    }
    env_path_ = env;
    env_path_set_ = true;
    set_status("environment: " + env + " (precompute cached on disk)");
}

void Panel::draw_environment() {
    if (!ImGui::CollapsingHeader("Environment", ImGuiTreeNodeFlags_DefaultOpen)) return;
    auto& desc = host_.desc();
    const EnvironmentSettings s = environment_settings(desc);
    if (!s.available) {
        ImGui::TextWrapped("This pipeline has no EnvironmentCubemap pass: start the viewer with "
                           "--env FILE.hdr (or --env sky), or open pipelines/forward_ibl.json.");
        return;
    }
    ImGui::PushID("environment");  // "intensity", "file", ... are labels elsewhere too
    if (!env_path_set_) {
        env_path_ = s.env;
        env_path_set_ = true;
    }
    if (ImGui::InputText("file", &env_path_, ImGuiInputTextFlags_EnterReturnsTrue))
        open_environment(env_path_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("an equirectangular Radiance .hdr (Enter applies; or drop one on the "
                          "window), or 'sky' / 'neutral' / 'uniform' for a procedural environment");
    ImGui::SameLine();
    if (ImGui::SmallButton("sky")) open_environment("sky");
    ImGui::SameLine();
    if (ImGui::SmallButton("neutral")) open_environment(kNeutralEnv);

    float intensity = s.intensity;
    if (ImGui::SliderFloat("intensity", &intensity, 0.0f, 4.0f, "%.2f")) {
        set_environment_intensity(desc, intensity);
        dirty_ = true;
    }
    float rotation = s.rotation;
    if (ImGui::SliderFloat("rotation", &rotation, -180.0f, 180.0f, "%.0f deg")) {
        set_environment_rotation(desc, rotation);
        dirty_ = true;
    }
    // Background on/off/colour and blur: the Skybox pass's own declared params.
    if (int sky = find_pass_of_type(desc, "Skybox"); sky >= 0) {
        if (const auto* type = passes::builtin_registry().find("Skybox")) {
            ImGui::PushID("skybox");
            for (const char* name : {"background", "blur", "color"})
                if (const auto* p = type->find_param(name))
                    dirty_ |= draw_param(*p, std::size_t(sky));
            ImGui::PopID();
        }
    }
    ImGui::PopID();
}

}  // namespace facet::app
