// A float param at a declared bound that float cannot hold exactly (0.99 is 0.9900000095 as a
// float) is in range, from a file and from the panel (a float value): the slider at its end once
// compiled to E015. One float step beyond is still out.
#include <cmath>

#include <doctest/doctest.h>

#include "graph/param_value.h"

using namespace facet::graph;

TEST_CASE("a float param exactly at a bound that float rounds up or down is in range") {
    ParamDecl d;
    d.name = "feedback";
    d.type = ParamType::Float;
    d.default_value = 0.95f;
    d.min = 0.01;  // 0.01f < 0.01: rounds down
    d.max = 0.99;  // 0.99f > 0.99: rounds up
    REQUIRE(double(0.99f) > 0.99);
    REQUIRE(double(0.01f) < 0.01);
    CHECK(check_param_value(d, 0.99f).issue == ParamCheck::Issue::None);
    CHECK(check_param_value(d, 0.01f).issue == ParamCheck::Issue::None);
    CHECK(check_param_json(d, nlohmann::json(0.99)).issue == ParamCheck::Issue::None);
    // The panel's edit path: the float written back as JSON (its shortest text) and read again.
    CHECK(check_param_json(d, param_to_json(0.99f)).issue == ParamCheck::Issue::None);
    CHECK(check_param_value(d, std::nextafter(0.99f, 1.0f)).issue == ParamCheck::Issue::Range);
    CHECK(check_param_value(d, std::nextafter(0.01f, 0.0f)).issue == ParamCheck::Issue::Range);

    d.type = ParamType::Color;
    d.default_value = glm::vec3(0.5f);
    CHECK(check_param_value(d, glm::vec3(0.99f, 0.01f, 0.5f)).issue == ParamCheck::Issue::None);
}
