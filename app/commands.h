#pragma once
// The commands' declarations (options, synopsis, notes): the parser, `--help` and the README's
// CLI reference (`facet help --markdown`) all read these.
#include <string>

#include "app/options.h"

namespace facet::app {

const CommandSpec& render_spec();
const CommandSpec& view_spec();
const CommandSpec& graph_spec();
const CommandSpec& compare_spec();
const CommandSpec& info_spec();

// The CLI reference as Markdown, for the README.
std::string cli_markdown();

}  // namespace facet::app
