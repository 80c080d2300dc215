// Claims: a seed dropped on the belt rebounds with the configured seed-belt restitution
// (within 5 %), for a single sphere and for a multi-sphere clump landing flat, at the flight
// step and at the DEM step; the material mapping makes Bullet's combined pair values equal
// the configured pair values; a free seed falls as g t^2 / 2.

#include "machines/rigid_world.h"

#include <cmath>
#include <gtest/gtest.h>

namespace seedtwin::machines {
namespace {

constexpr double kStandardGravity = 9.81;

SeedBodyDescription sphereSeed(double radius, double density, double drop_height,
                               const BulletMaterial& material) {
  SeedBodyDescription seed;
  seed.shape.centres = {Eigen::Vector3d::Zero()};
  seed.shape.radii = {radius};
  seed.mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  seed.principal_inertia = Eigen::Vector3d::Constant(0.4 * seed.mass * radius * radius);
  seed.initial.position = {0.0, 0.0, radius + drop_height};
  seed.material = material;
  return seed;
}

// Drops the seed and returns -v_after / v_before of its first impact (vertical components).
double measuredRestitution(RigidWorld& world, BodyHandle seed, double dt) {
  double fastest_down = 0.0;
  double fastest_up_after = 0.0;
  bool bounced = false;
  for (int step = 0; step < static_cast<int>(0.4 / dt); ++step) {
    world.step(dt);
    const double vz = world.state(seed).velocity.z();
    if (!bounced) {
      fastest_down = std::min(fastest_down, vz);
      if (vz > 0.0)
        bounced = true;
    }
    if (bounced) {
      if (vz < fastest_up_after) // the seed falls again: the first rebound is over
        break;
      fastest_up_after = std::max(fastest_up_after, vz);
    }
  }
  EXPECT_TRUE(bounced);
  return fastest_up_after / -fastest_down;
}

TEST(MaterialMapping, CombinedPairValuesEqualTheConfiguredOnes) {
  const ContactPairCoefficients seed_seed{0.627, 0.2, 0.02}; // paper Table 1, SN42
  const ContactPairCoefficients seed_belt{0.5, 0.5, 0.05};
  const double radius = 3.5e-3;
  const SurfacePairMapping mapping = mapSeedAndSurface(seed_seed, seed_belt, radius);
  EXPECT_NEAR(mapping.seed.restitution * mapping.seed.restitution, 0.627, 1e-12);
  EXPECT_NEAR(mapping.seed.restitution * mapping.surface.restitution, 0.5, 1e-12);
  EXPECT_NEAR(mapping.seed.friction * mapping.seed.friction, 0.2, 1e-12);
  EXPECT_NEAR(mapping.seed.friction * mapping.surface.friction, 0.5, 1e-12);
  EXPECT_NEAR(2.0 * mapping.seed.rolling_friction * mapping.seed.friction, 0.02 * radius, 1e-15);
  EXPECT_NEAR(mapping.seed.rolling_friction * mapping.surface.friction +
                  mapping.surface.rolling_friction * mapping.seed.friction,
              0.05 * radius, 1e-15);
  EXPECT_TRUE(mapping.rolling_exact);
  EXPECT_NEAR(mapping.seed_surface_rolling_achieved, 0.05, 1e-12);
}

TEST(MaterialMapping, InfeasibleRollingPairIsReportedNotHidden) {
  // rho_s = 0.02 R / (2 sqrt(0.2)) and mu_b = 0.5 / sqrt(0.2), so the seed's share of the
  // seed-belt rolling value alone is rho_s mu_b = 0.025 R, more than the 0.02 R asked for.
  const SurfacePairMapping mapping = mapSeedAndSurface({0.627, 0.2, 0.02}, {0.5, 0.5, 0.02}, 3e-3);
  EXPECT_FALSE(mapping.rolling_exact);
  EXPECT_EQ(mapping.surface.rolling_friction, 0.0);
  EXPECT_NEAR(mapping.seed_surface_rolling_achieved, 0.025, 1e-12);
}

class SeedDropOnBelt : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(SeedDropOnBelt, SphereReboundsWithTheConfiguredRestitution) {
  const auto [restitution, dt] = GetParam();
  const SurfacePairMapping mapping =
      mapSeedAndSurface({0.627, 0.2, 0.02}, {restitution, 0.5, 0.0}, 3.5e-3);
  RigidWorld world({});
  world.addStaticPlane({0, 0, 1}, 0.0, mapping.surface);
  const BodyHandle seed = world.addSeed(sphereSeed(3.5e-3, 1200.0, 0.1, mapping.seed));
  EXPECT_NEAR(measuredRestitution(world, seed, dt), restitution, 0.05 * restitution) << "dt " << dt;
}

TEST_P(SeedDropOnBelt, FlatClumpReboundsWithTheConfiguredRestitution) {
  const auto [restitution, dt] = GetParam();
  const SurfacePairMapping mapping =
      mapSeedAndSurface({0.627, 0.2, 0.02}, {restitution, 0.5, 0.0}, 3.5e-3);
  RigidWorld world({});
  world.addStaticPlane({0, 0, 1}, 0.0, mapping.surface);
  // A flat clump: a centre sphere and four smaller ones in the horizontal mid-plane, so a
  // flat landing is a central impact on the centre sphere.
  SeedBodyDescription seed = sphereSeed(3.0e-3, 1200.0, 0.1, mapping.seed);
  seed.shape.centres = {{0, 0, 0}, {2.5e-3, 0, 0}, {-2.5e-3, 0, 0}, {0, 2e-3, 0}, {0, -2e-3, 0}};
  seed.shape.radii = {3.0e-3, 2.0e-3, 2.0e-3, 2.0e-3, 2.0e-3};
  world.addSeed(seed);
  const BodyHandle clump = 0;
  EXPECT_NEAR(measuredRestitution(world, clump, dt), restitution, 0.05 * restitution)
      << "dt " << dt;
}

INSTANTIATE_TEST_SUITE_P(RestitutionAndStep, SeedDropOnBelt,
                         ::testing::Combine(::testing::Values(0.3, 0.5, 0.8),
                                            ::testing::Values(1e-4, 5e-6)));

TEST(RigidWorld, FreeSeedFallsWithGravity) {
  RigidWorld world({});
  const BodyHandle seed = world.addSeed(sphereSeed(3e-3, 1200.0, 1.0, {}));
  const double dt = 1e-4;
  const int steps = 1000;
  for (int step = 0; step < steps; ++step)
    world.step(dt);
  const double time = steps * dt;
  // Semi-implicit Euler: v exact, position lags by g t dt / 2.
  EXPECT_NEAR(world.state(seed).velocity.z(), -kStandardGravity * time, 1e-9);
  EXPECT_NEAR(world.state(seed).position.z(), 3e-3 + 1.0 - 0.5 * kStandardGravity * time * time,
              kStandardGravity * time * dt);
}

} // namespace
} // namespace seedtwin::machines
