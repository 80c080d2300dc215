#include "twin/throw_ensemble.h"

#include "seeds/orientation.h"
#include "twin/strip_experiment.h"

#include <random>

namespace seedtwin {

PlannedSeed ensembleThrow(int throw_index) {
  // The shift per throw: a fraction of a 1 mm grain, different along and across travel, so
  // that the 16 landings meet the grains at 16 different offsets (the bench's choice of
  // 18 Dec 2026, kept so that its rows stay comparable).
  constexpr double kShiftAlongTravel = 0.37e-3; // m
  constexpr double kShiftAcross = 0.23e-3;      // m
  std::mt19937_64 random(5);
  PlannedSeed seed;
  seed.release.time = 0.0;
  // Released 150 mm above the tray at x = 250 mm (m) with 0.3 m/s along
  // travel: an oblique landing, so the seed rolls (docs/soil.md, "Active window").
  seed.release.position =
      Eigen::Vector3d(0.25 + kShiftAlongTravel * throw_index, kShiftAcross * throw_index, 0.15);
  seed.release.velocity.x() = 0.3; // m/s
  seed.orientation = seeds::impactOrientation(seeds::ImpactOrientation::Horizontal, random);
  return seed;
}

StripRunResult runEnsembleThrow(const std::vector<std::string>& overrides, int throw_index,
                                const PatchProvider& patches, int threads) {
  std::vector<std::string> all{"run.time_limit_s=1.5", "tray.window_tiles=2"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const StripExperiment experiment = loadStripExperiment("", all);
  return runTwin(experiment.layout.bound.settings, experiment.species(),
                 {ensembleThrow(throw_index)}, patches,
                 {.threads = threads, .seed = 5, .progress = {}});
}

} // namespace seedtwin
