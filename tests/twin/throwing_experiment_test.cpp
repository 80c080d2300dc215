// Claims (issue "the paper's other experiments", throwing rig): the nozzle releases each
// replicate at rest with its lowest point exactly the drop height above the soil, measured
// along the vertical even on an inclined plane; the chosen seed axis meets the soil; the
// replicates fall on different bed locations with different seeds of the lot; the plan is
// reproducible from the seed; throws.csv has the paper's columns; the layout's seed_soil
// overrides replace exactly the values they name in the variety's Table 9 row.

#include "machines/soil_tray.h"
#include "seeds/seed_models.h"
#include "seeds/sphere_body.h"
#include "twin/strip_experiment.h"
#include "twin/throwing_experiment.h"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>
#include <set>

namespace seedtwin {
namespace {

Layout throwingBench(const std::vector<std::string>& overrides, SeedSpecies& species) {
  const StripExperiment experiment = loadStripExperiment("configs/throwing_test.yaml", overrides);
  species = experiment.species();
  return throwingLayout(experiment.layout.bound.settings);
}

// Lowest point of the planned seed along gravity, relative to its centre of mass.
double lowestPointAlong(const Layout& layout, const SeedSpecies& species, const PlannedSeed& seed,
                        const Eigen::Vector3d& down) {
  const seeds::SeedModel model = seeds::meanSeedModel(species.variety, seedShapeModel(layout));
  const seeds::SphereBody spheres = seeds::scaled(model.spheres, seed.scale);
  double depth = -1.0;
  for (size_t i = 0; i < spheres.size(); ++i)
    depth = std::max(depth, down.dot(seed.orientation * (spheres.centres[i] -
                                                         model.mass.centre_of_mass * seed.scale)) +
                                spheres.radii[i]);
  return depth;
}

TEST(ThrowingRig, LowestPointDropsTheHeightOntoTheInclinedPlane) {
  for (const double inclination_deg : {0.0, 15.0}) {
    SeedSpecies species;
    const Layout layout = throwingBench(
        {fmt::format("throwing.inclination_deg={}", inclination_deg), "throwing.height_mm=100"},
        species);
    std::mt19937_64 random(3);
    const std::vector<PlannedSeed> plan = planThrows(layout, species, random);
    ASSERT_EQ(plan.size(), 5u);
    const Eigen::Vector3d down = machines::trayGravity(layout.tray, layout.effects).normalized();
    EXPECT_NEAR(std::acos(-down.z()), inclination_deg * std::numbers::pi / 180.0, 1e-12);
    for (const PlannedSeed& seed : plan) {
      EXPECT_EQ(seed.release.velocity.norm(), 0.0) << "released at rest";
      const Eigen::Vector3d lowest =
          seed.release.position + lowestPointAlong(layout, species, seed, down) * down;
      // Falling straight along gravity, the lowest point meets the plane z = 0 after a
      // vertical drop of |lowest.z / down.z|.
      EXPECT_NEAR(lowest.z() / -down.z(), 0.100, 1e-12);
    }
  }
}

TEST(ThrowingRig, ChosenAxisMeetsTheSoil) {
  // Body axes: x = L, y = W, z = T (seeds/orientation.h).
  const std::vector<std::pair<std::string, Eigen::Vector3d>> cases{
      {"horizontal", Eigen::Vector3d::UnitZ()},
      {"lateral", Eigen::Vector3d::UnitY()},
      {"vertical", Eigen::Vector3d::UnitX()}};
  for (const auto& [orientation, axis] : cases) {
    SeedSpecies species;
    const Layout layout = throwingBench(
        {"throwing.orientation=" + orientation, "throwing.inclination_deg=15"}, species);
    std::mt19937_64 random(4);
    const Eigen::Vector3d down = machines::trayGravity(layout.tray, layout.effects).normalized();
    for (const PlannedSeed& seed : planThrows(layout, species, random))
      EXPECT_NEAR(std::abs((seed.orientation * axis).dot(down)), 1.0, 1e-12) << orientation;
  }
}

TEST(ThrowingRig, ReplicatesUseDifferentBedLocationsAndSeeds) {
  SeedSpecies species;
  const Layout layout = throwingBench({}, species);
  std::mt19937_64 random(5);
  const std::vector<PlannedSeed> plan = planThrows(layout, species, random);
  std::set<double> scales;
  for (size_t i = 1; i < plan.size(); ++i)
    EXPECT_NEAR((plan[i].release.position - plan[i - 1].release.position).norm(),
                layout.throwing.replicate_spacing, 1e-3);
  // The tray tiles one periodic patch: no two replicates may sit on the same spot of it
  // (within two grain diameters), or they would meet the same grains.
  for (size_t i = 0; i < plan.size(); ++i)
    for (size_t j = i + 1; j < plan.size(); ++j) {
      const double apart = plan[j].release.position.y() - plan[i].release.position.y();
      const double within_patch = std::fmod(std::abs(apart), layout.tray.patch_size);
      EXPECT_GT(std::min(within_patch, layout.tray.patch_size - within_patch), 2e-3)
          << "replicates " << i << " and " << j;
    }
  for (const PlannedSeed& seed : plan)
    scales.insert(seed.scale);
  EXPECT_EQ(scales.size(), plan.size()) << "each replicate has its own seed from the lot";
  std::mt19937_64 again(5);
  const std::vector<PlannedSeed> replay = planThrows(layout, species, again);
  for (size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(replay[i].scale, plan[i].scale);
    EXPECT_EQ(replay[i].release.position, plan[i].release.position);
  }
}

TEST(ThrowingRig, RigHasNoBeltAndTiltsTheTray) {
  SeedSpecies species;
  const Layout layout =
      throwingBench({"throwing.inclination_deg=10", "belt.speed_mps=1.5"}, species);
  EXPECT_EQ(layout.belt.speed, 0.0);
  EXPECT_NEAR(layout.tray.inclination_along, 10.0 * std::numbers::pi / 180.0, 1e-15);
}

TEST(ThrowingRig, SeedSoilOverridesReplaceOnlyTheValuesTheyName) {
  SeedSpecies table9;
  throwingBench({}, table9);
  EXPECT_DOUBLE_EQ(table9.seed_soil.surface_energy, 0.5) << "Table 9, SN42-soil";
  EXPECT_EQ(table9.seed_soil.pull_off_rule, soil::PullOffForceRule::ContactPatch);
  SeedSpecies overridden;
  throwingBench({"seed_soil.surface_energy_jpm2=0.2", "seed_soil.pull_off_rule=effective_radius"},
                overridden);
  EXPECT_DOUBLE_EQ(overridden.seed_soil.surface_energy, 0.2);
  EXPECT_EQ(overridden.seed_soil.pull_off_rule, soil::PullOffForceRule::EffectiveRadius);
  EXPECT_DOUBLE_EQ(overridden.seed_soil.sliding_friction, table9.seed_soil.sliding_friction);
  EXPECT_DOUBLE_EQ(overridden.seed_soil.rolling_friction, table9.seed_soil.rolling_friction);
}

TEST(ThrowingRig, ThrowsCsvHasThePaperColumns) {
  ThrowingRun run;
  run.throws.push_back({.replicate = 2,
                        .height = 0.15,
                        .inclination = 15.0 * std::numbers::pi / 180.0,
                        .orientation = seeds::ImpactOrientation::Vertical,
                        .bounce = 1.25e-3,
                        .roll = 43.5e-3,
                        .settled = true});
  EXPECT_EQ(throwsCsvHeader(),
            "variety,height_mm,inclination_deg,orientation,replicate,bounce_mm,roll_mm\n");
  EXPECT_EQ(throwsCsvRows("JD17", run), "JD17,150,15,vertical,2,1.2500,43.5000\n");
}

} // namespace
} // namespace seedtwin
