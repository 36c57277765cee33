// facet — the Facet host. The commands live in facet_app (app/cli.h) so tests run them
// in-process; this file only forwards argv.
#include <iostream>
#include <string>
#include <vector>

#include "app/cli.h"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    const int code = facet::app::run_cli(args, std::cout, std::cerr);
    std::cout.flush();
    return code;
}
