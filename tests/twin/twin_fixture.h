#pragma once
// A small bench for twin tests in a few lines: the paper's layout with a shallow soil patch
// (cached once per test run under the build folder) and a variety from configs/seeds.

#include "seeds/orientation.h"
#include "twin/soil_patch_cache.h"
#include "twin/strip_experiment.h"
#include "twin/strip_twin.h"

#include <filesystem>
#include <string>
#include <vector>

namespace seedtwin::testing {

inline std::filesystem::path testCacheFolder() {
  return std::filesystem::path(SEEDTWIN_BINARY_DIR) / "test-soil-cache";
}

// The built-in bench with `overrides`. Its settled soil patch is built once per build folder
// by the ctest setup test twin_soil_patch_setup (tests/twin/CMakeLists.txt).
inline StripExperiment benchExperiment(const std::vector<std::string>& overrides) {
  return loadStripExperiment("", overrides);
}

inline PatchProvider testPatches() {
  static const PatchProvider patches = cachedSoilPatches(testCacheFolder(), 2, nullptr);
  return patches;
}

// A strip run of the built-in bench with `overrides` on one thread (runs that never reach the
// DEM soil: bare belt or rigid soil, so no patch provider is needed).
inline StripRunResult stripRun(const std::vector<std::string>& overrides, std::uint64_t seed,
                               Layout* layout_out = nullptr) {
  const StripExperiment experiment = benchExperiment(overrides);
  const Layout& layout = experiment.layout.bound.settings;
  if (layout_out != nullptr)
    *layout_out = layout;
  return runStripTwin(layout, experiment.species(), {},
                      {.threads = 1, .seed = seed, .progress = {}});
}

// One seed released at rest `height` above the soil at (x, y), in a given orientation.
inline PlannedSeed droppedSeed(double x, double y, double height,
                               const Eigen::Quaterniond& orientation) {
  PlannedSeed seed;
  seed.release.time = 0.0;
  seed.release.position = Eigen::Vector3d(x, y, height);
  seed.orientation = orientation;
  return seed;
}

// SN42 (or the layout's variety) dropped from `height` onto the tray at x = 250 mm, landing
// flat (impact along T), with `horizontal_speed` along x.
inline StripRunResult dropSeed(const std::vector<std::string>& overrides, double height,
                               double horizontal_speed, const PatchProvider& patches, int threads) {
  const StripExperiment experiment = benchExperiment(overrides);
  std::mt19937_64 random(5);
  PlannedSeed seed = droppedSeed(
      0.25, 0.0, height, seeds::impactOrientation(seeds::ImpactOrientation::Horizontal, random));
  seed.release.velocity.x() = horizontal_speed;
  return runTwin(experiment.layout.bound.settings, experiment.species(), {seed}, patches,
                 {.threads = threads, .seed = 5, .progress = {}});
}

// dropSeed from 150 mm on 2 x 2 patch windows (32 mm) of the DEM bed, so each run takes seconds.
inline StripRunResult dropOneSeed(const std::vector<std::string>& overrides,
                                  double horizontal_speed, int threads) {
  std::vector<std::string> all{"run.time_limit_s=1.5", "tray.window_tiles=2"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return dropSeed(all, 0.15, horizontal_speed, testPatches(), threads);
}

} // namespace seedtwin::testing
