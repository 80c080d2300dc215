// `seedtwin sweep`: a grid of strip runs on this machine's cores or over MPI ranks, with
// replicate statistics and the width-against-speed plot (docs/sweeps.md).

#include "twin/cli/commands.h"
#include "twin/cli/layout_options.h"
#include "twin/soil_patch_cache.h"
#include "twin/sweep/grid_file.h"
#include "twin/sweep/local_sweep.h"
#include "twin/sweep/mpi_sweep.h"

#include <fmt/format.h>
#include <iostream>
#include <memory>

namespace seedtwin::cli {

namespace {

struct SweepCommandOptions {
  LayoutOptions layout;
  std::vector<std::string> grid;
  std::vector<std::string> zip;
  std::string grid_file;
  int replicates = 1;
  bool replicates_given = false; // --replicates overrides a grid file's `replicates:`
  std::string out = "seedtwin-sweep";
  std::string cache;
};

// Dimensions in a fixed order: the grid file's runs, the zipped axes, then each --grid axis
// (the last varying fastest).
sweep::Grid gridOf(const SweepCommandOptions& options, int& replicates) {
  sweep::Grid grid;
  replicates = options.replicates;
  if (!options.grid_file.empty()) {
    sweep::GridFile file = sweep::loadGridFile(options.grid_file);
    if (file.replicates && !options.replicates_given)
      replicates = *file.replicates;
    grid.dimensions.push_back(std::move(file.design));
  }
  if (!options.zip.empty()) {
    std::vector<sweep::GridAxis> zipped;
    for (const std::string& specification : options.zip)
      zipped.push_back(sweep::parseGridAxis(specification, "--zip"));
    grid.dimensions.push_back(sweep::zipAxes(zipped));
  }
  for (const std::string& specification : options.grid)
    grid.dimensions.push_back(sweep::singleAxis(sweep::parseGridAxis(specification)));
  return grid;
}

int runSweepCommand(const SweepCommandOptions& options, CommandContext& context) {
  // MPI starts only when an MPI launcher started this process (mpi_sweep.h).
  sweep::MpiSession mpi;
  const bool coordinator = mpi.rank() == 0;
  if (!coordinator)
    context.logger->set_level(spdlog::level::warn); // rank 0 reports the sweep's progress

  int replicates = 1;
  const sweep::Grid grid = gridOf(options, replicates);
  const std::vector<sweep::SweepRun> runs = sweep::expandGrid(grid, replicates, context.seed);
  const std::filesystem::path cache =
      options.cache.empty() ? defaultCacheFolder() : std::filesystem::path(options.cache);

  sweep::SweepOptions sweep_options;
  sweep_options.layout = options.layout.config;
  sweep_options.overrides = options.layout.overrides;
  sweep_options.out = options.out;
  sweep_options.jobs = context.threads;
  sweep_options.patches = cachedSoilPatches(cache, 2, context.logger);
  sweep_options.on_run_done = [&context](const sweep::SweepRow& row, int done, int total) {
    std::string point;
    for (const auto& [key, value] : row.run.point)
      point += key + "=" + value + " ";
    double width = 0.0;
    double wall = 0.0;
    for (const auto& [name, value] : row.fields) {
      width = name == "relative_width_mm" ? value : width;
      wall = name == "wall_s" ? value : wall;
    }
    context.logger->info("[{}/{}] {}replicate {}: relative width {:.2f} mm ({})", done, total,
                         point, row.run.replicate, width,
                         row.resumed ? "finished earlier" : fmt::format("{:.1f} s", wall));
  };
  if (mpi.size() > 1)
    context.logger->info("{} runs on {} MPI ranks; results in {}/", runs.size(), mpi.size(),
                         options.out);
  else
    context.logger->info("{} runs on {} job(s); results in {}/", runs.size(), context.threads,
                         options.out);
  const std::optional<std::vector<sweep::SweepRow>> rows =
      sweep::runMpiSweep(mpi, sweep_options, runs);
  if (!rows)
    return kExitSuccess; // a worker rank: rank 0 writes the sweep's outputs

  sweep::writeSweepOutputs(options.out, grid.keys(), *rows);
  std::cout << fmt::format("{} runs: {}/sweep.csv, sweep_summary.csv, width_vs_speed.png\n",
                           rows->size(), options.out);
  return kExitSuccess;
}

} // namespace

void addSweepCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<SweepCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep", "Run a grid of strip runs on local cores (--threads N runs at once) or, started "
               "by mpirun or srun, over MPI ranks (docs/sweeps.md)");
  addLayoutOptions(*command, options->layout, false);
  command->add_option("--grid", options->grid,
                      "Axis key=v1,v2,... or key=first:last:step (repeatable; all combinations)");
  command->add_option("--zip", options->zip,
                      "Axis key=v1,v2,... paired value by value with the other --zip axes "
                      "(repeatable; same length)");
  command->add_option("--grid-file", options->grid_file,
                      "YAML design: 'runs:' (a list of maps key.path: value), optional "
                      "'replicates:' (as `seedtwin doe design --yaml` writes)");
  CLI::Option* replicates =
      command
          ->add_option("--replicates", options->replicates,
                       "Runs per grid point (overrides a grid file's replicates)")
          ->check(CLI::Range(1, 1000));
  command->add_option("--out", options->out, "Output folder (default seedtwin-sweep)");
  command->add_option("--cache", options->cache, "Folder of cached settled soil beds");
  command->callback([&action, options, replicates] {
    options->replicates_given = replicates->count() > 0;
    action = [options](CommandContext& context) { return runSweepCommand(*options, context); };
  });
}

} // namespace seedtwin::cli
