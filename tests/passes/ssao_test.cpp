// Screen-space AO (DepthNormal → SSAO → AOBlur) against known answers: a flat plane is open
// (AO 1 within a stated bound), the ground beside a box darkens monotonically towards the
// crease, the blur keeps a depth edge, and on the default scene at 128 px the SSAO image is
// compared with the ray-traced ReferenceAO (mean error stated). PBRForward's `ao` input darkens
// only the ambient term.
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene/default_scene.h"
#include "tests/passes/test_scene.h"
#include "tests/support/gl_fixture.h"
#include "tests/support/tolerance.h"

using namespace facet;

namespace {

// DepthNormal → SSAO → AOBlur on a frame, with the outputs kept.
struct AoChain {
    test::PassHarness prepass{"DepthNormal"}, ssao{"SSAO"}, blur{"AOBlur"};
    const graph::TextureView *normal = nullptr, *depth = nullptr, *raw = nullptr,
                             *blurred = nullptr;

    AoChain(test::TestFrame& f,
            const std::vector<std::pair<std::string, graph::ParamValue>>& params = {}) {
        const int w = f.size.width, h = f.size.height;
        normal = &prepass.output("normal", {graph::Format::RGBA16F, w, h, 1, 1});
        depth = &prepass.output("depth", {graph::Format::Depth32F, w, h, 1, 1});
        ssao.input("depth", *depth);
        ssao.input("normal", *normal);
        raw = &ssao.output("ao", {graph::Format::R8, w, h, 1, 1});
        blur.input("ao", *raw);
        blur.input("depth", *depth);
        blurred = &blur.output("dst", {graph::Format::R8, w, h, 1, 1});
        for (const auto& [k, v] : params)
            ssao.set(k, v);
    }
    void run(graph::FrameData& frame) {
        prepass.run(frame);
        ssao.run(frame);
        blur.run(frame);
    }
};

std::vector<float> red(const graph::TextureView& v) {
    const auto rgba = test::read_rgba(v);
    std::vector<float> r(rgba.size() / 4);
    for (std::size_t i = 0; i < r.size(); ++i)
        r[i] = rgba[i * 4];
    return r;
}

Scene plane_only() {
    Scene s;
    test::add_object(s, make_ground_plane(40.0f, 40.0f, 1.0f),
                     test::flat_material(glm::vec3(0.5f), 0.0f, 0.5f), glm::mat4(1.0f));
    return s;
}

}  // namespace

TEST_CASE("SSAO: a flat plane is open (AO 1), seen at any angle") {
    test::GlErrorGuard guard;
    // (pitch, slices, bound on 1 − AO). At grazing view the angle between N and V nears 90°,
    // the per-slice term varies strongly with the slice's angle, and 4 slices integrate it
    // to within ~3 % (computed from the slice formula: 0.972..1.021 at 83°); 16 slices to 2 codes.
    struct View {
        float pitch_deg;
        int directions;
        double bound;
    };
    for (const View v : {View{80.0f, 4, 2.0 / 255.0}, View{45.0f, 4, 2.0 / 255.0},
                         View{20.0f, 4, 0.04}, View{20.0f, 16, 2.0 / 255.0}}) {
        const float pitch_deg = v.pitch_deg;
        CAPTURE(pitch_deg);
        CAPTURE(v.directions);
        const float pitch = glm::radians(pitch_deg);
        const glm::vec3 eye(0.0f, 6.0f * std::sin(pitch), 6.0f * std::cos(pitch));
        auto f = test::make_frame(plane_only(), test::look_camera(eye, glm::vec3(0.0f)), {96, 72});
        AoChain chain(*f, {{"radius", 0.05f}, {"directions", v.directions}});
        chain.run(f->frame);
        const auto n = test::read_rgba(*chain.normal);
        const auto raw = red(*chain.raw), blurred = red(*chain.blurred);
        double worst_raw = 1.0, worst = 1.0;
        int surface = 0;
        const int w = f->size.width, h = f->size.height;
        auto background = [&](int x, int y) {
            x = std::clamp(x, 0, w - 1);
            y = std::clamp(y, 0, h - 1);
            return n[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4 + 3] < 0.5f;
        };
        for (std::size_t i = 0; i < raw.size(); ++i) {
            const int x = int(i) % w, y = int(i) / w;
            if (background(x, y)) continue;
            // Beside the background (the plane's far edge) depth samples fall back to texel
            // centres off the slice's line: excluded here, stated in shaders/ssao/gtao.frag.
            bool edge = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    edge = edge || background(x + dx, y + dy);
            if (edge) continue;
            ++surface;
            worst_raw = std::min(worst_raw, double(raw[i]));
            worst = std::min(worst, double(blurred[i]));
        }
        REQUIRE(surface > 1000);
        MESSAGE("pitch " << pitch_deg << "°, " << v.directions << " slices: lowest raw AO "
                         << worst_raw << ", blurred " << worst);
        // Depth is interpolated exactly on the plane (shaders/ssao/gtao.frag), so what is
        // left is the slice quadrature.
        CHECK(worst_raw >= 1.0 - v.bound);
        CHECK(worst >= 1.0 - v.bound);
    }
}

