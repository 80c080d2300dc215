#include "twin/cli/run_support.h"

#include "twin/cli/interrupt.h"
#include "twin/soil_patch_cache.h"

#include <iostream>
#include <unistd.h>

namespace seedtwin::cli {

PatchProvider cachedPatches(const RunOptions& options, CommandContext& context) {
  const std::filesystem::path cache =
      options.cache.empty() ? defaultCacheFolder() : std::filesystem::path(options.cache);
  return cachedSoilPatches(cache, context.threads, context.logger);
}

TwinProgress twinProgress(const CommandContext& context, std::uint64_t seed) {
  TwinProgress progress;
  progress.options.threads = context.threads;
  progress.options.seed = seed;
  progress.reporter = std::make_shared<std::optional<ProgressReporter>>();
  // Called with -q too: a report is where an interrupted run stops (twin/cli/interrupt.h).
  progress.options.progress = [reporter = progress.reporter, quiet = context.quiet](
                                  double time, double end, long long steps, std::size_t active) {
    throwIfInterrupted();
    if (quiet)
      return;
    if (!*reporter)
      reporter->emplace(std::cerr, isatty(STDERR_FILENO) != 0, steadySeconds);
    (*reporter)->update({.simulated_time = time,
                         .end_time = end,
                         .steps = steps,
                         .active_particles = static_cast<std::int64_t>(active)});
  };
  return progress;
}

void TwinProgress::finish(const StripRunStatistics& statistics) const {
  if (*reporter)
    (*reporter)->finish({.simulated_time = statistics.simulated_time,
                         .end_time = statistics.simulated_time,
                         .steps = statistics.steps,
                         .active_particles = 0});
}

} // namespace seedtwin::cli
