// GroundShadow: a unit box (no floor of its own) under directional lights, the catcher drawn
// onto PBRForward's image over a solid background. Every pixel is classified by ray casting:
// on the box (unchanged), on the ground in the box's shadow (background × (1 − opacity × the
// blocked share of direct light)), on the ground in the light or off the ground (the background,
// bit for bit).
#include <cmath>
#include <limits>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "graph/compiler.h"
#include "graph/pipeline_desc.h"
#include "passes/registry.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

const glm::vec3 kBoxLo(-0.5f, 0.0f, -0.5f), kBoxHi(0.5f, 1.0f, 0.5f);
const glm::vec4 kBackground(0.25f, 0.5f, 0.75f, 1.0f);
constexpr float kOpacity = 0.6f;
constexpr float kHalfWidth = 4.0f;  // size 8 × the box's unit footprint / 2
const Camera kCam = test::look_camera({2.0f, 9.0f, 2.5f}, {0.0f, 0.0f, -0.3f}, 1.0f, 30.0f, 50.0f);

// Slab test: does the ray (origin, dir) hit the box [lo, hi] at t > 0?
bool hits_box(glm::vec3 o, glm::vec3 d, glm::vec3 lo, glm::vec3 hi) {
    float t0 = 0.0f, t1 = std::numeric_limits<float>::max();
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12f) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// Is ground point p in the box's shadow from light direction `dir`: 1 inside (by `margin`),
// 0 outside (by `margin`), -1 too close to the edge to say.
int box_shadow(glm::vec3 p, glm::vec3 dir, float margin) {
    const glm::vec3 to_light = -glm::normalize(dir);
    if (hits_box(p, to_light, kBoxLo + margin, kBoxHi - margin)) return 1;
    if (!hits_box(p, to_light, kBoxLo - margin, kBoxHi + margin)) return 0;
    return -1;
}

Scene box_scene(std::vector<Light> lights) {
    Scene s;
    s.source = "<test box>";
    test::add_object(s, test::make_box(glm::vec3(0.5f)),
                     test::flat_material(glm::vec3(0.5f, 0.4f, 0.3f), 0.0f, 0.6f),
                     glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.5f, 0)));
    s.lights = std::move(lights);
    return s;
}

// PBRForward over the background, then GroundShadow on copies of its colour and depth.
struct GroundRun {
    std::vector<float> before, after;
    int width = 0;
    glm::vec4 at(const std::vector<float>& px, int x, int y) const {
        const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
        return {px[i], px[i + 1], px[i + 2], px[i + 3]};
    }
};

GroundRun run_ground(test::TestFrame& tf,
                     const std::vector<std::pair<std::string, graph::ParamValue>>& params) {
    test::ForwardOptions o;
    o.forward_params = {{"clear_color", glm::vec3(kBackground)}};
    test::ForwardRun fw(tf, o);
    const int w = tf.size.width, h = tf.size.height;
    test::PassHarness g("GroundShadow", "ground");
    g.set("size", 2.0f * kHalfWidth);  // the box's footprint is 1 × 1
    g.set("fade", 0.0f);
    g.set("offset", 0.0f);  // the ground at y = 0, where the box stands
    g.set("opacity", kOpacity);
    for (const auto& [k, v] : params)
        g.set(k, v);
    g.input_array("shadow_maps", fw.shadow_maps());
    g.input_buffers("shadow_views", fw.shadow_views());
    const auto& color = g.output("color", {graph::Format::RGBA32F, w, h, 1, 1});
    const auto& depth = g.output("depth", {graph::Format::Depth32F, w, h, 1, 1});
    glCopyImageSubData(fw.hdr().texture, GL_TEXTURE_2D, 0, 0, 0, 0, color.texture, GL_TEXTURE_2D, 0,
                       0, 0, 0, w, h, 1);
    glCopyImageSubData(fw.depth().texture, GL_TEXTURE_2D, 0, 0, 0, 0, depth.texture, GL_TEXTURE_2D,
                       0, 0, 0, 0, w, h, 1);
    g.keep_preserved_outputs();
    g.run(tf.frame);
    return {fw.pixels(), test::read_rgba(color), w};
}

