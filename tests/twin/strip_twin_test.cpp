// Claim (issue "strip-width twin", acceptance): a seed thrown straight down onto flat soil
// bounces less than 3 mm and rolls less than 15 mm (the paper measured at most 1.85 mm and
// 5-9 mm). The tray's relief (tray.relief) is carved into the grains a seed lands on, to the bit
// as the soil_roughness effect of the same amplitude (on which it was calibrated).

#include "twin_fixture.h"

#include <cmath>
#include <gtest/gtest.h>

namespace seedtwin {
namespace {

using testing::dropOneSeed;

TEST(StripTwin, SeedThrownStraightDownBarelyBouncesOrRolls) {
  const StripRunResult result = dropOneSeed({}, 0.0, 2);
  ASSERT_EQ(result.seeds.size(), 1u);
  const SeedOutcome& seed = result.seeds[0];
  EXPECT_TRUE(seed.impacted);
  EXPECT_TRUE(seed.settled);
  EXPECT_NEAR(seed.impact_speed, std::sqrt(2.0 * 9.81 * 0.15), 0.1) << "free fall of 150 mm";
  EXPECT_LT(seed.bounce, 3e-3) << "bounce " << seed.bounce * 1e3 << " mm";
  EXPECT_LT(seed.roll, 15e-3) << "roll " << seed.roll * 1e3 << " mm";
  // The cost figure of every run (summary.json, soil_sphere_steps): the soil spheres
  // integrated, summed over the soil steps. A seed resting in its crater keeps its region (it
  // fills within a few steps of the seed's arrival at the soil), so the sum is close to the
  // largest region's bodies times the soil steps times the spheres per body: the Table-1 soil
  // pours as many 3-sphere clumps as single spheres (soil.clump_fraction 0.5), 2 per body on
  // average, and this drop's region (its whole 2 x 2-patch window, some 4 700 bodies) holds
  // that share within a few per cent.
  const StripRunStatistics& statistics = result.statistics;
  ASSERT_GT(statistics.soil_steps, 0);
  const double spheres_per_region_body = static_cast<double>(statistics.soil_sphere_steps) /
                                         (static_cast<double>(statistics.soil_steps) *
                                          static_cast<double>(statistics.active_particles_max));
  EXPECT_NEAR(spheres_per_region_body, 2.0, 0.15);
  std::printf(
      "SN42 dropped from 150 mm: bounce %.2f mm, roll %.2f mm, %.1f s wall, %lld soil "
      "steps, %.3g soil sphere-steps (%.3f spheres per body of the largest region per step)\n",
      seed.bounce * 1e3, seed.roll * 1e3, statistics.wall_seconds, statistics.soil_steps,
      static_cast<double>(statistics.soil_sphere_steps), spheres_per_region_body);
}

TEST(StripTwin, TheTraysReliefIsTheSoilRoughnessEffectOfItsAmplitudeToTheBit) {
  // A 3 mm drop lands after about 25 ms; 35 ms leave it some 10 ms in the grains.
  const auto shortDrop = [](const std::string& relief) {
    // A small active region is enough to show where the relief puts the seed.
    std::vector<std::string> overrides{"run.time_limit_s=0.035", "tray.window_tiles=2",
                                       "soil.active_radius_seed_diameters=1"};
    if (!relief.empty())
      overrides.push_back(relief);
    return testing::dropSeed(overrides, 0.003, 0.0, testing::testPatches(), 2);
  };
  const StripRunResult flat = shortDrop("");
  const StripRunResult tilled = shortDrop("tray.relief.amplitude_mm=1");
  const StripRunResult effect = shortDrop("effects.soil_roughness.amplitude_mm=1");
  for (const StripRunResult* run : {&flat, &tilled, &effect}) {
    ASSERT_EQ(run->seeds.size(), 1u);
    EXPECT_TRUE(run->seeds[0].impacted);
  }
  const SeedOutcome& on_flat = flat.seeds[0];
  const SeedOutcome& on_relief = tilled.seeds[0];
  // The relief carves other grains under the seed, so it comes to rest elsewhere.
  EXPECT_GT((on_relief.final_position - on_flat.final_position).norm(), 1e-5);
  EXPECT_EQ(on_relief.final_position, effect.seeds[0].final_position);
  EXPECT_EQ(on_relief.impact_point, effect.seeds[0].impact_point);
  std::printf("3 mm drop: final z %.3f mm on the flat-topped bed, %.3f mm on the 1 mm relief; "
              "%lld soil steps, up to %zu active grains, %.1f + %.1f + %.1f s wall\n",
              on_flat.final_position.z() * 1e3, on_relief.final_position.z() * 1e3,
              tilled.statistics.soil_steps, tilled.statistics.active_particles_max,
              flat.statistics.wall_seconds, tilled.statistics.wall_seconds,
              effect.statistics.wall_seconds);
}

} // namespace
} // namespace seedtwin
