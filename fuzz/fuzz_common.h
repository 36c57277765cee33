#pragma once
// Shared by the fuzz targets: quiet logging (output slows libFuzzer down and floods the log).
// FACET_FUZZ_VERBOSE=1 keeps Facet's warnings, to see what an input does.
#include <cstdlib>

#include "core/log.h"

namespace facet::fuzz {

inline void quiet_logs() {
    if (!std::getenv("FACET_FUZZ_VERBOSE")) log::set_level(log::Level::Quiet);
}

}  // namespace facet::fuzz