// What a pixel's ray sees: the box (-1 unsure), the ground point, or nothing.
enum class Sees { Box, Ground, Nothing, Unsure };
Sees classify(const test::TestFrame& tf, int x, int y, glm::vec3& ground) {
    const auto r = test::pixel_ray(tf, x, y);
    if (hits_box(r.origin, r.dir, kBoxLo + 0.02f, kBoxHi - 0.02f)) return Sees::Box;
    if (hits_box(r.origin, r.dir, kBoxLo - 0.02f, kBoxHi + 0.02f)) return Sees::Unsure;
    if (r.dir.y >= -1e-6f) return Sees::Nothing;
    ground = r.origin - r.origin.y / r.dir.y * r.dir;
    const float edge = std::max(std::abs(ground.x), std::abs(ground.z));
    if (std::abs(edge - kHalfWidth) < 0.05f) return Sees::Unsure;
    return edge < kHalfWidth ? Sees::Ground : Sees::Nothing;
}

struct Counts {
    int box = 0, shadow = 0, lit = 0, off = 0;
};

// Checks every pixel; `shadow_factor(p)` is the expected darkening at ground point p (1 = lit),
// or a negative value where p is too near a shadow edge to say.
template <class Factor>
Counts check_pixels(const test::TestFrame& tf, const GroundRun& run, Factor shadow_factor) {
    Counts n;
    for (int y = 0; y < tf.size.height; ++y)
        for (int x = 0; x < tf.size.width; ++x) {
            CAPTURE(x);
            CAPTURE(y);
            glm::vec3 p(0.0f);
            const Sees sees = classify(tf, x, y, p);
            const glm::vec4 got = run.at(run.after, x, y);
            if (sees == Sees::Box) {
                ++n.box;
                CHECK(got == run.at(run.before, x, y));  // in front of the ground: untouched
            } else if (sees == Sees::Nothing) {
                ++n.off;
                CHECK(got == kBackground);
            } else if (sees == Sees::Ground) {
                const float f = shadow_factor(p);
                if (f < 0.0f) continue;
                if (f == 1.0f) {
                    ++n.lit;
                    CHECK(got == kBackground);  // lit ground: alpha 0, the background bit for bit
                } else {
                    ++n.shadow;
                    // Float blending of a float target: rounding only.
                    CHECK_REL(got.r, kBackground.r * f, 1e-5);
                    CHECK_REL(got.g, kBackground.g * f, 1e-5);
                    CHECK_REL(got.b, kBackground.b * f, 1e-5);
                    CHECK(got.a == 1.0f);
                }
            }
        }
    MESSAGE("box " << n.box << ", shadowed ground " << n.shadow << ", lit ground " << n.lit
                   << ", off the ground " << n.off);
    return n;
}

}  // namespace

TEST_CASE("GroundShadow: the box's shadow darkens the background by opacity, nothing else "
          "changes") {
    test::GlErrorGuard guard;
    // 45° elevation: the shadow reaches 1.5 beyond the box's far side, farther from the light
    // than the directional map's depth range (fitted to the box) reaches.
    const Light light = light_from_angles(0.0f, 45.0f, 3.0f);
    auto tf = test::make_frame(box_scene({light}), kCam, {160, 160});
    const GroundRun run = run_ground(*tf, {});
    const Counts n = check_pixels(*tf, run, [&](glm::vec3 p) {
        const int s = box_shadow(p, light.direction, 0.1f);
        return s < 0 ? -1.0f : s == 1 ? 1.0f - kOpacity : 1.0f;
    });
    CHECK(n.box > 300);
    CHECK(n.shadow > 60);
    CHECK(n.lit > 10000);
    CHECK(n.off > 3000);
}

TEST_CASE("GroundShadow: two lights: a shadow of one takes its share of the direct light") {
    test::GlErrorGuard guard;
    // White lights (luminance = intensity): the ground's irradiance share of light i is
    // E_i sin(elevation_i) / Σ E_j sin(elevation_j).
    const Light key = light_from_angles(0.0f, 45.0f, 3.0f);
    const Light fill = light_from_angles(180.0f, 30.0f, 1.0f);
    const float e_key = 3.0f * std::sin(glm::radians(45.0f)), e_fill = 1.0f * 0.5f;
    auto tf = test::make_frame(box_scene({key, fill}), kCam, {160, 160});
    const GroundRun run = run_ground(*tf, {});
    const Counts n = check_pixels(*tf, run, [&](glm::vec3 p) {
        const int a = box_shadow(p, key.direction, 0.1f), b = box_shadow(p, fill.direction, 0.1f);
        if (a < 0 || b < 0) return -1.0f;
        const float blocked = (a == 1 ? e_key : 0.0f) + (b == 1 ? e_fill : 0.0f);
        return 1.0f - kOpacity * blocked / (e_key + e_fill);
    });
    CHECK(n.shadow > 100);
    CHECK(n.lit > 10000);
}

