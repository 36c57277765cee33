// The host recompiles when the light count changes (Host::lights_changed), and the recompiled
// plan's light buffers hold every record of the new scene: adding lights never leaves a
// receiver writing past the buffer it was given.
#include <algorithm>

#include <doctest/doctest.h>

#include "app/host.h"
#include "passes/light_block.h"
#include "tests/app/app_test_support.h"

using namespace facet;

TEST_CASE("adding lights recompiles: the light buffer grows with the scene's light records") {
    test::GlErrorGuard guard;
    app::HostConfig c;
    c.pipeline.path = (test::source_root() / "pipelines" / "forward.json").string();
    c.screen = {32, 24};
    app::Host host(c);
    host.start_gpu();
    auto lights_bytes = [&] {
        const int r = host.plan().find_resource("forward/lights");
        REQUIRE(r >= 0);
        return host.plan().resources[std::size_t(r)].desc.bytes();
    };
    auto records = [&] {
        return std::max<std::uint64_t>(passes::light_records(&host.scene()).size(),
                                       passes::kMinLightRecords);
    };
    CHECK(lights_bytes() == records() * 176);
    host.render_frame();
    // Twelve more lights (unshadowed: no new shadow passes), past the smallest buffer.
    for (int i = 0; i < 12; ++i) {
        Light l = light_from_angles(float(i) * 30.0f, 30.0f, 0.5f);
        l.casts_shadow = false;
        host.scene().lights.push_back(l);
    }
    CHECK(host.lights_changed());
    CHECK(records() >= 12);
    CHECK(lights_bytes() == records() * 176);
    host.render_frame();
}
