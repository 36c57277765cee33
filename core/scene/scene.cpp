// Scene helpers: bounds, counts, the default light rig and cameras.
#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace facet {

Bounds compute_bounds(const std::vector<Vertex>& vertices) {
    Bounds b;
    for (const auto& v : vertices)
        b.extend(v.position);
    return b;
}

glm::vec3 mesh_centroid(const MeshData& mesh) {
    glm::dvec3 sum(0.0);  // double: a million indices of float positions would lose digits
    for (std::uint32_t i : mesh.indices) {
        if (i >= mesh.vertices.size()) {
            const Bounds b = compute_bounds(mesh.vertices);
            return b.valid() ? b.center() : glm::vec3(0.0f);
        }
        sum += glm::dvec3(mesh.vertices[i].position);
    }
    if (!mesh.indices.empty()) return glm::vec3(sum / double(mesh.indices.size()));
    const Bounds b = compute_bounds(mesh.vertices);
    return b.valid() ? b.center() : glm::vec3(0.0f);
}

Bounds transform_bounds(const Bounds& b, const glm::mat4& m) {
    Bounds out;
    if (!b.valid()) return out;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        out.extend(glm::vec3(m * glm::vec4(corner, 1.0f)));
    }
    return out;
}

Bounds Scene::instance_bounds(const MeshInstance& instance) const {
    if (instance.mesh < 0 || std::size_t(instance.mesh) >= meshes.size()) return {};
    const MeshData& mesh = meshes[std::size_t(instance.mesh)];
    const Bounds local =
        mesh.local_bounds.valid() ? mesh.local_bounds : compute_bounds(mesh.vertices);
    return transform_bounds(local, instance.transform);
}

void Scene::update_bounds() {
    bounds = Bounds{};
    for (auto& mesh : meshes)
        if (!mesh.local_bounds.valid()) mesh.local_bounds = compute_bounds(mesh.vertices);
    for (const auto& inst : instances)
        bounds.extend(instance_bounds(inst));
}

std::size_t Scene::triangle_count() const {
    std::size_t n = 0;
    for (const auto& inst : instances)
        if (inst.mesh >= 0 && std::size_t(inst.mesh) < meshes.size())
            n += meshes[std::size_t(inst.mesh)].indices.size() / 3;
    return n;
}

const char* light_type_name(LightType type) {
    switch (type) {
    case LightType::Directional:
        return "directional";
    case LightType::Point:
        return "point";
    case LightType::Spot:
        return "spot";
    }
    return "?";
}

// A lobe is used when it changes the shading: the layered variants are only for those draws, and
// only metallic-roughness materials have them (the extensions extend that model).
bool Material::uses_specular_ext() const {
    return shading == ShadingModel::MetallicRoughness &&
           (ior != 1.5f || specular_strength != 1.0f || specular_color != glm::vec3(1.0f) ||
            specular_texture.valid() || specular_color_texture.valid());
}
bool Material::uses_clearcoat() const {
    return shading == ShadingModel::MetallicRoughness && clearcoat_factor > 0.0f;
}
bool Material::uses_sheen() const {
    return shading == ShadingModel::MetallicRoughness &&
           glm::any(glm::greaterThan(sheen_color, glm::vec3(0.0f)));
}

bool Material::uses_iridescence() const {
    return shading == ShadingModel::MetallicRoughness && iridescence_factor > 0.0f;
}

bool Material::uses_anisotropy() const {
    return shading == ShadingModel::MetallicRoughness && anisotropy_strength > 0.0f;
}

bool Material::uses_transmission() const {
    return shading == ShadingModel::MetallicRoughness &&
           (transmission_factor > 0.0f || transmission_texture.valid());
}

const char* shading_model_name(ShadingModel model) {
    switch (model) {
    case ShadingModel::MetallicRoughness:
        return "metallic-roughness";
    case ShadingModel::SpecularGlossiness:
        return "specular-glossiness";
    case ShadingModel::Unlit:
        return "unlit";
    }
    return "?";
}

int Scene::mesh_material(int mesh, int variant) const {
    const MeshData& m = meshes[std::size_t(mesh)];
    if (variant >= 0 && std::size_t(variant) < m.variant_materials.size() &&
        m.variant_materials[std::size_t(variant)] >= 0)
        return m.variant_materials[std::size_t(variant)];
    return m.material;
}

