#pragma once
// What every experiment run by `seedtwin run` shares: the command's options, the cached soil
// patch and the progress line.

#include "twin/cli/command_context.h"
#include "twin/cli/layout_options.h"
#include "twin/progress.h"
#include "twin/strip_twin.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace seedtwin::cli {

struct RunOptions {
  LayoutOptions layout;
  std::vector<std::string> grid; // --grid key=v1,v2: one run per point (throwing test)
  std::string out = "seedtwin-out";
  std::string cache;
  std::optional<double> vtk_every_ms; // --vtk-every-ms: output.vtk_interval_ms (strip runs)
};

// Settled patches from the cache folder (--cache, default ~/.cache/seedtwin).
PatchProvider cachedPatches(const RunOptions& options, CommandContext& context);

// The twin's options from the global ones, with a progress line on stderr (unless -q) that
// starts its clock at the first report, so the soil patch's preparation is not counted.
struct TwinProgress {
  TwinRunOptions options;
  std::shared_ptr<std::optional<ProgressReporter>> reporter;
  // The last line: the run has ended, so it stands at its own end (ETA 0), not at the
  // time limit it stopped short of.
  void finish(const StripRunStatistics& statistics) const;
};
TwinProgress twinProgress(const CommandContext& context, std::uint64_t seed);

int runStrip(const RunOptions& options, CommandContext& context);
int runThrowing(const RunOptions& options, CommandContext& context);
int runPiling(const RunOptions& options, CommandContext& context);

} // namespace seedtwin::cli
