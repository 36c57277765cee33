#pragma once
// The `facet` command line as a library: main() forwards to run_cli(), and tests call it
// in-process. Normal output goes to `out`, errors to `err`; the return value is the exit code
// (0 success, 2 bad input, 1 runtime failure).
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/gl/context.h"

namespace facet::app {

// args excludes the program name: {"render", "--size", "64x48"}.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// Every command's options as Markdown (docs/cli.md; `facet help --markdown`).
std::string cli_markdown();

// The commands (each returns its exit code; CliError is caught by run_cli).
int cmd_render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_view(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_graph(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_info(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// `facet render` makes a headless context per run. Tests inject a shared one instead (an EGL
// display is terminated when its context goes, which would take other contexts with it).
using HeadlessContextProvider = std::function<gl::Context&()>;
void set_headless_context_provider(HeadlessContextProvider provider);

}  // namespace facet::app
