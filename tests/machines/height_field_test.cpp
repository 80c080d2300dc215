// Claims: the height field is exact at its grid points and bilinear between them; sampled at a
// quarter of the correlation length it follows the random relief to a few percent of its
// amplitude; Bullet's height field sits where the grid says (a sphere comes to rest on a flat
// field raised by 10 mm, and on a ramp, at the field's height under it plus its radius).

#include "machines/height_field.h"
#include "machines/rigid_world.h"

#include <cmath>
#include <gtest/gtest.h>

namespace seedtwin::machines {
namespace {

HeightField rampField(double base, double slope) {
  HeightField field;
  field.x0 = -0.05;
  field.y0 = -0.04;
  field.spacing = 0.002;
  field.columns = 51;
  field.rows = 41;
  for (int row = 0; row < field.rows; ++row)
    for (int column = 0; column < field.columns; ++column)
      field.heights.push_back(base + slope * (field.x0 + column * field.spacing));
  return field;
}

TEST(HeightField, ExactAtGridPointsAndLinearBetween) {
  const HeightField field = rampField(0.01, 0.1);
  EXPECT_NEAR(field.height(-0.05, 0.0), 0.01 - 0.005, 1e-15);
  EXPECT_NEAR(field.height(0.0213, 0.0117), 0.01 + 0.00213, 1e-14);
  // Outside the grid: the edge's height.
  EXPECT_NEAR(field.height(1.0, 0.0), 0.01 + 0.005, 1e-14);
}

TEST(HeightField, FollowsTheRandomRelief) {
  const RandomSurface relief(1.0e-3, 5.0e-3, 42);
  const HeightField field = sampleHeightField(relief, 0.0, 0.1, -0.02, 0.02, 1.25e-3);
  double largest_error = 0.0;
  for (double x = 0.0003; x < 0.1; x += 0.0017)
    for (double y = -0.0197; y < 0.02; y += 0.0013)
      largest_error = std::max(largest_error, std::abs(field.height(x, y) - relief.height(x, y)));
  // Bilinear error ~ spacing^2 / 8 x curvature ~ (1.25/5)^2 x 2 amplitude / 8 x (2 pi)^2 / 4.
  EXPECT_LT(largest_error, 0.3e-3);
  EXPECT_GT(largest_error, 0.0);
}

double restingHeight(const HeightField& field, double x) {
  RigidWorld world(RigidWorldSettings{});
  world.addStaticHeightField(field, BulletMaterial{0.1, 1.0, 0.01});
  const double radius = 3.0e-3;
  SeedBodyDescription seed;
  seed.shape.centres = {Eigen::Vector3d::Zero()};
  seed.shape.radii = {radius};
  seed.mass = 1200.0 * 4.0 / 3.0 * M_PI * radius * radius * radius;
  seed.principal_inertia = Eigen::Vector3d::Constant(0.4 * seed.mass * radius * radius);
  seed.initial.position = {x, 0.0, field.height(x, 0.0) + radius + 0.002};
  seed.material = BulletMaterial{0.1, 1.0, 0.01};
  const BodyHandle body = world.addSeed(seed);
  for (int step = 0; step < 3000; ++step)
    world.step(1.0e-4);
  const RigidBodyState state = world.state(body);
  EXPECT_LT(state.velocity.norm(), 0.01);
  return state.position.z();
}

TEST(HeightField, BulletCollidesWithTheFieldWhereTheGridSaysItIs) {
  EXPECT_NEAR(restingHeight(rampField(0.01, 0.0), 0.013), 0.01 + 3.0e-3, 0.05e-3);
  // On a ramp inclined theta, a sphere's centre is r / cos(theta) above the ramp point under
  // it; 0.15 mm of slack covers the creep of a sphere held by friction and rolling resistance.
  const HeightField ramp = rampField(0.01, 0.1);
  const double theta = std::atan(0.1);
  for (double x : {-0.02, 0.03}) {
    const double resting = restingHeight(ramp, x);
    EXPECT_NEAR(resting, ramp.height(x, 0.0) + 3.0e-3 / std::cos(theta), 0.15e-3) << "x " << x;
  }
}

} // namespace
} // namespace seedtwin::machines