TEST_CASE("SSAO: the ground beside a box darkens monotonically towards the crease") {
    test::GlErrorGuard guard;
    Scene scene = test::plane_and_box_scene({}, true);
    // Looking at the box's +Z face from the front and above: the ground in front of it runs
    // from open (far) to the crease at z = 0.5.
    auto f = test::make_frame(std::move(scene),
                              test::look_camera({0.0f, 3.0f, 5.0f}, {0.0f, 0.3f, 0.5f}), {128, 96});
    // The scene's bounding radius is ~7 (10 × 10 plane): 0.1 of it ≈ 0.7 world units.
    AoChain chain(*f, {{"radius", 0.1f}, {"directions", 8}, {"steps", 12}});
    chain.run(f->frame);
    const auto ao = red(*chain.blurred);
    const float radius = 0.1f * f->scene.bounds.radius();
    std::vector<float> profile;
    for (float d = 1.5f * radius; d >= 0.02f; d -= 0.04f) {
        const auto px = test::project(*f, {0.0f, 0.0f, 0.5f + d});
        REQUIRE(px);
        profile.push_back(ao[std::size_t(px->y) * std::size_t(f->size.width) + std::size_t(px->x)]);
    }
    std::string text;
    for (float v : profile)
        text += std::to_string(v).substr(0, 5) + " ";
    MESSAGE("AO from 1.5 radii out to the crease: " << text);
    // Non-increasing towards the edge, up to one 8-bit code of noise per step.
    for (std::size_t i = 1; i < profile.size(); ++i) {
        CAPTURE(i);
        CHECK(profile[i] <= profile[i - 1] + 1.5f / 255.0f);
    }
    CHECK(profile.front() >= 1.0f - 2.0f / 255.0f);  // beyond the radius: open
    // At the crease a quarter-space is closed: the cosine-weighted visibility of a horizon at
    // 90° on one side is 1/2 in the slice across the wall; AO well below 0.8 there.
    CHECK(profile.back() < 0.8f);
    CHECK(profile.back() < profile.front() - 0.2f);
}

