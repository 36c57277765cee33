// facet — the Facet host: `facet render`, `facet view`, `facet graph`, `facet bench`.
#include <cstdio>
#include <string>

#include "core/gl/context.h"

int main(int argc, char** argv) {
    (void)argc;
    (void)argv;
    try {
        auto ctx = facet::gl::create_headless_context();
        std::printf("%s | %s | %s\n", ctx->info().platform.c_str(), ctx->info().renderer.c_str(),
                    ctx->info().version.c_str());
    } catch (const facet::gl::ContextError& e) {
        std::fprintf(stderr, "facet: %s\n", e.what());
        return 1;
    }
    return 0;
}
