#include "app/panel.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/desc_edit.h"
#include "app/environment_edit.h"
#include "app/errors.h"
#include "app/light_edit.h"
#include "app/paths.h"
#include "app/scene_loader.h"
#include "core/scene/import.h"
#include "passes/registry.h"

namespace facet::app {

namespace {

const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kDimColor(0.6f, 0.6f, 0.6f, 1.0f);

std::string bytes_text(std::uint64_t b) {
    char buf[64];
    if (b >= (1ull << 20))
        std::snprintf(buf, sizeof buf, "%.1f MiB", double(b) / double(1 << 20));
    else
        std::snprintf(buf, sizeof buf, "%.1f KiB", double(b) / 1024.0);
    return buf;
}

void help_tooltip(const std::string& help) {
    if (!help.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", help.c_str());
}

// The widget of one declared param. Returns true when the value changed.
bool param_widget(const graph::ParamDecl& d, graph::ParamValue& v) {
    const char* label = d.name.c_str();
    bool changed = false;
    switch (d.type) {
    case graph::ParamType::Bool: {
        bool b = std::holds_alternative<bool>(v) ? std::get<bool>(v) : false;
        if (ImGui::Checkbox(label, &b)) v = b, changed = true;
        break;
    }
    case graph::ParamType::Int: {
        int i = std::holds_alternative<int>(v) ? std::get<int>(v) : 0;
        if (d.min && d.max && *d.max - *d.min <= 4096.0) {
            changed = ImGui::SliderInt(label, &i, int(*d.min), int(*d.max));
        } else {
            changed =
                ImGui::DragInt(label, &i, 1.0f, d.min ? int(*d.min) : 0, d.max ? int(*d.max) : 0);
        }
        if (changed) {
            if (d.min) i = std::max(i, int(*d.min));
            if (d.max) i = std::min(i, int(*d.max));
            v = i;
        }
        break;
    }
    case graph::ParamType::Float: {
        float f = std::holds_alternative<float>(v) ? std::get<float>(v) : 0.0f;
        if (d.min && d.max) {
            const bool wide = *d.min > 0.0 && *d.max / *d.min > 1000.0;
            changed = ImGui::SliderFloat(label, &f, float(*d.min), float(*d.max), "%.4g",
                                         wide ? ImGuiSliderFlags_Logarithmic : 0);
        } else {
            changed = ImGui::DragFloat(label, &f, 0.01f, d.min ? float(*d.min) : -1e9f,
                                       d.max ? float(*d.max) : 1e9f, "%.4g");
        }
        if (changed) {
            if (d.min) f = std::max(f, float(*d.min));
            if (d.max) f = std::min(f, float(*d.max));
            v = f;
        }
        break;
    }
    case graph::ParamType::Enum: {
        std::string cur = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "";
        if (ImGui::BeginCombo(label, cur.c_str())) {
            for (const auto& c : d.choices) {
                if (ImGui::Selectable(c.c_str(), c == cur) && c != cur) v = c, changed = true;
            }
            ImGui::EndCombo();
        }
        break;
    }
    case graph::ParamType::Vec3:
    case graph::ParamType::Color: {
        glm::vec3 c = std::holds_alternative<glm::vec3>(v) ? std::get<glm::vec3>(v) : glm::vec3(0);
        float f[3] = {c.x, c.y, c.z};
        if (d.type == graph::ParamType::Color) {
            ImGuiColorEditFlags flags = ImGuiColorEditFlags_Float;
            if (!d.max || *d.max > 1.0) flags |= ImGuiColorEditFlags_HDR;
            changed = ImGui::ColorEdit3(label, f, flags);
        } else {
            changed = ImGui::DragFloat3(label, f, 0.01f, d.min ? float(*d.min) : 0.0f,
                                        d.max ? float(*d.max) : 0.0f);
        }
        if (changed) {
            for (float& x : f) {
                if (d.min) x = std::max(x, float(*d.min));
                if (d.max) x = std::min(x, float(*d.max));
            }
            v = glm::vec3(f[0], f[1], f[2]);
        }
        break;
    }
    case graph::ParamType::String: {
        std::string s = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "";
        if (ImGui::InputText(label, &s, ImGuiInputTextFlags_EnterReturnsTrue))
            v = s, changed = true;
        break;
    }
    }
    help_tooltip(d.help);
    return changed;
}

const graph::ParamDecl* first_enum(const graph::PassType& t) {
    for (const auto& p : t.params)
        if (p.type == graph::ParamType::Enum) return &p;
    return nullptr;
}

}  // namespace

bool is_image_path(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* e : {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".psd", ".gif", ".hdr", ".pic",
                          ".pnm", ".ppm", ".pgm"})
        if (ext == e) return true;
    return false;
}

Panel::Panel(Host& host, CameraController& camera) : host_(host), camera_(camera) {
    save_path_ = host.pipeline_path().string();
    model_path_ = host.scene_setup().path;
}

void Panel::set_status(const std::string& text, bool error) {
    status_ = text;
    status_error_ = error;
}

bool Panel::take_recompile(double now) {
    if (!dirty_) return false;
    // While a slider is held, compile at most ~7 times a second; once released, at once.
    if (ImGui::IsAnyItemActive() && now - last_recompile_ < 0.15) return false;
    dirty_ = false;
    last_recompile_ = now;
    return true;
}

void Panel::reimport(const SceneSetup& setup, bool keep_view) {
    try {
        host_.load_scene(setup, keep_view);
        if (!keep_view) camera_.reset(host_.camera(), host_.scene().bounds);
        set_status("loaded " +
                   (setup.path.empty() ? std::string("the built-in scene") : setup.path));
    } catch (const CliError& e) {
        std::string msg = e.what();
        for (const auto& d : e.details)
            msg += "\n" + d;
        set_status(msg, true);
    }
}

void Panel::open_file(const std::string& path) {
    SceneSetup setup = host_.scene_setup();
    if (is_environment_path(path) && find_pass_of_type(host_.desc(), "EnvironmentCubemap") >= 0) {
        open_environment(path);
        return;
    }
    if (is_image_path(path)) {
        if (setup.path.empty()) {
            set_status("maps apply to an imported model: load a model first (the built-in scene "
                       "has no maps)",
                       true);
            return;
        }
        const std::string slot = map_slots()[std::size_t(map_slot_)];
        std::erase_if(setup.maps, [&](const MapArg& m) { return m.slot == slot; });
        setup.maps.push_back({slot, path});
        map_path_ = path;
        reimport(setup, /*keep_view=*/true);
    } else {
        setup.path = path;
        setup.maps.clear();
        setup.camera.reset();  // the new model's cameras are not the old one's
        setup.orbit.reset();
        setup.lights.clear();
        setup.point_spot_lights.clear();
        model_path_ = path;
        reimport(setup, /*keep_view=*/false);
    }
}

void Panel::draw(const ViewerStats& stats) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 640), ImGuiCond_FirstUseEver);
    ImGui::Begin("Facet");
    ImGui::Text("%.2f ms  %.1f FPS", stats.frame_ms, stats.fps);
    if (host_.motion_state().reduced) {
        const graph::Extent r = host_.render_screen();
        ImGui::SameLine();
        ImGui::Text(" moving: %dx%d (%.0f %%)", r.width, r.height,
                    double(host_.motion_state().scale) * 100.0);
    }
    if (!status_.empty()) {
        if (status_error_) ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("%s", status_.c_str());
        if (status_error_) ImGui::PopStyleColor();
    }
    draw_pipeline();
    draw_display();
    draw_environment();
    draw_lights();
    draw_passes();
    draw_model();
    draw_camera();
    draw_timing(stats);
    draw_memory();
    ImGui::End();
}

