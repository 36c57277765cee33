#pragma once
// Tolerance checks that mean what they say, instead of doctest::Approx. Approx(x).epsilon(e)
// passes when |a − x| < e · (1 + max(|a|, |x|)): for values below 1 that is an absolute
// tolerance of about e (±97 % of a value of 0.02 at e = 0.02), above 1 a relative one.
//
//   CHECK_ABS(actual, expected, tol)  passes when |actual − expected| <= tol.
//                                     Use it where the quantity has a natural absolute scale
//                                     (an 8-bit quantum 1/255, a value near 0, an angle).
//   CHECK_REL(actual, expected, tol)  passes when |actual − expected| <= tol · |expected|.
//                                     Use it where the error scales with the value (float
//                                     rounding: a few 1e-7; a measured ratio: "within 2 %").
//                                     With expected == 0 only an exact 0 passes.
//   REQUIRE_ABS / REQUIRE_REL         the same, stopping the test case on failure.
//
// A NaN on either side fails. All arguments are converted to double before comparing, so
// float results are compared against the exact literal. On failure doctest reports the file
// and line, both values, the difference and the tolerance. within_abs / within_rel are the
// plain predicates for use inside larger conditions.
#include <cmath>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

namespace facet::test {

inline bool within_abs(double actual, double expected, double tol) {
    return std::abs(actual - expected) <= tol;  // false for NaN
}
inline bool within_rel(double actual, double expected, double tol) {
    return std::abs(actual - expected) <= tol * std::abs(expected);
}

inline std::string tolerance_message(const char* expr, double actual, double expected, double tol,
                                     bool relative) {
    std::ostringstream s;
    s.precision(9);
    s << expr << " = " << actual << ", expected " << expected << ", |diff| "
      << std::abs(actual - expected) << ", allowed ";
    if (relative)
        s << tol * std::abs(expected) << " (" << tol << " relative)";
    else
        s << tol << " (absolute)";
    return s.str();
}

}  // namespace facet::test

// The failure line reads "CHECK( facet_diff <= facet_allowed )" with both numbers, then the
// message with the expression, its value, the expected value and the tolerance.
#define FACET_TOLERANCE_CHECK_(MACRO, actual, expected, tol, relative)                             \
    do {                                                                                           \
        const double facet_actual = double(actual);                                                \
        const double facet_expected = double(expected);                                            \
        const double facet_tol = double(tol);                                                      \
        const double facet_diff = std::abs(facet_actual - facet_expected);                         \
        const double facet_allowed =                                                               \
            (relative) ? facet_tol * std::abs(facet_expected) : facet_tol;                         \
        MACRO(facet_diff <= facet_allowed,                                                         \
              ::facet::test::tolerance_message(#actual, facet_actual, facet_expected, facet_tol,   \
                                               relative));                                         \
    } while (false)

#define CHECK_ABS(actual, expected, tol)                                                           \
    FACET_TOLERANCE_CHECK_(CHECK_MESSAGE, actual, expected, tol, false)
#define CHECK_REL(actual, expected, tol)                                                           \
    FACET_TOLERANCE_CHECK_(CHECK_MESSAGE, actual, expected, tol, true)
#define REQUIRE_ABS(actual, expected, tol)                                                         \
    FACET_TOLERANCE_CHECK_(REQUIRE_MESSAGE, actual, expected, tol, false)
#define REQUIRE_REL(actual, expected, tol)                                                         \
    FACET_TOLERANCE_CHECK_(REQUIRE_MESSAGE, actual, expected, tol, true)