int Scene::find_variant(const std::string& name) const {
    for (std::size_t i = 0; i < variants.size(); ++i)
        if (variants[i].name == name) return int(i);
    return -1;
}

int Scene::shadow_light_count() const {
    return int(std::count_if(lights.begin(), lights.end(),
                             [](const DirectionalLight& l) { return l.casts_shadow; }));
}

std::vector<int> Scene::shadow_light_indices() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < lights.size(); ++i)
        if (lights[i].casts_shadow) out.push_back(int(i));
    return out;
}

DirectionalLight light_from_angles(float azimuth_deg, float elevation_deg, float lux,
                                   glm::vec3 color) {
    const float az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
    // Unit vector from the scene towards the light; the light travels the other way.
    const glm::vec3 to_light(std::sin(az) * std::cos(el), std::sin(el),
                             std::cos(az) * std::cos(el));
    DirectionalLight l;
    l.direction = -glm::normalize(to_light);
    l.color = color;
    l.intensity = lux;
    l.casts_shadow = true;
    return l;
}

std::vector<DirectionalLight> default_lights() {
    // Key: warm white from the upper front-left; fill: dimmer, cooler, from the front-right and
    // lower, so the two shadows fall in different directions.
    DirectionalLight key = light_from_angles(-40.0f, 50.0f, 3.0f, glm::vec3(1.0f, 0.96f, 0.9f));
    key.name = "key";
    DirectionalLight fill = light_from_angles(65.0f, 30.0f, 1.0f, glm::vec3(0.9f, 0.95f, 1.0f));
    fill.name = "fill";
    return {key, fill};
}

namespace {
// Near/far planes that hold a sphere (center c, radius r) seen from `eye` looking along `fwd`.
void fit_planes(Camera& cam, glm::vec3 c, float r) {
    const float d = glm::dot(c - cam.position, cam.forward());
    const float margin = r * 1.05f + 1e-4f;
    const float far = std::max(d + margin, 1e-3f);
    // Keep the depth range ratio bounded (precision) when the camera is inside the sphere.
    const float near = std::max(d - margin, far * 1e-4f);
    cam.znear = near;
    cam.zfar = std::max(far, near * 2.0f);
}
}  // namespace

Camera orbit_camera(const Bounds& bounds, float yaw_deg, float pitch_deg, float distance_radii,
                    float yfov_rad) {
    const glm::vec3 c = bounds.valid() ? bounds.center() : glm::vec3(0.0f);
    float r = bounds.valid() ? bounds.radius() : 1.0f;
    if (!(r > 1e-6f) || !std::isfinite(r)) r = 1.0f;
    const float yaw = glm::radians(yaw_deg);
    const float pitch = glm::radians(std::clamp(pitch_deg, -89.0f, 89.0f));
    const glm::vec3 dir(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                        std::cos(yaw) * std::cos(pitch));
    Camera cam;
    cam.name = "orbit";
    cam.target = c;
    cam.position = c + dir * (r * std::max(distance_radii, 1e-3f));
    cam.up = glm::vec3(0, 1, 0);
    cam.yfov = yfov_rad;
    fit_planes(cam, c, r);
    return cam;
}

glm::vec3 Camera::forward() const {
    const glm::vec3 f = target - position;
    const float len = glm::length(f);
    return len > 0.0f && std::isfinite(len) ? f / len : glm::vec3(0, 0, -1);
}

glm::mat4 Camera::view() const {
    const glm::vec3 f = forward();
    glm::vec3 u = glm::length(up) > 0.0f ? glm::normalize(up) : glm::vec3(0, 1, 0);
    // lookAt degenerates when up is parallel to the view direction: pick another up.
    if (std::abs(glm::dot(f, u)) > 0.9999f)
        u = std::abs(f.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
    return glm::lookAt(position, position + f, u);
}

glm::mat4 Camera::projection(float viewport_aspect) const {
    const float a =
        viewport_aspect > 0.0f && std::isfinite(viewport_aspect) ? viewport_aspect : 1.0f;
    const float n = znear > 0.0f ? znear : 0.1f;
    const float f = zfar > n ? zfar : n * 1000.0f;
    return glm::perspective(yfov, a, n, f);
}

}  // namespace facet
