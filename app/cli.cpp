#include "app/cli.h"

#include <algorithm>
#include <exception>
#include <sstream>

#include "app/commands.h"
#include "app/errors.h"
#include "app/options.h"
#include "bench/lib/bench.h"

namespace facet::app {

namespace {

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const std::vector<std::string>&, std::ostream&, std::ostream&);
};

constexpr Command kCommands[] = {
    {"render", "render one view headless (EGL) to a PNG; dumps and timing", cmd_render},
    {"view", "interactive window: orbit/fly camera, live panel, hot reload", cmd_view},
    {"graph", "compile a pipeline and print the plan; Graphviz dot, plan.json", cmd_graph},
    {"info", "what a model file uses and what Facet does with each (no GPU needed)", cmd_info},
    {"compare", "compare two PNGs (e.g. a windowed screenshot with a headless render)",
     cmd_compare},
    {"bench", "speed against accuracy: shadow settings x MSAA against an exact reference",
     cmd_bench},
};

void print_main_help(std::ostream& out) {
    out << "usage: facet COMMAND [OPTIONS]\n\n"
           "Facet renders physically based scenes through a render graph described in JSON\n"
           "(pipelines/*.json).\n\ncommands:\n";
    for (const auto& c : kCommands) {
        std::string n = c.name;
        out << "  " << n << std::string(10 - n.size(), ' ') << c.summary << "\n";
    }
    out << "\nRun 'facet COMMAND --help' for a command's options.\n"
           "Exit codes: 0 success, 2 bad input, 1 runtime failure.\n"
           "Environment: FACET_ROOT (where pipelines/ and shaders/ are; default: the source "
           "tree),\n"
           "FACET_LOG=debug|info|warn|error|quiet, FACET_EGL_PLATFORM=device (headless on a GPU),\n"
           "FACET_MAX_ANISOTROPY=1..16 (texture filtering; default 16, the driver's maximum).\n";
}

}  // namespace

std::string cli_markdown() {
    std::ostringstream md;
    md << "Every command prints `--help`; errors go to stderr; exit codes: 0 success, 2 bad input\n"
          "(unknown flag, bad value, unreadable scene or pipeline, pipeline errors: every\n"
          "diagnostic is printed), 1 runtime failure (no OpenGL 4.5 context, a shader that does "
          "not\n"
          "build). `FACET_ROOT` says where `pipelines/` and `shaders/` are (default: the source\n"
          "tree the binary was built from); `FACET_LOG=debug|info|warn|error|quiet`;\n"
          "`FACET_EGL_PLATFORM=device` renders headless on a GPU through EGL devices.\n";
    for (const CommandSpec* spec :
         {&render_spec(), &view_spec(), &graph_spec(), &info_spec(), &compare_spec()}) {
        md << "\n### `facet " << spec->name << "`\n\n";
        std::string summary = spec->summary;
        std::replace(summary.begin(), summary.end(), '\n', ' ');
        md << summary << "\n\n```\n";
        for (const auto& line : spec->synopsis)
            md << (line.starts_with(' ') ? "" : "facet ") << line << "\n";
        md << "```\n\n| option | meaning |\n|---|---|\n";
        for (const auto& o : spec->options) {
            std::string help = o.help;
            for (std::size_t p = 0; (p = help.find('|', p)) != std::string::npos; p += 2)
                help.replace(p, 1, "\\|");
            std::string label = o.metavar.empty() ? o.name : o.name + " " + o.metavar;
            for (std::size_t p = 0; (p = label.find('|', p)) != std::string::npos; p += 2)
                label.replace(p, 1, "\\|");
            md << "| `" << label << "` | " << help << (o.repeatable ? " (repeatable)" : "")
               << " |\n";
        }
        if (!spec->notes.empty()) md << "\n" << spec->notes;
    }
    return md.str();
}

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        print_main_help(err);
        return kExitBadInput;
    }
    const std::string& first = args.front();
    if (first == "--help" || first == "-h" || first == "help") {
        if (first == "help" && args.size() > 1 && args[1] == "--markdown") {
            out << cli_markdown();
            return kExitOk;
        }
        if (first == "help" && args.size() > 1)  // "facet help render" = "facet render --help"
            return run_cli({args[1], "--help"}, out, err);
        print_main_help(out);
        return kExitOk;
    }
    if (first == "--version") {
        out << "facet " << FACET_VERSION << "\n";
        return kExitOk;
    }
    const Command* command = nullptr;
    for (const auto& c : kCommands)
        if (first == c.name) command = &c;
    if (!command) {
        std::vector<std::string> names;
        for (const auto& c : kCommands)
            names.push_back(c.name);
        err << "facet: unknown command '" << first << "'";
        if (auto c = closest(first, names); !c.empty()) err << " (did you mean '" << c << "'?)";
        err << "; see 'facet --help'\n";
        return kExitBadInput;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    try {
        return command->run(rest, out, err);
    } catch (const CliError& e) {
        err << "facet " << command->name << ": " << e.what() << "\n";
        for (const auto& line : e.details)
            err << line << "\n";
        return e.exit_code;
    } catch (const std::exception& e) {
        err << "facet " << command->name << ": internal error: " << e.what() << "\n";
        return kExitRuntime;
    }
}

}  // namespace facet::app
