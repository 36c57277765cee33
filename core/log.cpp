#include "core/log.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace facet::log {
namespace {
Level initial_level() {
    const char* env = std::getenv("FACET_LOG");
    if (!env) return Level::Info;
    if (!std::strcmp(env, "debug")) return Level::Debug;
    if (!std::strcmp(env, "warn")) return Level::Warn;
    if (!std::strcmp(env, "error")) return Level::Error;
    if (!std::strcmp(env, "quiet")) return Level::Quiet;
    return Level::Info;
}
std::atomic<Level> g_level{initial_level()};
}  // namespace

Level level() {
    return g_level.load();
}
void set_level(Level l) {
    g_level = l;
}

void write(Level l, const std::string& message) {
    static const char* const prefix[] = {"debug: ", "", "warning: ", "error: ", ""};
    std::fprintf(stderr, "%s%s\n", prefix[int(l)], message.c_str());
}

}  // namespace facet::log
