#pragma once
// Sanitizer builds only: keep the GL driver's shared objects mapped until the process ends.
//
// EGL / GLX unload Mesa's driver when the last context goes, which happens before LeakSanitizer's
// exit-time check. A leak the driver made is then reported with "<unknown module>" frames that no
// suppression can name, and its report is useless for telling the driver's leaks from ours.
// Pinned (dlopen with RTLD_NODELETE), the driver keeps its name in every frame. Called before
// each context is created; a no-op in other builds.
namespace facet::gl {
void pin_driver_for_leak_checks();
}  // namespace facet::gl
