// Claims of the rigid-soil fidelity (twin/rigid_soil.h): a seed dropped on it rises after the
// first impact to e^2 of its drop (a sphere, no adhesion); the lumped adhesion is the JKR
// pull-off of one grain contact (1.0 mN for SN42 on 1 mm grains at Table 9's 0.5 J/m^2) and it
// shortens a sliding seed's roll; a rough surface (soil_roughness) scatters seeds that a flat
// one leaves on their line, while the DEM bed's own relief (tray.relief) leaves it unchanged:
// its fitted coefficients stand for the surface. No DEM bed is built: the patch provider must not
// be called.

#include "twin/rigid_soil.h"
#include "twin_fixture.h"

#include <gtest/gtest.h>

namespace seedtwin::testing {
namespace {

PatchProvider noPatches() {
  return [](const soil::SoilBedSettings&, const SoilPatchSpec&) -> machines::SoilPatch {
    ADD_FAILURE() << "the rigid soil built a DEM patch";
    return {};
  };
}

StripRunResult dropOnRigidSoil(std::vector<std::string> overrides, double horizontal_speed) {
  overrides.insert(overrides.begin(), {"tray.soil_model=rigid", "run.time_limit_s=2"});
  return dropSeed(overrides, 0.10, horizontal_speed, noPatches(), 1);
}

TEST(RigidSoil, SphereRisesToRestitutionSquaredOfItsDrop) {
  for (double restitution : {0.3, 0.5}) {
    const StripRunResult result =
        dropOnRigidSoil({"seeds.shape=sphere", "effects.soil_cohesion.multiplier=0",
                         fmt::format("tray.rigid.restitution={}", restitution)},
                        0.0);
    ASSERT_EQ(result.seeds.size(), 1u);
    // The sphere's centre of mass rises e^2 x 100 mm after the first impact.
    EXPECT_NEAR(result.seeds[0].bounce, restitution * restitution * 0.10,
                0.05 * restitution * restitution * 0.10)
        << "e " << restitution;
    EXPECT_TRUE(result.seeds[0].settled);
  }
}

TEST(RigidSoil, PullOffIsOneJkrGrainContact) {
  // SN42's equivalent radius 3.6 mm on 1 mm grains: R* = 1 / (1/3.6 + 2/1) mm = 0.439 mm.
  EXPECT_NEAR(rigidSoilPullOff(0.5, 3.6e-3, 1.0e-3), 1.5 * M_PI * 0.5 * 0.439e-3, 0.002e-3);
}

TEST(RigidSoil, AdhesionShortensTheRoll) {
  double previous_roll = std::numeric_limits<double>::infinity();
  for (double multiplier : {0.0, 1.0, 4.0}) {
    const StripRunResult result =
        dropOnRigidSoil({fmt::format("effects.soil_cohesion.multiplier={}", multiplier)}, 0.8);
    const double roll = result.seeds.at(0).roll;
    EXPECT_LT(roll, previous_roll) << "cohesion multiplier " << multiplier;
    previous_roll = roll;
  }
}

TEST(RigidSoil, RoughSurfaceScattersSeedsSideways) {
  double flat_lateral = 0.0;
  double rough_lateral = 0.0;
  for (int drop = 0; drop < 4; ++drop) {
    const std::vector<std::string> base{fmt::format("tray.rigid.restitution={}", 0.1)};
    const double speed = 0.6 + 0.1 * drop;
    flat_lateral += std::abs(dropOnRigidSoil(base, speed).seeds.at(0).final_position.y());
    std::vector<std::string> rough = base;
    rough.push_back("effects.soil_roughness.amplitude_mm=1");
    rough_lateral += std::abs(dropOnRigidSoil(rough, speed).seeds.at(0).final_position.y());
  }
  EXPECT_LT(flat_lateral, 1.0e-4);
  EXPECT_GT(rough_lateral, 4.0e-3);
}

TEST(RigidSoil, IgnoresTheDemBedsRelief) {
  const StripRunResult flat = dropOnRigidSoil({}, 0.6);
  const StripRunResult tilled = dropOnRigidSoil({"tray.relief.amplitude_mm=1"}, 0.6);
  EXPECT_GT(flat.seeds.at(0).roll, 1e-3) << "the drop must roll for the comparison to mean much";
  EXPECT_EQ(flat.seeds.at(0).final_position, tilled.seeds.at(0).final_position);
  EXPECT_EQ(flat.seeds.at(0).roll, tilled.seeds.at(0).roll);
}

} // namespace
} // namespace seedtwin::testing