void Panel::draw_pipeline() {
    if (!ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::TextWrapped("%s (%s)", display_path(host_.pipeline_path()).c_str(),
                       host_.desc().name.c_str());
    if (!host_.errors().empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("Reload failed; still rendering the last good pipeline:");
        for (const auto& e : host_.errors()) {
            if (!e.file.empty())
                ImGui::TextWrapped("%s%s%s", e.file.c_str(), e.line ? ":" : "",
                                   e.line ? std::to_string(e.line).c_str() : "");
            ImGui::TextWrapped("  %s", e.message.c_str());
        }
        ImGui::PopStyleColor();
    }
    if (ImGui::Button("Reload")) host_.reload();
    ImGui::SameLine();
    if (ImGui::Button("Save")) {
        try {
            host_.save_pipeline(save_path_);
            set_status("saved " + save_path_);
        } catch (const CliError& e) {
            set_status(e.what(), true);
        }
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##save_path", &save_path_);
    help_tooltip("Save writes the edited pipeline (with the panel's changes) to this file");
}

void Panel::draw_display() {
    if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const auto& registry = passes::builtin_registry();
    auto& desc = host_.desc();
    // Tone mapping: every declared param of the first Tonemap pass (operator, exposure, ...).
    if (int t = find_pass_of_type(desc, "Tonemap"); t >= 0) {
        if (const auto* type = registry.find("Tonemap")) {
            ImGui::PushID("tonemap");
            for (const auto& p : type->params)
                dirty_ |= draw_param(p, std::size_t(t));
            ImGui::PopID();
        }
    }
    // Debug view: "off" disables the pass, a choice enables it with that view. A pipeline
    // without one can get one appended (drawing onto the output).
    if (find_pass_of_type(desc, "DebugView") < 0) {
        if (const auto* type = registry.find("DebugView");
            type && ImGui::Button("Add a DebugView pass")) {
            std::string name = "debug";
            while (find_pass(desc, name) >= 0)
                name += "_";
            append_wired_pass(desc, *type, name);
            desc.passes.back().enabled = false;
            if (!host_.recompile()) {
                desc.passes.pop_back();
                set_status(
                    "this pipeline cannot take a DebugView pass: " +
                        (host_.errors().empty() ? std::string() : host_.errors().front().message),
                    true);
                host_.recompile();
            }
        }
        help_tooltip("the seed's render modes (albedo, normal, shadow map, ...) as a pass");
    }
    if (int d = find_pass_of_type(desc, "DebugView"); d >= 0) {
        const auto* type = registry.find("DebugView");
        const graph::ParamDecl* view = type ? first_enum(*type) : nullptr;
        if (view) {
            auto& pass = desc.passes[std::size_t(d)];
            const graph::ParamValue cur = param_value(pass, *view);
            const std::string label = pass.enabled ? std::get<std::string>(cur) : "off (render)";
            if (ImGui::BeginCombo("debug view", label.c_str())) {
                if (ImGui::Selectable("off (render)", !pass.enabled) && pass.enabled) {
                    pass.enabled = false;
                    dirty_ = true;
                }
                for (const auto& c : view->choices) {
                    const bool selected = pass.enabled && std::get<std::string>(cur) == c;
                    if (ImGui::Selectable(c.c_str(), selected) && !selected) {
                        pass.enabled = true;
                        set_param(desc, std::size_t(d), *view, c);
                        dirty_ = true;
                    }
                }
                ImGui::EndCombo();
            }
            help_tooltip(view->help);
        }
    }
}

bool Panel::draw_param(const graph::ParamDecl& decl, std::size_t pass_index) {
    auto& desc = host_.desc();
    graph::ParamValue v = param_value(desc.passes[pass_index], decl);
    if (!param_widget(decl, v)) return false;
    set_param(desc, pass_index, decl, v);
    return true;
}

void Panel::draw_passes() {
    if (!ImGui::CollapsingHeader("Passes")) return;
    const auto& registry = passes::builtin_registry();
    auto& desc = host_.desc();
    const auto& plan = host_.plan();
    for (std::size_t i = 0; i < desc.passes.size(); ++i) {
        auto& pass = desc.passes[i];
        ImGui::PushID(int(i));
        if (ImGui::Checkbox("##enabled", &pass.enabled)) dirty_ = true;
        help_tooltip("enable / disable the pass (readers get the slots' fallbacks)");
        ImGui::SameLine();
        const bool open = ImGui::TreeNode("pass", "%s (%s)", pass.name.c_str(), pass.type.c_str());
        for (const auto& c : plan.culled)
            if (c.name == pass.name && pass.enabled) {
                ImGui::SameLine();
                ImGui::TextColored(kDimColor, "culled");
                help_tooltip(c.reason);
            }
        if (open) {
            if (const auto* type = registry.find(pass.type)) {
                if (!type->help.empty()) ImGui::TextColored(kDimColor, "%s", type->help.c_str());
                for (const auto& p : type->params)
                    dirty_ |= draw_param(p, i);
                if (type->params.empty()) ImGui::TextColored(kDimColor, "(no parameters)");
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

Panel::LightRow Panel::light_row(const Light& light) const {
    return {angles_of(light), light_target(light, host_.scene().bounds)};
}

void Panel::sync_lights() {
    const auto& lights = host_.scene().lights;
    if (light_generation_ == host_.scene_generation() && light_rows_.size() == lights.size())
        return;
    light_rows_.clear();
    for (const auto& l : lights)
        light_rows_.push_back(light_row(l));
    light_generation_ = host_.scene_generation();
}

void Panel::draw_lights() {
    if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) return;
    sync_lights();
    auto& lights = host_.scene().lights;
    const Bounds& bounds = host_.scene().bounds;
    static const char* const kKinds[] = {"directional", "point", "spot"};
    int remove = -1;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        auto& l = lights[i];
        auto& row = light_rows_[i];
        ImGui::PushID(int(i));
        ImGui::Separator();
        const std::string name = l.name.empty() ? "light " + std::to_string(i) : l.name;
        const bool open = ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "%s (%s)",
                                            name.c_str(), light_type_name(l.type));
        help_tooltip(light_summary(l));
        ImGui::SameLine();
        if (ImGui::SmallButton("remove")) remove = int(i);
        if (open) {
            int kind = int(l.type);
            if (ImGui::Combo("kind", &kind, kKinds, 3) && kind != int(l.type)) {
                change_light_type(l, LightType(kind), bounds);
                row = light_row(l);
            }
            if (l.type == LightType::Directional) {
                bool moved = ImGui::SliderFloat("azimuth", &row.angles.azimuth_deg, -180.0f, 180.0f,
                                                "%.1f deg");
                help_tooltip("about +Y: 0 = light arriving from +Z, 90 = from +X");
                moved |= ImGui::SliderFloat("elevation", &row.angles.elevation_deg, -90.0f, 90.0f,
                                            "%.1f deg");
                if (moved)
                    l.direction =
                        light_from_angles(row.angles.azimuth_deg, row.angles.elevation_deg, 1.0f)
                            .direction;
            } else {
                const float step = std::max(bounds.valid() ? bounds.radius() : 1.0f, 1e-3f) * 0.01f;
                if (ImGui::DragFloat3("position", &l.position.x, step, 0.0f, 0.0f, "%.3f") &&
                    l.type == LightType::Spot && !aim_light(l, row.target))
                    row.target = light_target(l, bounds);  // on the target: keep the old direction
                help_tooltip("metres, world space");
                if (l.type == LightType::Spot) {
                    if (ImGui::DragFloat3("target", &row.target.x, step, 0.0f, 0.0f, "%.3f"))
                        aim_light(l, row.target);
                    help_tooltip("the point the spot aims at (world space)");
                    float inner = glm::degrees(l.inner_cone_angle),
                          outer = glm::degrees(l.outer_cone_angle);
                    bool cone =
                        ImGui::DragFloat("inner cone", &inner, 0.1f, 0.0f, 90.0f, "%.1f deg");
                    cone |= ImGui::DragFloat("outer cone", &outer, 0.1f, 0.0f, 90.0f, "%.1f deg");
                    help_tooltip("angles from the axis: full intensity inside the inner, none "
                                 "outside the outer");
                    if (cone) set_cone_degrees(l, inner, outer);
                }
                float range = l.range;
                if (ImGui::DragFloat("range", &range, step, 0.0f, 1e6f,
                                     range > 0.0f ? "%.3f m" : "unlimited"))
                    set_range(l, range);
                help_tooltip(
                    "where the light fades to zero (metres); 0 = unlimited (inverse square)");
            }
            float c[3] = {l.color.r, l.color.g, l.color.b};
            if (ImGui::ColorEdit3("colour", c, ImGuiColorEditFlags_Float))
                l.color = {c[0], c[1], c[2]};
            const std::string unit = std::string("%.2f ") + intensity_unit(l.type);
            if (ImGui::DragFloat("intensity", &l.intensity,
                                 l.type == LightType::Directional ? 0.05f : 0.5f, 0.0f, 1e6f,
                                 unit.c_str()))
                l.intensity = std::max(l.intensity, 0.0f);
            ImGui::Checkbox("casts shadow", &l.casts_shadow);
            if (l.type == LightType::Directional && l.casts_shadow) {
                ImGui::SliderInt("cascades", &l.shadow_cascades, 1, kMaxShadowCascades);
                l.shadow_cascades = std::clamp(l.shadow_cascades, 1, kMaxShadowCascades);
                help_tooltip("cascaded shadow maps splitting the view's depth (ShadowDepth's "
                             "cascade_lambda)");
            }
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (remove >= 0) {
        lights.erase(lights.begin() + remove);
        light_rows_.erase(light_rows_.begin() + remove);
    }
    ImGui::SetNextItemWidth(110.0f);
    ImGui::Combo("##new_kind", &new_light_type_, kKinds, 3);
    ImGui::SameLine();
    if (ImGui::Button("Add light")) {
        lights.push_back(new_light(LightType(new_light_type_), bounds, lights.size()));
        light_rows_.push_back(light_row(lights.back()));
    }
    help_tooltip("a shadow-casting light adds a ShadowDepth instance");
    // Positions, directions, colours, intensities, ranges and cones are read every frame; the
    // Host recompiles only when the count, the kinds or the shadow casters changed.
    host_.lights_changed();
}

void Panel::draw_model() {
    if (!ImGui::CollapsingHeader("Model")) return;
    const Scene& scene = host_.scene();
    ImGui::TextWrapped("%s", scene.source.c_str());
    ImGui::Text("%zu triangles, %zu meshes, %zu materials, %zu textures", scene.triangle_count(),
                scene.meshes.size(), scene.materials.size(), scene.textures.size());
    ImGui::InputText("model", &model_path_);
    help_tooltip("a glTF / GLB / OBJ / FBX file; or drop one on the window");
    if (ImGui::Button("Load model") && !model_path_.empty()) open_file(model_path_);
    ImGui::SameLine();
    if (ImGui::Button("Built-in scene")) {
        SceneSetup setup;
        model_path_.clear();
        reimport(setup, false);
    }

    if (!scene.variants.empty()) {  // KHR_materials_variants: switching only rebinds materials
        const std::string current = scene.variant >= 0
                                        ? scene.variants[std::size_t(scene.variant)].name
                                        : "(default materials)";
        if (ImGui::BeginCombo("variant", current.c_str())) {
            if (ImGui::Selectable("(default materials)", scene.variant < 0) && scene.variant >= 0)
                host_.select_variant(-1);
            for (std::size_t i = 0; i < scene.variants.size(); ++i)
                if (ImGui::Selectable(scene.variants[i].name.c_str(), int(i) == scene.variant) &&
                    int(i) != scene.variant)
                    host_.select_variant(int(i));
            ImGui::EndCombo();
        }
        help_tooltip("the file's KHR_materials_variants (render: --variant NAME)");
    }

    SceneSetup setup = host_.scene_setup();
    ImGui::Separator();
    const auto& slots = map_slots();
    if (ImGui::BeginCombo("map slot", slots[std::size_t(map_slot_)].c_str())) {
        for (std::size_t i = 0; i < slots.size(); ++i)
            if (ImGui::Selectable(slots[i].c_str(), int(i) == map_slot_)) map_slot_ = int(i);
        ImGui::EndCombo();
    }
    ImGui::InputText("map file", &map_path_);
    help_tooltip(
        "an image for the selected slot on every material; or drop an image on the window");
    if (ImGui::Button("Apply map") && !map_path_.empty()) open_file(map_path_);
    for (std::size_t i = 0; i < setup.maps.size(); ++i) {
        ImGui::PushID(int(i));
        if (ImGui::SmallButton("x")) {
            SceneSetup s = setup;
            s.maps.erase(s.maps.begin() + long(i));
            reimport(s, true);
            ImGui::PopID();
            return;
        }
        ImGui::SameLine();
        ImGui::Text("%s = %s", setup.maps[i].slot.c_str(), setup.maps[i].path.c_str());
        ImGui::PopID();
    }

    // Colour space of the selected slot (the seed's per-map sRGB toggle, with "auto").
    const std::string slot = slots[std::size_t(map_slot_)];
    std::string space = "auto";
    for (const auto& c : setup.color_spaces)
        if (c.rfind(slot + "=", 0) == 0) space = c.substr(slot.size() + 1);
    if (ImGui::BeginCombo("colour space", space.c_str())) {
        for (const char* s : {"auto", "linear", "srgb"}) {
            if (ImGui::Selectable(s, space == s) && space != s) {
                SceneSetup next = setup;
                std::erase_if(next.color_spaces,
                              [&](const std::string& c) { return c.rfind(slot + "=", 0) == 0; });
                if (std::string(s) != "auto") next.color_spaces.push_back(slot + "=" + s);
                reimport(next, true);
            }
        }
        ImGui::EndCombo();
    }
    help_tooltip(
        "how the selected slot's textures are decoded (auto: sRGB for albedo and emissive)");
    bool flip = setup.flip_v;
    if (ImGui::Checkbox("flip V", &flip)) {
        SceneSetup next = setup;
        next.flip_v = flip;
        reimport(next, true);
        return;
    }
    draw_materials();
}

void Panel::draw_camera() {
    if (!ImGui::CollapsingHeader("Camera")) return;
    int mode = camera_.mode() == CameraController::Mode::Orbit ? 0 : 1;
    if (ImGui::RadioButton("orbit", &mode, 0)) camera_.set_mode(CameraController::Mode::Orbit);
    ImGui::SameLine();
    if (ImGui::RadioButton("fly", &mode, 1)) camera_.set_mode(CameraController::Mode::Fly);
    ImGui::SameLine();
    if (ImGui::Button("Frame (F)")) camera_.frame(host_.scene().bounds);
    ImGui::SameLine();
    if (ImGui::Button("Reset")) camera_.reset(host_.initial_camera(), host_.scene().bounds);
    ImGui::Text("yaw %.1f  pitch %.1f  distance %.3g", camera_.yaw_deg(), camera_.pitch_deg(),
                camera_.distance());
    ImGui::TextColored(kDimColor,
                       "orbit: left drag rotate, right drag / shift+left pan, wheel zoom, F frame\n"
                       "fly (Tab toggles): WASD move, Q/E down/up, hold right button to look,\n"
                       "wheel = speed");
}

void Panel::draw_timing(const ViewerStats& stats) {
    if (!ImGui::CollapsingHeader("Timing", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const double now = ImGui::GetTime();
    if (now - last_report_ > 0.5) {
        report_ = host_.executor().report();
        last_report_ = now;
    }
    ImGui::Text("frame %.2f ms (%.1f FPS, last %.1f ms); passes: GPU %.2f ms, CPU %.2f ms",
                stats.frame_ms, stats.fps, stats.last_frame_ms, report_.frame_gpu_ms,
                report_.frame_cpu_ms);
    if (stats.motion) {
        // The moving-camera policy (app/motion_policy.h): fewer pixels while the camera moves.
        ImGui::Checkbox("cheaper frames while moving", &stats.motion->enabled);
        help_tooltip("While the camera moves, render at a lower resolution (and without the\n"
                     "passes given by --motion-disable) to stay near the target frame time;\n"
                     "the full frame returns when the camera rests.");
        if (stats.motion->enabled) {
            float target = float(stats.motion->target_ms);
            if (ImGui::SliderFloat("target ms", &target, 16.0f, 500.0f, "%.0f"))
                stats.motion->target_ms = double(target);
        }
    }
    if (ImGui::BeginTable("timing", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("GPU ms");
        ImGui::TableSetupColumn("CPU ms");
        ImGui::TableHeadersRow();
        for (const auto& p : report_.passes) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::Text("%s", p.pass.c_str());
            help_tooltip(p.type);
            ImGui::TableSetColumnIndex(1);
            ImGui::Text("%.3f", p.gpu_ms);
            ImGui::TableSetColumnIndex(2);
            ImGui::Text("%.3f", p.cpu_ms);
        }
        ImGui::EndTable();
    }
}

void Panel::draw_memory() {
    if (!ImGui::CollapsingHeader("Memory")) return;
    const auto& plan = host_.plan();
    ImGui::Text("transients: %s aliased, %s without aliasing",
                bytes_text(plan.bytes_aliased).c_str(), bytes_text(plan.bytes_unaliased).c_str());
    if (plan.bytes_unaliased > 0)
        ImGui::Text("aliasing saves %.1f%%",
                    100.0 * (1.0 - double(plan.bytes_aliased) / double(plan.bytes_unaliased)));
    ImGui::Text("persistent: %s", bytes_text(plan.bytes_persistent).c_str());
    if (plan.bytes_history > 0)  // part of persistent: two textures per history resource
        ImGui::Text("of which history: %s", bytes_text(plan.bytes_history).c_str());
    ImGui::Text("%zu resources in %zu textures; %zu passes, %zu culled", plan.resources.size(),
                plan.physical.size(), plan.passes.size(), plan.culled.size());
}

}  // namespace facet::app