TEST_CASE("AOBlur: a depth edge stays sharp; a continuous surface is averaged") {
    test::GlErrorGuard guard;
    const int w = 32, h = 16;
    // Left half near (NDC depth of 2 units), right half far (of 10 units); AO 0.2 | 1.0, and a
    // checker of ±0.1 on the left that the blur should average out.
    const Camera cam = test::look_camera({0, 0, 0}, {0, 0, -1}, 0.1f, 50.0f);
    graph::FrameData frame;
    frame.projection = cam.projection(float(w) / float(h));
    auto ndc_depth = [&](float dist) {
        const glm::vec4 c = frame.projection * glm::vec4(0, 0, -dist, 1);
        return (c.z / c.w) * 0.5f + 0.5f;
    };
    std::vector<float> depth, ao;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool left = x < w / 2;
            depth.push_back(ndc_depth(left ? 2.0f : 10.0f));
            ao.push_back(left ? 0.2f + (((x + y) & 1) ? 0.1f : -0.1f) : 1.0f);
        }
    auto dtex = test::make_texture({graph::Format::Depth32F, w, h, 1, 1}, "test/depth");
    glTextureSubImage2D(dtex.texture.id(), 0, 0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT,
                        depth.data());
    auto atex = test::make_texture({graph::Format::R32F, w, h, 1, 1}, "test/ao");
    glTextureSubImage2D(atex.texture.id(), 0, 0, 0, w, h, GL_RED, GL_FLOAT, ao.data());
    test::PassHarness blur("AOBlur");
    blur.input("ao", atex.view);
    blur.input("depth", dtex.view);
    const auto& out = blur.output("dst", {graph::Format::R32F, w, h, 1, 1});
    blur.run(frame);
    const auto px = red(out);
    for (int y = 2; y < h - 2; ++y)
        for (int x = 0; x < w; ++x) {
            CAPTURE(x);
            CAPTURE(y);
            const float v = px[std::size_t(y) * w + std::size_t(x)];
            // The far side next to the edge: the near pixels' weight is e^-(50 × 4) ≈ 0.
            if (x >= w / 2) CHECK_ABS(v, 1.0, 1e-6);
            // The near side: far pixels' weight e^-(50 × 0.8); the checker averages to 0.2
            // within 0.1 / 15 (at least 3 × 5 near taps, at most one more of one sign), away
            // from the clamped image border.
            else if (x >= 2)
                CHECK_ABS(v, 0.2, 0.1 / 15.0 * 1.01 + 1e-6);
        }
}

TEST_CASE("SSAO against ray-traced AO (ReferenceAO) on the default scene at 128 px") {
    test::GlErrorGuard guard;
    Scene scene = make_default_scene();
    const Camera cam = scene.cameras[0];
    auto f = test::make_frame(std::move(scene), cam, {128, 96});
    const int w = f->size.width, h = f->size.height;
    test::PassHarness ref("ReferenceAO");
    const auto& ref_ao = ref.output("ao", {graph::Format::R8, w, h, 1, 1});
    ref.set("samples", 512);
    ref.run(f->frame);
    const auto exact = red(ref_ao);
    struct Quality {
        const char* name;
        int directions, steps;
        double bound;  // mean |SSAO − reference| over surface pixels that must hold
    };
    // Bounds: the measured error (llvmpipe: 0.032, 0.022, 0.021; printed) with ~40 % headroom.
    // Most of it is at contacts and silhouettes, where the depth buffer hides what the rays see.
    const Quality qualities[] = {
        {"low 2x4", 2, 4, 0.045}, {"medium 4x6", 4, 6, 0.031}, {"high 8x12", 8, 12, 0.03}};
    for (const auto& q : qualities) {
        AoChain chain(*f, {{"directions", q.directions}, {"steps", q.steps}, {"falloff", 0.0f}});
        chain.run(f->frame);
        const auto n = test::read_rgba(*chain.normal);
        const auto ao = red(*chain.blurred);
        double sum = 0.0, worst = 0.0;
        int count = 0;
        for (std::size_t i = 0; i < ao.size(); ++i) {
            if (n[i * 4 + 3] < 0.5f) continue;
            const double e = std::abs(double(ao[i]) - double(exact[i]));
            sum += e;
            worst = std::max(worst, e);
            ++count;
        }
        REQUIRE(count > 0);
        const double mean = sum / count;
        MESSAGE(std::string(q.name) << ": mean |SSAO - ray traced| " << mean << ", worst " << worst
                                    << " over " << count << " pixels");
        CHECK(mean <= q.bound);
    }
}

