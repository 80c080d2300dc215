// seedtwin: a digital twin of a precision-seeding test bench.

#include "soil/bed/soil_bed.h"
#include "twin/cli/commands.h"
#include "twin/cli/interrupt.h"
#include "twin/config/config_error.h"
#include "twin/diagnose/measured_data.h"
#include "twin/version.h"

#include <fmt/format.h>
#include <iostream>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace {

std::string versionText() {
  return fmt::format("seedtwin {} (git {}, {} build)", seedtwin::versionString(),
                     seedtwin::gitHash(), seedtwin::buildType());
}

} // namespace

int main(int argc, char** argv) {
  using namespace seedtwin::cli;
  CLI::App app{"seedtwin: a digital twin of a precision-seeding test bench.\n"
               "Exit codes: 0 success, 2 bad input (configuration, arguments, data files), "
               "1 internal error, 130 a run stopped by Ctrl-C or SIGTERM (nothing written)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", versionText());

  bool verbose = false;
  bool quiet = false;
  CommandContext context;
  app.add_flag("-v,--verbose", verbose, "Log debug messages");
  app.add_flag("-q,--quiet", quiet, "Log warnings and errors only");
  app.add_option("--threads", context.threads, "Worker threads")->check(CLI::Range(1, 1024));
  app.add_option("--seed", context.seed, "Seed of the random generator");

  CommandAction action;
  addCheckCommand(app, action);
  addRunCommand(app, action);
  addSweepCommand(app, action);
  addConfigDocsCommand(app, action);
  addSeedsCommand(app, action);
  addDoeCommand(app, action);
  addCalibrateCommand(app, action);
  addDiagnoseCommand(app, action);
  addValidateCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }

  context.quiet = quiet;
  context.logger = spdlog::stderr_color_st("seedtwin");
  context.logger->set_pattern("%^%l%$: %v");
  context.logger->set_level(verbose ? spdlog::level::debug
                            : quiet ? spdlog::level::warn
                                    : spdlog::level::info);
  try {
    return action(context);
  } catch (const seedtwin::config::ConfigError& error) {
    for (const auto& issue : error.issues())
      std::cerr << issue.describe() << "\n";
    std::cerr << fmt::format("{} problem(s) in the configuration; nothing was run.\n",
                             error.issues().size());
    return kExitBadInput;
  } catch (const seedtwin::diagnose::MeasuredDataError& error) {
    for (const auto& issue : error.issues())
      std::cerr << issue.describe() << "\n";
    std::cerr << fmt::format("{} problem(s) in the measured data; nothing was run.\n",
                             error.issues().size());
    return kExitBadInput;
  } catch (const seedtwin::soil::SoilBedHealthError& error) {
    // The physics went wrong in a way the settings can fix; the message says how.
    std::cerr << "error: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& error) {
    // Settings the physics refuses (an unstable time step, an unsupported option), or an
    // --out that cannot be a folder.
    std::cerr << "error: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const RunInterrupted& error) {
    std::cerr << "interrupted by " << error.what() << ": the run stopped; nothing was written\n";
    return kExitInterrupted;
  } catch (const std::exception& error) {
    std::cerr << "internal error: " << error.what() << "\n";
    return kExitInternalError;
  }
}
