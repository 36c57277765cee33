#include "passes/shadow_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace facet::passes {

glm::vec3 shadow_up_vector(const glm::vec3& forward) {
    const glm::vec3 f = glm::normalize(forward);
    return std::abs(f.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
}

ShadowFit fit_directional_shadow(const Bounds& world_bounds, const glm::vec3& direction,
                                 int resolution) {
    ShadowFit fit;
    glm::vec3 dir = direction;
    if (!(glm::dot(dir, dir) > 1e-20f)) dir = glm::vec3(0, -1, 0);
    dir = glm::normalize(dir);
    Bounds b = world_bounds;
    if (!b.valid()) {
        b.min = glm::vec3(-1.0f);
        b.max = glm::vec3(1.0f);
    }
    const glm::vec3 center = b.center();
    const float radius = std::max(b.radius(), 1e-3f);
    // Eye on the light side of the bounds; the box below is what matters, not the eye.
    fit.view = glm::lookAt(center - dir * (2.0f * radius), center, shadow_up_vector(dir));

    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        const glm::vec3 p = glm::vec3(fit.view * glm::vec4(corner, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Never a zero-size box (a flat plane seen edge-on, a single point).
    const float min_size = radius * 1e-3f;
    for (int a = 0; a < 3; ++a) {
        if (hi[a] - lo[a] < min_size) {
            const float mid = 0.5f * (hi[a] + lo[a]);
            lo[a] = mid - 0.5f * min_size;
            hi[a] = mid + 0.5f * min_size;
        }
    }
    const int res = std::max(resolution, 1);
    // One texel of margin on each side in x/y (the size grows by 2 texels of the final size).
    const glm::vec2 size(hi.x - lo.x, hi.y - lo.y);
    const glm::vec2 margin = size / float(std::max(res - 2, 1));
    lo.x -= margin.x;
    hi.x += margin.x;
    lo.y -= margin.y;
    hi.y += margin.y;
    const float zpad = 0.01f * (hi.z - lo.z) + 1e-4f * radius;
    lo.z -= zpad;
    hi.z += zpad;
    // View space looks down -z: near = -hi.z, far = -lo.z.
    fit.projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
    fit.view_proj = fit.projection * fit.view;
    fit.extent = glm::vec2(hi.x - lo.x, hi.y - lo.y);
    fit.texel_world = std::max(fit.extent.x, fit.extent.y) / float(res);
    fit.depth_range = hi.z - lo.z;
    return fit;
}

ViewVolume view_volume(const Camera& camera, float aspect) {
    ViewVolume v;
    v.position = camera.position;
    v.forward = camera.forward();
    v.tan_half_fov_y = std::tan(0.5f * camera.yfov);
    v.aspect = aspect > 0.0f ? aspect : 1.0f;
    v.znear = camera.znear;
    v.zfar = camera.zfar;
    return v;
}

SliceSphere slice_bounding_sphere(const ViewVolume& v, float near, float far) {
    const float n = std::max(near, 0.0f), f = std::max(far, n);
    // k: a slice corner at view depth d lies d·k off the axis.
    const float ty = v.tan_half_fov_y, tx = ty * v.aspect;
    const float k2 = tx * tx + ty * ty;
    // The centre depth z equalising the distance to the near and far corners,
    // (z − n)² + n²k² = (f − z)² + f²k², or the far plane's centre when that lies beyond it
    // (a wide frustum: the far corners alone set the radius).
    float z = 0.5f * (f + n) * (1.0f + k2);
    float r2;
    if (z >= f) {
        z = f;
        r2 = f * f * k2;
    } else {
        r2 = (f - z) * (f - z) + f * f * k2;
    }
    glm::vec3 fwd = v.forward;
    if (!(glm::dot(fwd, fwd) > 1e-20f)) fwd = glm::vec3(0, 0, -1);
    return {v.position + glm::normalize(fwd) * z, std::sqrt(r2)};
}

namespace {

struct LightBox {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
};

LightBox light_space_box(const Bounds& b, const glm::mat4& rot) {
    LightBox box;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        const glm::vec3 p = glm::vec3(rot * glm::vec4(corner, 1.0f));
        box.lo = glm::min(box.lo, p);
        box.hi = glm::max(box.hi, p);
    }
    return box;
}

}  // namespace

ShadowFit fit_directional_shadow_to_view(const Bounds& world_bounds, const glm::vec3& direction,
                                         const ViewVolume& view, float near, float far,
                                         int resolution) {
    if (!world_bounds.valid()) return fit_directional_shadow(world_bounds, direction, resolution);
    glm::vec3 dir = direction;
    if (!(glm::dot(dir, dir) > 1e-20f)) dir = glm::vec3(0, -1, 0);
    dir = glm::normalize(dir);
    const float zfar = view.zfar > view.znear ? view.zfar : view.znear * 1000.0f;
    const float n = std::clamp(near, 0.0f, zfar);
    const float f = far > n && far < zfar ? far : zfar;

    // A rotation only, the same basis as fit_directional_shadow: light-space coordinates of a
    // fixed world point never change, which is what makes the snapping below meaningful.
    const glm::mat4 rot = glm::lookAt(glm::vec3(0.0f), dir, shadow_up_vector(dir));
    const LightBox scene = light_space_box(world_bounds, rot);
    const SliceSphere sphere = slice_bounding_sphere(view, n, f);
    const glm::vec3 c = glm::vec3(rot * glm::vec4(sphere.center, 1.0f));
    const glm::vec2 slo = glm::vec2(c) - sphere.radius, shi = glm::vec2(c) + sphere.radius;

    // A small scene, or a view that sees all of it: the scene bounds are the limit.
    if (scene.lo.x >= slo.x && scene.hi.x <= shi.x && scene.lo.y >= slo.y && scene.hi.y <= shi.y)
        return fit_directional_shadow(world_bounds, dir, resolution);

    const int res = std::max(resolution, 2);
    const float min_size = std::max(world_bounds.radius(), 1e-3f) * 1e-3f;
    ShadowFit fit;
    glm::vec3 lo, hi;
    for (int a = 0; a < 2; ++a) {
        // Receivers: the sphere's square ∩ the scene's box (empty when the camera looks away
        // from the scene: then any box of the right size will do; keep it on the scene).
        float r_lo = std::max(slo[a], scene.lo[a]), r_hi = std::min(shi[a], scene.hi[a]);
        if (r_lo > r_hi) r_lo = r_hi = 0.5f * (scene.lo[a] + scene.hi[a]);
        // The size comes from quantities fixed for the whole orbit (the sphere's radius, the
        // scene's box), never from the intersection, so the texel size never changes. One
        // texel more than the receivers need: snapping the origin down moves it by < 1 texel.
        const float size =
            std::max(std::min(2.0f * sphere.radius, scene.hi[a] - scene.lo[a]), min_size);
        const float texel = size / float(res - 1);
        lo[a] = std::floor(r_lo / texel) * texel;
        hi[a] = lo[a] + texel * float(res);
    }
    const float zpad =
        0.01f * (scene.hi.z - scene.lo.z) + 1e-4f * std::max(world_bounds.radius(), 1e-3f);
    lo.z = scene.lo.z - zpad;
    hi.z = scene.hi.z + zpad;
    fit.view = rot;
    // View space looks down -z: near = -hi.z, far = -lo.z.
    fit.projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z, -lo.z);
    fit.view_proj = fit.projection * fit.view;
    fit.extent = glm::vec2(hi.x - lo.x, hi.y - lo.y);
    fit.texel_world = std::max(fit.extent.x, fit.extent.y) / float(res);
    fit.depth_range = hi.z - lo.z;
    return fit;
}

std::vector<float> cascade_splits(float near, float far, int count, float lambda) {
    const int k = std::clamp(count, 1, 4);
    const float n = std::max(near, 1e-6f), f = std::max(far, n);
    const float l = std::clamp(lambda, 0.0f, 1.0f);
    std::vector<float> s(std::size_t(k) + 1);
    for (int i = 0; i <= k; ++i) {
        const float t = float(i) / float(k);
        s[std::size_t(i)] = l * n * std::pow(f / n, t) + (1.0f - l) * (n + (f - n) * t);
    }
    s.front() = n;  // exact ends, whatever pow rounds to
    s.back() = f;
    return s;
}

CascadeFit fit_cascades(const Bounds& world_bounds, const glm::vec3& direction,
                        const ViewVolume& view, float shadow_distance, int count, float lambda,
                        int resolution) {
    const float zfar = view.zfar > view.znear ? view.zfar : view.znear * 1000.0f;
    const float f = shadow_distance > view.znear && shadow_distance < zfar ? shadow_distance : zfar;
    CascadeFit out;
    out.splits = cascade_splits(view.znear, f, count, lambda);
    for (std::size_t i = 0; i + 1 < out.splits.size(); ++i)
        out.boxes.push_back(fit_directional_shadow_to_view(
            world_bounds, direction, view, out.splits[i], out.splits[i + 1], resolution));
    return out;
}

int auto_shadow_resolution(int width, int height, int lo, int hi) {
    const int m = std::max({width, height, 1});
    int p = 1;
    while (p < m && p < (1 << 30))
        p <<= 1;
    return std::clamp(p, lo, std::max(lo, hi));
}

}  // namespace facet::passes
