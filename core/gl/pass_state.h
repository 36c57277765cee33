#pragma once
// The one GL state contract between render passes.
//
//   Before a pass runs, the executor establishes the *pass state* below. A pass may change any
//   of it while it runs, and must restore it before it returns (restore_pass_state() does), so
//   that between passes — and for whatever draws after the frame (the viewer's panel) — the GL
//   state is always this documented one. What a pass binds for its own draws (its program and
//   vertex array, textures on its units, uniforms, its framebuffer, the viewport) is not part of
//   the contract: the executor binds those afresh before every pass (program 0, an empty vertex
//   array, the pass's framebuffer and inputs).
//
//   The pass state: no depth test, depth writes on, depth func LESS; no blending, blend func
//   (ONE, ZERO), equation ADD; no face culling, cull BACK, front face CCW; polygon mode FILL, no
//   polygon offset (0, 0); no scissor, stencil, depth clamp, rasterizer discard or alpha to
//   coverage; all colour channels written.
//
// A violation is checked, not assumed: with the check on (debug builds, FACET_CHECK_GL_STATE=1,
// and every GL test fixture), the executor compares the state after each pass with the contract
// and reports each difference as a GL error naming the pass, so a test fails on it.
#include <string>
#include <vector>

namespace facet::gl {

// The executor, before each pass: the pass state, program 0 and `vao` (an empty vertex array;
// 0 draws nothing in a core profile).
void establish_pass_state(unsigned vao);
// What a pass calls before it returns (and may call in between): the pass state. Leaves the
// program and vertex array bound as they are.
void restore_pass_state();

// The differences between the current state and the pass state, one line each
// ("GL_BLEND is enabled, the contract says disabled"); empty when the contract holds.
std::vector<std::string> pass_state_differences();

// Whether the executor checks the contract after each pass: FACET_CHECK_GL_STATE=1 / 0 when
// set, else on in debug builds (no NDEBUG); set_pass_state_check() overrides both (tests).
bool pass_state_check_enabled();
void set_pass_state_check(bool on);

}  // namespace facet::gl