TEST_CASE("GroundShadow: opacity 0, or a camera below the ground, leaves the image bit-identical") {
    test::GlErrorGuard guard;
    const Light light = light_from_angles(0.0f, 45.0f, 3.0f);
    {
        auto tf = test::make_frame(box_scene({light}), kCam, {48, 48});
        const GroundRun run = run_ground(*tf, {{"opacity", 0.0f}});
        CHECK(run.after == run.before);
    }
    {
        const Camera below = test::look_camera({2.0f, -3.0f, 5.0f}, {0.0f, 0.5f, 0.0f});
        auto tf = test::make_frame(box_scene({light}), below, {48, 48});
        const GroundRun run = run_ground(*tf, {});
        CHECK(run.after == run.before);
    }
}

TEST_CASE("GroundShadow: the ground sits `offset` × the bounds' diagonal below them and fades "
          "out towards its rim") {
    test::GlErrorGuard guard;
    const Light light = light_from_angles(0.0f, 45.0f, 3.0f);
    auto tf = test::make_frame(box_scene({light}), kCam, {96, 96});
    // Lowered by 0.5 / sqrt(3) × sqrt(3) = 0.5: the shadow moves 0.5 further along -z (45°).
    const float diagonal = std::sqrt(3.0f);
    const GroundRun run = run_ground(*tf, {{"offset", 0.5f / diagonal}});
    // (0, -0.5, -1.75) sees the light through the box, (0, 0, -1.75) does not: the first test
    // finds that point lit; (0, -0.5, -2.3) is past the lowered shadow's far end.
    const glm::vec3 moved(0.0f, -0.5f, -1.75f), beyond(0.0f, -0.5f, -2.3f);
    REQUIRE(hits_box(moved, -light.direction, kBoxLo + 0.1f, kBoxHi - 0.1f));
    REQUIRE(
        !hits_box(glm::vec3(0.0f, 0.0f, -1.75f), -light.direction, kBoxLo - 0.1f, kBoxHi + 0.1f));
    REQUIRE(!hits_box(beyond, -light.direction, kBoxLo - 0.1f, kBoxHi + 0.1f));
    const auto pm = test::project(*tf, moved), pb = test::project(*tf, beyond);
    REQUIRE(pm);
    REQUIRE(pb);
    CHECK_REL(run.at(run.after, pm->x, pm->y).g, kBackground.g * (1.0f - kOpacity), 1e-5);
    CHECK(run.at(run.after, pb->x, pb->y) == kBackground);

    // fade 1: the darkening falls off with the distance from the centre (smoothstep over the
    // whole radius): at r = 1 of 4 it is 1 - smoothstep(0, 1, 0.25) = 0.84 of the full one.
    const GroundRun faded = run_ground(*tf, {{"fade", 1.0f}});
    const glm::vec3 q(0.0f, 0.0f, -1.0f);
    REQUIRE(hits_box(q, -light.direction, kBoxLo + 0.1f, kBoxHi - 0.1f));
    const auto pq = test::project(*tf, q);
    REQUIRE(pq);
    // The fade at the ground point the pixel centre sees (within half a pixel of q).
    const auto ray = test::pixel_ray(*tf, pq->x, pq->y);
    const glm::vec3 seen = ray.origin - ray.origin.y / ray.dir.y * ray.dir;
    REQUIRE(hits_box(seen, -light.direction, kBoxLo + 0.05f, kBoxHi - 0.05f));
    const float t = glm::length(glm::vec2(seen.x, seen.z)) / kHalfWidth;
    const float expect_fade = 1.0f - t * t * (3.0f - 2.0f * t);
    CHECK_REL(faded.at(faded.after, pq->x, pq->y).g,
              kBackground.g * (1.0f - kOpacity * expect_fade), 1e-4);
}

namespace {

// The first 16 points of common/shadow.glsl's SHADOW_POISSON_DISK and its per-pixel rotation
// (interleaved gradient noise), which the ground's occlusion taps use.
const glm::vec2 kDisk16[16] = {
    {-0.352334f, -0.698302f}, {0.638560f, 0.727969f},  {-0.858554f, 0.481778f},
    {0.840153f, -0.485968f},  {-0.159856f, 0.165249f}, {-0.179303f, 0.895945f},
    {-0.875966f, -0.224226f}, {0.960433f, 0.127307f},  {0.313064f, -0.899889f},
    {0.379040f, -0.110144f},  {0.279587f, 0.382416f},  {-0.034067f, -0.325222f},
    {-0.587880f, 0.109687f},  {0.273145f, 0.936901f},  {-0.466959f, 0.582241f},
    {-0.484865f, -0.289484f}};

float ign(glm::vec2 pixel) {
    const float d = glm::dot(pixel, glm::vec2(0.06711056f, 0.00583715f));
    return glm::fract(52.9829189f * glm::fract(d));
}

}  // namespace

