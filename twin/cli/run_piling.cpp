// `seedtwin run configs/piling_test.yaml`: the paper's piling test (section 2.3): replicate
// heaps from the loading box, their angles of repose in piles.csv (written all-or-nothing).

#include "twin/cli/run_support.h"
#include "twin/io/output_set.h"
#include "twin/piling_experiment.h"
#include "twin/plots/chart.h"
#include "twin/strip_experiment.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <numbers>

namespace seedtwin::cli {

int runPiling(const RunOptions& options, CommandContext& context) {
  if (!options.grid.empty())
    throw std::invalid_argument("--grid is for throwing_test layouts; sweep a piling test with "
                                "`seedtwin calibrate` or --set");
  const StripExperiment experiment =
      loadStripExperiment(options.layout.config, options.layout.overrides);
  const Layout& layout = experiment.layout.bound.settings;
  const std::string variety = experiment.variety.seed.name;
  const SeedSpecies species = experiment.species();
  context.logger->info("piling test: {} seeds of {} in a {:.0f} x {:.0f} mm box, {} heap(s) on "
                       "the rigid soil: sliding friction {:.3f} (seed_soil), restitution {:.3f} "
                       "and rolling friction {:.3f} (tray.rigid)",
                       layout.piling.seed_count, variety, layout.piling.length * 1e3,
                       layout.piling.width * 1e3, layout.piling.replicates,
                       species.seed_soil.sliding_friction, layout.tray.rigid.restitution,
                       layout.tray.rigid.rolling_friction);
  TwinRunOptions twin_options;
  twin_options.threads = context.threads;
  twin_options.seed = context.seed;
  const PilingRun run = runPilingTest(layout, species, twin_options);
  io::OutputSet output(options.out);
  output.stageText("piles.csv", pilesCsvHeader() + pilesCsvRows(variety, run));
  output.stageText("heap_profiles.csv",
                   heapProfilesCsvHeader() + heapProfilesCsvRows(variety, run));
  // The profiles side by side: whether a heap formed is seen at a glance.
  plots::ChartPanel panel{variety + ": heap surface profiles",
                          "distance from the box's back wall, mm",
                          "highest seed top, mm",
                          {}};
  for (const PileRecord& pile : run.piles) {
    plots::ChartSeries series{
        fmt::format("heap {} ({:.1f} deg)", pile.replicate, pile.angle * 180.0 / std::numbers::pi),
        {}};
    for (const analysis::HeapSurfacePoint& point : pile.profile)
      series.points.push_back({point.distance * 1e3, point.height * 1e3, 0.0});
    panel.series.push_back(series);
  }
  // The opening, as tall as the tallest profile (the outflow-only angle is fitted beyond it).
  double tallest = 0.0;
  for (const PileRecord& pile : run.piles)
    for (const analysis::HeapSurfacePoint& point : pile.profile)
      tallest = std::max(tallest, point.height);
  panel.series.push_back(
      {"box opening",
       {{layout.piling.length * 1e3, 0.0, 0.0}, {layout.piling.length * 1e3, tallest * 1e3, 0.0}}});
  plots::writeChart({panel}, output.stagePath("heap_profiles.png"),
                    output.stagePath("heap_profiles.svg"));
  output.commit();
  double mean = 0.0;
  for (const PileRecord& pile : run.piles) {
    std::cout << fmt::format("heap {}: angle of repose {:.2f} deg ({} seeds out, {} bins; the "
                             "outflow alone {:.2f} deg, {} bins; {:.0f} s, {} steps){}\n",
                             pile.replicate, pile.angle * 180.0 / std::numbers::pi, pile.seeds_out,
                             pile.bins_fitted, pile.outflow_angle * 180.0 / std::numbers::pi,
                             pile.outflow_bins_fitted, pile.wall_seconds, pile.steps,
                             pile.settled ? "" : " NOT SETTLED");
    mean += pile.angle / static_cast<double>(run.piles.size());
  }
  std::cout << fmt::format("{}: mean angle of repose {:.2f} deg; results in {}/piles.csv, profiles "
                           "in heap_profiles.png\n",
                           variety, mean * 180.0 / std::numbers::pi, options.out);
  for (const PileRecord& pile : run.piles)
    if (!pile.settled)
      context.logger->warn("heap {} had not come to rest within run.time_limit_s = {} s",
                           pile.replicate, layout.run.time_limit);
  return kExitSuccess;
}

} // namespace seedtwin::cli