static void check_ao_darkens_ambient_only(bool layered) {
    // Ambient only (no lights) vs one light with ambient 0: AO 0.25 everywhere scales the first
    // by 0.25 and leaves the second as it is. Layered (clearcoat) materials bind their layer maps
    // to units of their own: the AO's unit must not be one of them.
    const int w = 48, h = 36;
    std::vector<float> quarter(std::size_t(w) * h * 4, 0.25f);
    auto ao = test::make_float_texture(w, h, quarter, graph::Format::RGBA8);
    std::vector<float> depth;
    auto render = [&](bool lit, bool with_ao) {
        DirectionalLight l;
        l.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.2f));
        l.casts_shadow = false;
        std::vector<DirectionalLight> lights;
        if (lit) lights.push_back(l);
        Scene scene = test::plane_and_box_scene(lights, true);
        if (layered) {
            // A white KHR_materials_specular map (strength × 1: the same shading) on unit 20,
            // where the AO once was bound too: the layered draws read AO 1 then.
            TextureData white;
            white.source = "<test white>";
            white.image.width = white.image.height = 2;
            white.image.channels = 4;
            white.image.u8.assign(16, 255);
            scene.textures.push_back(std::move(white));
            for (Material& m : scene.materials) {
                m.clearcoat_factor = 1.0f;
                m.specular_texture.texture = int(scene.textures.size()) - 1;
            }
        }
        auto f = test::make_frame(
            std::move(scene), test::look_camera({2.0f, 3.0f, 4.0f}, {0.0f, 0.3f, 0.0f}), {w, h});
        test::PassHarness fwd("PBRForward");
        fwd.set("ambient", lit ? 0.0f : 0.5f);
        if (with_ao) fwd.input("ao", ao.view);
        const auto& c = fwd.output("color", {graph::Format::RGBA32F, w, h, 1, 1});
        const auto& d = fwd.output("depth", {graph::Format::Depth32F, w, h, 1, 1});
        fwd.run(f->frame);
        depth = test::read_depth(d);
        return test::read_rgba(c);
    };
    const auto amb = render(false, false), amb_ao = render(false, true);
    const auto lit = render(true, false), lit_ao = render(true, true);
    // 0.25 in RGBA8 is code 64 (0.25098).
    const double code = std::round(0.25 * 255.0) / 255.0;
    int checked = 0;
    for (std::size_t i = 0; i < amb.size(); i += 4) {
        if (depth[i / 4] >= 1.0f) continue;  // the background (clear colour, not shaded)
        ++checked;
        for (int c = 0; c < 3; ++c) {
            CHECK_REL(amb_ao[i + std::size_t(c)], amb[i + std::size_t(c)] * code, 1e-5);
            CHECK(lit_ao[i + std::size_t(c)] == lit[i + std::size_t(c)]);
        }
    }
    CHECK(checked > 100);
}

TEST_CASE("PBRForward: the ao input darkens the ambient term only") {
    test::GlErrorGuard guard;
    check_ao_darkens_ambient_only(false);
}

TEST_CASE("PBRForward: the ao input reaches layered (clearcoat) draws too") {
    test::GlErrorGuard guard;
    check_ao_darkens_ambient_only(true);
}