TEST_CASE("GroundShadow ao: each tap under the box occludes 1 - h / R, taps beyond it nothing") {
    test::GlErrorGuard guard;
    Light light = light_from_angles(0.0f, 45.0f, 3.0f);
    light.casts_shadow = false;  // the occlusion alone (a light without a map loses nothing)
    auto tf = test::make_frame(box_scene({light}), kCam, {96, 96});
    const float diagonal = std::sqrt(3.0f), radius = 0.5f, strength = 0.5f, offset = 0.01f;
    const int res = 512;
    const GroundRun run = run_ground(*tf, {{"ao", strength},
                                           {"ao_radius", radius / diagonal},
                                           {"ao_resolution", res},
                                           {"offset", offset}});
    // The box's bottom is offset × diagonal above the ground: a tap under it is occluded by
    // 1 - h / R. The height map's texels are 8 / 512 wide, filtered bilinearly: a tap within two
    // texels of the box's outline may read anything between.
    const float h = offset * diagonal, texel = 2.0f * kHalfWidth / float(res);
    const float under = 1.0f - h / radius;
    int near = 0, far = 0;
    for (int y = 0; y < tf->size.height; ++y)
        for (int x = 0; x < tf->size.width; ++x) {
            glm::vec3 p(0.0f);
            if (classify(*tf, x, y, p) != Sees::Ground) continue;
            const auto r = test::pixel_ray(*tf, x, y);
            p = r.origin + (-h - r.origin.y) / r.dir.y * r.dir;
            const float angle = 6.28318530718f * ign(glm::vec2(float(x) + 0.5f, float(y) + 0.5f));
            const float c = std::cos(angle), s = std::sin(angle);
            float lo = 0.0f, hi = 0.0f;
            for (const glm::vec2& d : kDisk16) {
                const glm::vec2 o = glm::vec2(c * d.x - s * d.y, s * d.x + c * d.y) * radius;
                const glm::vec2 q(p.x + o.x, p.z + o.y);
                const float outside = std::max(std::abs(q.x), std::abs(q.y)) - 0.5f;
                if (outside < -2.0f * texel) {
                    lo += under;
                    hi += under;
                } else if (outside <= 2.0f * texel) {
                    hi += 1.0f;
                }
            }
            const float got = run.at(run.after, x, y).g / kBackground.g;
            CAPTURE(x);
            CAPTURE(y);
            CHECK(got >= 1.0f - strength * hi / 16.0f - 1e-5f);
            CHECK(got <= 1.0f - strength * lo / 16.0f + 1e-5f);
            if (hi == 0.0f) {
                ++far;
                CHECK(run.at(run.after, x, y) == kBackground);
            } else if (lo == hi) {
                ++near;
            }
        }
    MESSAGE(near << " ground pixels with exactly known occlusion, " << far << " with none");
    CHECK(near > 50);
    CHECK(far > 1000);
}

TEST_CASE("GroundShadow's height map is plan scratch, sized by its ao_resolution param") {
    std::vector<graph::Diagnostic> diags;
    auto desc =
        graph::load_pipeline(std::string(FACET_SOURCE_ROOT) + "/pipelines/viewer.json", diags);
    REQUIRE_MESSAGE(desc, graph::format_all(diags));
    REQUIRE(
        graph::apply_set(*desc, passes::builtin_registry(), "ground.ao_resolution=128").empty());
    graph::CompileOptions opt;
    opt.screen = {64, 48};
    opt.with_set("shadow_lights", 1)
        .with_set("point_shadow_lights", 0)
        .with_set("transmissive_scene", 0)
        .with_set("sheen_scene", 0);
    const auto compiled = graph::compile(*desc, passes::builtin_registry(), opt);
    REQUIRE_MESSAGE(compiled.ok(), graph::format_all(compiled.diagnostics));
    const graph::CompiledGraph& g = *compiled.graph;
    const int r = g.find_resource("ground/height_map");
    REQUIRE(r >= 0);
    const graph::CompiledResource& h = g.resources[std::size_t(r)];
    CHECK(h.scratch);
    CHECK(h.desc.width == 128);
    CHECK(h.desc.height == 128);
    CHECK(h.desc.format == graph::Format::Depth32F);
}
