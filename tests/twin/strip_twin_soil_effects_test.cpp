// Claims (issue "strip-width twin", effects): the effects that act at or after the impact are
// physics in the step and move the strip the way physics predicts. Checked at the screening
// fidelity (tray.soil_model: rigid, twin/rigid_soil.h), where a strip run takes a fraction
// of a second; soil cohesion and roughness have their direction tests in rigid_soil_test.cpp.
// - tray_cross_slope: gravity gains a component across travel, so seeds land and roll
//   downhill (a positive angle tips the tray towards -y, machines/soil_tray.h);
// - rolling_resistance: a larger seed-soil rolling friction shortens the roll;
// - release_spin: extra spin in the wheel's sense is backspin for a seed thrown forward
//   (machines/metering_wheel.h), so it shortens the roll along travel; spin against it
//   lengthens it.
// The rolling tests lower the rigid soil's rolling friction from its fitted 0.3 to 0.1: at 0.3
// a strip seed slides to rest in about 8 mm whatever its rolling resistance, shape or spin
// (measured: 7.93 mm at multipliers 1 and 3, 7.95 mm as a sphere, 7.96 mm at +100 rad/s),
// so these three effects cannot show at the default screening calibration (docs/fidelity.md).
// seed_shape has no direction test here: on a rigid plane with rolling friction 0.1 the
// equal-volume sphere rolled 46.6 mm against the clump's 49.5 mm (seed 11), while on 1 mm
// grains the clump's bumps should add resistance; the sign is not a rigid-plane claim.

#include "twin/strip_experiment.h"
#include "twin/strip_report.h"
#include "twin_fixture.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <numeric>

namespace seedtwin {
namespace {

StripRunResult rigidSoilStrip(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"tray.soil_model=rigid", "wheel.rows_y_mm=[0]"});
  return testing::stripRun(overrides, 11);
}

double meanOf(const StripRunResult& result, double (*value)(const SeedOutcome&)) {
  EXPECT_GE(result.seeds.size(), 6u);
  double sum = 0.0;
  for (const SeedOutcome& seed : result.seeds) {
    EXPECT_TRUE(seed.settled) << "seed " << seed.seed_id;
    sum += value(seed);
  }
  return sum / static_cast<double>(result.seeds.size());
}

double lateralPosition(const SeedOutcome& seed) {
  return seed.final_position.y();
}
double rollDistance(const SeedOutcome& seed) {
  return seed.roll;
}
double rollAlongTravel(const SeedOutcome& seed) {
  return seed.final_position.x() - seed.impact_point.x();
}

TEST(StripTwinSoilEffects, TrayCrossSlopeMovesSeedsDownhill) {
  const double flat = meanOf(rigidSoilStrip({}), lateralPosition);
  const double tipped_minus_y =
      meanOf(rigidSoilStrip({"effects.tray_cross_slope.angle_deg=3"}), lateralPosition);
  const double tipped_plus_y =
      meanOf(rigidSoilStrip({"effects.tray_cross_slope.angle_deg=-3"}), lateralPosition);
  std::printf("mean lateral position: flat %.2f mm, +3 deg %.2f mm, -3 deg %.2f mm\n", flat * 1e3,
              tipped_minus_y * 1e3, tipped_plus_y * 1e3);
  // In flight alone the tray-frame gravity moves a seed falling 100 mm by 100 mm x tan(3 deg)
  // = 5.2 mm downhill; rolling adds to it.
  EXPECT_LT(tipped_minus_y, flat - 5.0e-3);
  EXPECT_GT(tipped_plus_y, flat + 5.0e-3);
}

// Seeds that roll rather than slide to rest (see the header).
const std::string kRollingSoil = "tray.rigid.rolling_friction=0.1";

TEST(StripTwinSoilEffects, RollingResistanceShortensTheRoll) {
  double previous = std::numeric_limits<double>::infinity();
  for (double multiplier : {0.25, 1.0, 3.0}) {
    const double roll =
        meanOf(rigidSoilStrip({kRollingSoil, fmt::format("effects.rolling_resistance.multiplier={}",
                                                         multiplier)}),
               rollDistance);
    std::printf("rolling resistance x%.2f: mean roll %.2f mm\n", multiplier, roll * 1e3);
    EXPECT_LT(roll, previous) << "multiplier " << multiplier;
    previous = roll;
  }
}

TEST(StripTwinSoilEffects, BackspinShortensTheRollAlongTravel) {
  double previous = std::numeric_limits<double>::infinity();
  for (double rate : {-100.0, 0.0, 100.0}) {
    const double roll = meanOf(
        rigidSoilStrip({kRollingSoil, fmt::format("effects.release_spin.rate_radps={}", rate)}),
        rollAlongTravel);
    std::printf("release spin %+.0f rad/s: mean roll along travel %.2f mm\n", rate, roll * 1e3);
    EXPECT_LT(roll, previous) << "spin " << rate << " rad/s";
    previous = roll;
  }
}

} // namespace
} // namespace seedtwin
