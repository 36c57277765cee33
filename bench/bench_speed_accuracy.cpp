// The benchmark as its own executable: the same as `facet bench` (bench/lib/cmd_bench.cpp), for
// builds or scripts that want it without the host's other commands.
#include <iostream>
#include <string>
#include <vector>

#include "app/errors.h"
#include "bench/lib/bench.h"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return facet::app::cmd_bench(args, std::cout, std::cerr);
    } catch (const facet::app::CliError& e) {
        std::cerr << "bench_speed_accuracy: " << e.what() << "\n";
        for (const auto& d : e.details)
            std::cerr << d << "\n";
        return e.exit_code;
    }
}
