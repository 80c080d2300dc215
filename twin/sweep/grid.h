#pragma once
// The grid of a sweep: dimensions crossed with one another (the last varying fastest), each
// point run `replicates` times. A dimension is one axis (`--grid key=v1,v2,...` or
// `key=first:last:step`), several axes zipped together (`--zip`: their values paired one to
// one), or the runs of a design file (`--grid-file`, grid_file.h).
// A run's random seed derives from the sweep seed, its grid point and its replicate number,
// never from the order or the process that runs it, so results do not depend on how the
// sweep is distributed.

#include "twin/config/config_error.h"
#include "twin/config/source_location.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace seedtwin::sweep {

struct GridAxis {
  std::string key;                 // a layout key path, "belt.speed_mps"
  std::vector<std::string> values; // as YAML scalars
  std::string written_as;          // the argument, "--grid belt.speed_mps=0.5:1.5:0.25"
};

// `option` is how the argument was given ("--grid", "--zip"), for error messages.
// Throws config::ConfigError naming the bad argument.
GridAxis parseGridAxis(const std::string& specification, const std::string& option = "--grid");

// Keys that vary together: position i of the dimension sets keys[k] to values[i][k].
struct GridDimension {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> values;
  // Where each value was written (a grid file's line and column), parallel to `values`;
  // empty when the values came from the command line.
  std::vector<std::vector<config::SourceLocation>> written_at;
  std::string written_as; // "--grid ...", "--zip ..." or the grid file's name
};

GridDimension singleAxis(const GridAxis& axis);
// Pairs the axes' values one to one. Throws config::ConfigError when their lengths differ.
GridDimension zipAxes(const std::vector<GridAxis>& axes);

struct Grid {
  std::vector<GridDimension> dimensions;
  std::vector<std::string> keys() const; // the columns of sweep.csv, in point order
};

struct SweepRun {
  int index = 0;                                          // position in sweep.csv
  std::vector<std::pair<std::string, std::string>> point; // key = value, in Grid::keys order
  // Where each point value was written, parallel to `point` (empty for the command line).
  std::vector<config::SourceLocation> point_written_at;
  // 0-based. A point that appears more than once in the grid (a design's repeated centre
  // point) continues the numbering, so its runs are replicates of one point.
  int replicate = 0;
  std::uint64_t seed = 0;
  std::string id; // folder name under runs/: "run-<seed in hex>", independent of the index

  std::vector<std::string> overrides() const; // "key=value" for --set
};

// Throws config::ConfigError when two dimensions set the same key.
std::vector<SweepRun> expandGrid(const Grid& grid, int replicates, std::uint64_t sweep_seed);

// `error` (from loading a run's layout) with each issue about a grid value placed where that
// value was written (the `--grid` argument, a grid file's line), not at the `--set` the run
// turned it into.
config::ConfigError pointingIntoTheGrid(const config::ConfigError& error, const SweepRun& run);

// FNV-1a (64 bit) of the text's bytes (the soil bed's hash, soil/bed/fnv_hash.h).
std::uint64_t textHash(const std::string& text);

// The run's seed: splitmix64 of the sweep seed mixed with an FNV-1a hash of "k=v;...#r".
std::uint64_t runSeed(std::uint64_t sweep_seed,
                      const std::vector<std::pair<std::string, std::string>>& point, int replicate);

} // namespace seedtwin::sweep