TEST_CASE("ReferenceAO: a plane is open, the foot of a wall is half closed") {
    // The reference itself against closed forms: rays from a plane never hit it (AO exactly 1);
    // at the foot of a wall the wall closes the half of the hemisphere on its side, and the
    // cosine-weighted visibility of the other half is 1/2.
    test::GlErrorGuard guard;
    {
        auto f = test::make_frame(plane_only(),
                                  test::look_camera({0.0f, 4.0f, 4.0f}, glm::vec3(0.0f)), {64, 48});
        test::PassHarness ref("ReferenceAO");
        const auto& ao = ref.output("ao", {graph::Format::R8, 64, 48, 1, 1});
        ref.set("samples", 64);
        ref.run(f->frame);
        for (float v : red(ao))
            CHECK(v == 1.0f);
    }
    {
        // The box's +Z face (1 × 1) seen from the front; the ray length (0.1 of the scene's
        // bounding radius, ~0.7) is shorter than the face, so the wall is as good as infinite
        // for a point at the middle of its foot.
        auto f =
            test::make_frame(test::plane_and_box_scene({}, true),
                             test::look_camera({0.0f, 3.0f, 5.0f}, {0.0f, 0.3f, 0.5f}), {128, 96});
        test::PassHarness ref("ReferenceAO");
        const auto& ao = ref.output("ao", {graph::Format::R8, 128, 96, 1, 1});
        ref.set("samples", 1024);
        ref.run(f->frame);
        const auto v = red(ao);
        const auto at_foot = test::project(*f, {0.0f, 0.0f, 0.52f});
        const auto far_out = test::project(*f, {0.0f, 0.0f, 2.5f});
        REQUIRE(at_foot);
        REQUIRE(far_out);
        auto value = [&](glm::ivec2 p) { return v[std::size_t(p.y) * 128 + std::size_t(p.x)]; };
        // 1/2, less the sliver of the wall's half the 0.02 gap and the face's ends let through
        // (the face's ends subtend ±87° at 0.02 from a 1-wide face), within 0.04 (1024 rays:
        // a standard error of 0.016).
        CHECK_ABS(value(*at_foot), 0.5, 0.04);
        CHECK(value(*far_out) == 1.0f);  // 2 units from the box: beyond the ray length
    }
    {
        // Cosine weighting: a floor point at distance d from a wall much larger than the ray
        // length L. A cosine-distributed direction is a uniform point of the unit disk lifted
        // (Malley); it reaches the wall within L when the disk point's coordinate towards the
        // wall exceeds a = d / L. Open share: 1 − (acos a − a √(1 − a²)) / π (0.8045 at a = 1/2;
        // a uniform hemisphere would give 0.7500).
        Scene scene;
        test::add_object(scene, make_ground_plane(10.0f, 10.0f, 1.0f),
                         test::flat_material(glm::vec3(0.5f), 0.0f, 0.5f), glm::mat4(1.0f));
        test::add_object(scene, test::make_box(glm::vec3(3.0f, 2.0f, 0.5f)),
                         test::flat_material(glm::vec3(0.5f), 0.0f, 0.5f),
                         glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 0.0f)));
        scene.update_bounds();
        const float L = 0.1f * scene.bounds.radius();
        auto f = test::make_frame(
            std::move(scene), test::look_camera({0.0f, 2.0f, 4.0f}, {0.0f, 0.0f, 0.5f}), {128, 96});
        test::PassHarness ref("ReferenceAO");
        const auto& ao = ref.output("ao", {graph::Format::R8, 128, 96, 1, 1});
        ref.set("samples", 1024);
        ref.run(f->frame);
        const auto v = red(ao);
        const auto px = test::project(*f, {0.0f, 0.0f, 0.5f + 0.5f * L});
        REQUIRE(px);
        // The floor point that pixel centre sees, and its own distance to the wall.
        const test::Ray r = test::pixel_ray(*f, px->x, px->y);
        const glm::vec3 p = r.origin + r.dir * (-r.origin.y / r.dir.y);
        const double a = (double(p.z) - 0.5) / double(L);
        REQUIRE(a > 0.3);
        REQUIRE(a < 0.7);
        const double expect = 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / 3.14159265358979;
        CAPTURE(a);
        // 1024 stratified rays and the R8 code: 0.02.
        CHECK_ABS(v[std::size_t(px->y) * 128 + std::size_t(px->x)], expect, 0.02);
    }
}
