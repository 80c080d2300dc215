// `seedtwin run`: the experiment a layout names (experiment.kind). The strip-width twin writes
// seeds.csv, summary.json and the scatter map all-or-nothing into the output folder; the
// throwing test is in run_throwing.cpp.

#include "twin/cli/commands.h"
#include "twin/cli/interrupt.h"
#include "twin/cli/layout_options.h"
#include "twin/cli/run_support.h"
#include "twin/io/output_set.h"
#include "twin/io/vtk_files.h"
#include "twin/progress.h"
#include "twin/soil_patch_cache.h"
#include "twin/strip_experiment.h"
#include "twin/strip_report.h"

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

namespace seedtwin::cli {

namespace {

// What the run will do, in a few lines a user can check before waiting for it.
std::string runPlan(const Layout& layout, const StripRunResult* result = nullptr) {
  const double rpm = layout.wheel.speed * 60.0 / (2.0 * M_PI);
  const double seed_rate = layout.wheel.cells * rpm / 60.0; // seeds/s per row
  const double cell_speed = layout.wheel.speed * layout.wheel.radius;
  std::string plan = fmt::format(
      "{} on {} at belt speed {:.3f} m/s (relative throwing speed {:.3f} m/s); {} row(s), {} "
      "cells at {:.1f} r/min: theoretical spacing {:.1f} mm",
      layout.seeds.variety,
      layout.belt.surface == machines::BeltSurface::TrayOnBelt ? "the soil tray" : "the bare belt",
      layout.belt.speed, layout.belt.speed + cell_speed, layout.wheel.rows_y.size(),
      layout.wheel.cells, rpm, layout.belt.speed / seed_rate * 1e3);
  if (result != nullptr)
    plan += fmt::format("; {} seeds", result->seeds.size());
  return plan;
}

// The layout's overrides with --vtk-every-ms as the last --set output.vtk_interval_ms.
std::vector<std::string> stripOverrides(const RunOptions& options) {
  std::vector<std::string> overrides = options.layout.overrides;
  if (!options.vtk_every_ms)
    return overrides;
  const double interval = *options.vtk_every_ms;
  if (!std::isfinite(interval) || interval <= 0.0)
    throw std::invalid_argument(
        fmt::format("--vtk-every-ms {}: the snapshot interval must be a finite number of "
                    "milliseconds > 0 (e.g. --vtk-every-ms 5)",
                    interval));
  overrides.push_back(fmt::format("output.vtk_interval_ms={:.17g}", interval));
  return overrides;
}

} // namespace

int runStrip(const RunOptions& options, CommandContext& context) {
  const InterruptScope interrupt_scope; // Ctrl-C stops the run cleanly (twin/cli/interrupt.h)
  const StripExperiment experiment =
      loadStripExperiment(options.layout.config, stripOverrides(options));
  const Layout& layout = experiment.layout.bound.settings;
  const std::string variety = experiment.variety.seed.name;
  context.logger->info("{}", runPlan(layout));

  const PatchProvider patches = cachedPatches(options, context);
  const TwinProgress progress = twinProgress(context, context.seed);
  // Snapshots are staged into the output set as the run goes and moved into place with the
  // rest by commit(), the .pvd indices last.
  io::OutputSet output(options.out);
  io::VtkSeries seed_snapshots(output, "vtk", "seeds");
  io::VtkSeries soil_snapshots(output, "vtk", "soil");
  const SnapshotSink snapshots = [&](const TwinSnapshot& snapshot) {
    seed_snapshots.add(snapshot.time, snapshot.seeds);
    soil_snapshots.add(snapshot.time, snapshot.soil);
  };
  const StripRunResult result =
      runStripTwin(layout, experiment.species(), patches, progress.options, snapshots);
  progress.finish(result.statistics);
  if (result.seeds.empty())
    context.logger->warn(
        "no seed was released onto the tray (the figures below are empty): the tray has passed "
        "under the wheel at {:.3g} s at belt.speed_mps = {:g}, and the run stops at "
        "run.time_limit_s = {:g} s; lower the belt speed, raise the time limit or lengthen the "
        "tray (tray.length_mm), and check that the row lines (wheel.rows_y_mm) lie over the "
        "tray (tray.width_mm) with room for a seed's soil window",
        trayPassEnd(layout), layout.belt.speed, layout.run.time_limit);
  if (layout.output.vtk_interval > 0.0) {
    seed_snapshots.finish();
    soil_snapshots.finish();
    context.logger->info("{} ParaView snapshots in {}/vtk/ (seeds.pvd, soil.pvd)",
                         seed_snapshots.size(), options.out);
  }

  const StripSummary summary = summariseStrip(layout, result);
  output.stageText("seeds.csv", seedsCsv(layout, variety, result));
  output.stageText("summary.json", summaryJson(summary, variety));
  if (layout.output.scatter_map) {
    const plots::ScatterMap map = scatterMap(layout, variety, result, summary);
    plots::writeScatterMap(map, output.stagePath("scatter.png"), output.stagePath("scatter.svg"));
  }
  output.commit();

  const StripRunStatistics& statistics = result.statistics;
  const double seeds = static_cast<double>(std::max<std::size_t>(result.seeds.size(), 1));
  std::cout << fmt::format(
      "{} seeds ({} at rest): relative width {:.2f} mm, lateral SD {:.2f} mm, {:.1f} % off the "
      "row line (> {:.1f} mm)\n"
      "{:.1f} s wall, {:.2f} s per seed, {} steps ({} with the soil), up to {} active soil "
      "particles, {:.3g} soil sphere-steps ({:.3g} per seed, {:.1f} M per second of wall), "
      "peak memory {:.0f} MB\n"
      "results in {}/\n",
      summary.seeds, summary.settled, summary.lateral.relative_width * 1e3,
      summary.lateral.standard_deviation * 1e3, summary.lateral.deviating_fraction * 100.0,
      summary.deviating_threshold * 1e3, statistics.wall_seconds, statistics.wall_seconds / seeds,
      statistics.steps, statistics.soil_steps, statistics.active_particles_max,
      static_cast<double>(statistics.soil_sphere_steps),
      static_cast<double>(statistics.soil_sphere_steps) / seeds,
      static_cast<double>(statistics.soil_sphere_steps) / std::max(statistics.wall_seconds, 1e-9) /
          1e6,
      summary.peak_rss_mb, options.out);
  if (summary.settled < summary.seeds)
    context.logger->warn("{} seed(s) did not come to rest within run.time_limit_s = {} s",
                         summary.seeds - summary.settled, layout.run.time_limit);
  return kExitSuccess;
}

namespace {

// The kind of experiment the layout names, read before the experiment itself is loaded.
ExperimentKind experimentKind(const LayoutOptions& options) {
  return config::loadLayout(options.config, options.overrides).bound.settings.experiment.kind;
}

int runExperiment(const RunOptions& options, CommandContext& context) {
  switch (experimentKind(options.layout)) {
  case ExperimentKind::ThrowingTest:
    return runThrowing(options, context);
  case ExperimentKind::PilingTest:
    return runPiling(options, context);
  case ExperimentKind::StripWidth:
    break;
  }
  if (!options.grid.empty())
    throw std::invalid_argument("--grid runs a throwing_test layout point by point; for the "
                                "strip-width experiment use `seedtwin sweep`");
  if (options.vtk_every_ms && experimentKind(options.layout) != ExperimentKind::StripWidth)
    throw std::invalid_argument("--vtk-every-ms writes snapshots of the strip-width experiment "
                                "only; this layout's experiment.kind is another");
  return runStrip(options, context);
}

} // namespace

void addRunCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command =
      app.add_subcommand("run", "Run the experiment a layout describes (experiment.kind)");
  addLayoutOptions(*command, options->layout, false);
  command->add_option("--out", options->out, "Output folder (default seedtwin-out)");
  command->add_option("--grid", options->grid,
                      "Throwing test: run every point of key=v1,v2,... (repeatable), e.g. "
                      "--grid throwing.height_mm=100,150,200");
  command->add_option("--vtk-every-ms", options->vtk_every_ms,
                      "Strip runs: write ParaView snapshots of the seeds and the active soil "
                      "every N ms of simulated time into <out>/vtk/ (same as --set "
                      "output.vtk_interval_ms=N)");
  command->add_option("--cache", options->cache,
                      "Folder of cached settled soil beds (default ~/.cache/seedtwin)");
  command->callback([&action, options] {
    action = [options](CommandContext& context) { return runExperiment(*options, context); };
  });
}

} // namespace seedtwin::cli
