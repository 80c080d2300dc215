// `seedtwin run configs/throwing_test.yaml [--grid key=v1,v2 ...]`: the paper's seed-throwing
// test (section 4.1). Each grid point is one run of the rig (its replicates dropped side by
// side); every row goes to throws.csv, written all-or-nothing once every point has run.

#include "twin/cli/interrupt.h"
#include "twin/cli/run_support.h"
#include "twin/io/output_set.h"
#include "twin/strip_experiment.h"
#include "twin/sweep/grid.h"
#include "twin/throwing_experiment.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <iostream>
#include <vector>

namespace seedtwin::cli {

namespace {

struct ConditionSummary {
  double mean_bounce = 0.0;              // m
  double mean_roll = 0.0;                // m
  double sd_roll = 0.0;                  // m
  std::vector<int> unsettled_replicates; // the drops that had not come to rest at the end
};

ConditionSummary summariseCondition(const ThrowingRun& run) {
  ConditionSummary summary;
  const double count = static_cast<double>(run.throws.size());
  for (const ThrowRecord& record : run.throws) {
    summary.mean_bounce += record.bounce / count;
    summary.mean_roll += record.roll / count;
    if (!record.settled)
      summary.unsettled_replicates.push_back(record.replicate);
  }
  for (const ThrowRecord& record : run.throws)
    summary.sd_roll += std::pow(record.roll - summary.mean_roll, 2);
  summary.sd_roll = run.throws.size() > 1 ? std::sqrt(summary.sd_roll / (count - 1.0)) : 0.0;
  return summary;
}

sweep::Grid throwingGrid(const RunOptions& options) {
  sweep::Grid grid;
  for (const std::string& specification : options.grid)
    grid.dimensions.push_back(sweep::singleAxis(sweep::parseGridAxis(specification)));
  return grid;
}

std::string pointText(const sweep::SweepRun& run) {
  std::string text;
  for (const auto& [key, value] : run.point)
    text += fmt::format("{}{}={}", text.empty() ? "" : " ", key, value);
  return text.empty() ? "the layout as given" : text;
}

// The point's values of `keys` (a subsequence of the grid's keys, in point order), as given.
std::vector<std::string> pointValues(const sweep::SweepRun& run,
                                     const std::vector<std::string>& keys) {
  std::vector<std::string> values;
  for (const auto& [key, value] : run.point)
    if (std::find(keys.begin(), keys.end(), key) != keys.end())
      values.push_back(value);
  return values;
}

} // namespace

int runThrowing(const RunOptions& options, CommandContext& context) {
  const InterruptScope interrupt_scope; // Ctrl-C stops the drops cleanly (twin/cli/interrupt.h)
  const sweep::Grid grid = throwingGrid(options);
  const std::vector<sweep::SweepRun> runs = sweep::expandGrid(grid, 1, context.seed);
  // Every point's configuration is checked before the first drop, so a bad grid value stops
  // the command before it has spent any time.
  std::vector<StripExperiment> experiments;
  for (const sweep::SweepRun& run : runs) {
    std::vector<std::string> overrides = options.layout.overrides;
    for (const std::string& assignment : run.overrides())
      overrides.push_back(assignment);
    try {
      experiments.push_back(loadStripExperiment(options.layout.config, overrides));
    } catch (const config::ConfigError& error) {
      throw sweep::pointingIntoTheGrid(error, run);
    }
  }
  const PatchProvider patches = cachedPatches(options, context);
  const std::vector<std::string> point_keys = throwsCsvPointKeys(grid.keys());
  std::string csv = throwsCsvHeader(point_keys);
  double wall_seconds = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const Layout& layout = experiments[i].layout.bound.settings;
    const std::string variety = experiments[i].variety.seed.name;
    context.logger->info("throwing test {}/{}: {} ({}, {} replicates)", i + 1, runs.size(),
                         pointText(runs[i]), variety, layout.throwing.replicates);
    // Grid points draw their seeds from their own point, not from their place in the grid.
    const TwinProgress progress =
        twinProgress(context, runs.size() > 1 ? runs[i].seed : context.seed);
    const ThrowingRun result =
        runThrowingTest(layout, experiments[i].species(), patches, progress.options);
    progress.finish(result.statistics);
    csv += throwsCsvRows(variety, result, pointValues(runs[i], point_keys));
    wall_seconds += result.statistics.wall_seconds;
    const ConditionSummary summary = summariseCondition(result);
    std::cout << fmt::format(
        "{} {} mm, {:g} deg, {}: bounce {:.2f} mm, roll {:.2f} +- {:.2f} mm ({} drops, {:.0f} s)\n",
        variety, layout.throwing.height * 1e3, layout.throwing.inclination * 180.0 / M_PI,
        orientationName(layout.throwing.orientation), summary.mean_bounce * 1e3,
        summary.mean_roll * 1e3, summary.sd_roll * 1e3, result.throws.size(),
        result.statistics.wall_seconds);
    if (!summary.unsettled_replicates.empty())
      context.logger->warn("{} seed(s) did not come to rest within run.time_limit_s = {} s "
                           "(replicate {} in throws.csv); their bounce and roll are those "
                           "reached by then",
                           summary.unsettled_replicates.size(), layout.run.time_limit,
                           fmt::join(summary.unsettled_replicates, ", "));
  }
  io::OutputSet output(options.out);
  output.stageText("throws.csv", csv);
  output.commit();
  std::cout << fmt::format("{} condition(s) in {:.0f} s wall; results in {}/throws.csv\n",
                           runs.size(), wall_seconds, options.out);
  return kExitSuccess;
}

} // namespace seedtwin::cli
