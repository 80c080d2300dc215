#include "twin/throwing_experiment.h"

#include "machines/soil_tray.h"
#include "machines/throwing_rig.h"
#include "seeds/mean_model_cache.h"
#include "seeds/seed_lot.h"
#include "seeds/seed_models.h"
#include "seeds/sphere_body.h"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>

namespace seedtwin {

namespace {

// How far the seed's lowest point lies below its centre of mass along `down`, for a seed of
// the mean model scaled by `scale` and turned by `orientation` (body L, W, T axes).
double lowestPointDepth(const seeds::SeedModel& model, double scale,
                        const Eigen::Quaterniond& orientation, const Eigen::Vector3d& down) {
  const seeds::SphereBody spheres = seeds::scaled(model.spheres, scale);
  const Eigen::Vector3d centre_of_mass = model.mass.centre_of_mass * scale;
  double depth = 0.0;
  for (size_t i = 0; i < spheres.size(); ++i)
    depth = std::max(depth, down.dot(orientation * (spheres.centres[i] - centre_of_mass)) +
                                spheres.radii[i]);
  return depth;
}

double toDegrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

} // namespace

std::string orientationName(seeds::ImpactOrientation orientation) {
  switch (orientation) {
  case seeds::ImpactOrientation::Horizontal:
    return "horizontal";
  case seeds::ImpactOrientation::Lateral:
    return "lateral";
  case seeds::ImpactOrientation::Vertical:
    return "vertical";
  case seeds::ImpactOrientation::Random:
    return "random";
  }
  return "unknown";
}

Layout throwingLayout(const Layout& layout) {
  Layout rig_layout = layout;
  rig_layout.belt.speed = 0.0;
  rig_layout.belt.surface = machines::BeltSurface::TrayOnBelt;
  rig_layout.tray = machines::inclinedTray(layout.throwing, layout.tray);
  return rig_layout;
}

std::vector<PlannedSeed> planThrows(const Layout& layout, const SeedSpecies& species,
                                    std::mt19937_64& random) {
  const machines::ThrowingRigSettings& rig = layout.throwing;
  const Eigen::Vector3d gravity = machines::trayGravity(layout.tray, layout.effects);
  const Eigen::Vector3d down = gravity.normalized();
  // The nozzle's "up" is against gravity; in the inclined tray frame that is not z.
  const Eigen::Quaterniond world_to_tray =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -down);
  const seeds::SeedModel model =
      seeds::cachedMeanSeedModel(species.variety, seedShapeModel(layout));
  const auto lot = seeds::sampleSeedLot(seeds::volumeDistribution(species.variety),
                                        layout.seeds.min_volume_fraction, rig.replicates, random);
  std::vector<PlannedSeed> plan;
  for (int replicate = 0; replicate < rig.replicates; ++replicate) {
    PlannedSeed seed;
    seed.scale = lot[replicate].scale;
    seed.orientation = world_to_tray * seeds::impactOrientation(rig.orientation, random);
    const Eigen::Vector3d target = machines::throwTarget(rig, layout.tray, replicate);
    seed.release.row = replicate;
    seed.release.cell = replicate;
    seed.release.time = rig.release_time;
    seed.release.position = machines::nozzlePosition(
        rig, target, gravity, lowestPointDepth(model, seed.scale, seed.orientation, down));
    plan.push_back(seed);
  }
  return plan;
}

ThrowingRun runThrowingTest(const Layout& layout, const SeedSpecies& species,
                            const PatchProvider& patch_provider, const TwinRunOptions& options) {
  const Layout rig_layout = throwingLayout(layout);
  std::mt19937_64 random(options.seed);
  const std::vector<PlannedSeed> plan = planThrows(rig_layout, species, random);
  const StripRunResult result = runTwin(rig_layout, species, plan, patch_provider, options);
  ThrowingRun run;
  run.statistics = result.statistics;
  for (const SeedOutcome& seed : result.seeds) {
    ThrowRecord record;
    record.replicate = seed.row;
    record.height = layout.throwing.height;
    record.inclination = layout.throwing.inclination;
    record.orientation = layout.throwing.orientation;
    record.bounce = seed.bounce;
    record.roll = seed.roll;
    record.settled = seed.settled;
    run.throws.push_back(record);
  }
  return run;
}

std::string throwsCsvHeader(const std::vector<std::string>& point_keys) {
  std::string header = "variety,height_mm,inclination_deg,orientation,replicate,bounce_mm,roll_mm";
  for (const std::string& key : point_keys)
    header += "," + key;
  return header + "\n";
}

std::string throwsCsvRows(const std::string& variety, const ThrowingRun& run,
                          const std::vector<std::string>& point_values) {
  std::string point_cells;
  for (const std::string& value : point_values)
    point_cells += "," + value;
  std::string rows;
  for (const ThrowRecord& record : run.throws)
    rows += fmt::format("{},{:g},{:g},{},{},{:.4f},{:.4f}{}\n", variety, record.height * 1e3,
                        toDegrees(record.inclination), orientationName(record.orientation),
                        record.replicate, record.bounce * 1e3, record.roll * 1e3, point_cells);
  return rows;
}

std::vector<std::string> throwsCsvPointKeys(const std::vector<std::string>& grid_keys) {
  // The layout keys behind throws.csv's own condition columns.
  static const std::vector<std::string> shown{"seeds.variety", "throwing.height_mm",
                                              "throwing.inclination_deg", "throwing.orientation"};
  std::vector<std::string> keys;
  for (const std::string& key : grid_keys)
    if (std::find(shown.begin(), shown.end(), key) == shown.end())
      keys.push_back(key);
  return keys;
}

} // namespace seedtwin
