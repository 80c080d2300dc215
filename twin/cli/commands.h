#pragma once
// Each subcommand registers itself on the CLI11 app. A command's callback stores its work
// in `run`, which main() calls after parsing, so errors are handled in one place.

#include "twin/cli/command_context.h"

#include <CLI/CLI.hpp>
#include <functional>

namespace seedtwin::cli {

using CommandAction = std::function<int(CommandContext&)>;

void addCheckCommand(CLI::App& app, CommandAction& action);
void addRunCommand(CLI::App& app, CommandAction& action);
void addSweepCommand(CLI::App& app, CommandAction& action);
void addConfigDocsCommand(CLI::App& app, CommandAction& action);
void addSeedsCommand(CLI::App& app, CommandAction& action);
void addDoeCommand(CLI::App& app, CommandAction& action);
void addCalibrateCommand(CLI::App& app, CommandAction& action);
void addDiagnoseCommand(CLI::App& app, CommandAction& action);
void addValidateCommand(CLI::App& app, CommandAction& action);

} // namespace seedtwin::cli
