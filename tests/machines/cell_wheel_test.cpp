// Claims (machines/cell_wheel.h, RigidWorld's kinematic compounds):
// - the wheel's radii follow from the release radius and the seed width (a mean seed on the
//   guard has its centre on R), and 24 cells of 0.8 mm fins leave 7.94 mm at R = 33.4 mm;
// - the wheel's kinematics: a point at angle phi and radius r moves at v_b e_x + omega r
//   t(phi) (t the direction of rotation), angleOf inverts the radial direction, cells sit at
//   phase(t) + k 2 pi / cells;
// - Bullet sees a kinematic compound's velocity from its pose change: a sphere resting on a
//   plate moved at constant speed is dragged up to that speed by friction (and a plate only
//   teleported under it would leave it behind); `touches` reports that contact;
// - a sphere resting in a cell against the guard rides with its cell at omega (angle advance
//   omega t within the cell's play) while the guard holds it.

#include "machines/cell_wheel.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace seedtwin::machines {
namespace {

using Eigen::Vector3d;

constexpr double kSeedWidth = 7.05e-3; // m, SN42's mean W

SeedBodyDescription sphereAt(const Vector3d& position, const Vector3d& velocity, double radius) {
  SeedBodyDescription seed;
  seed.shape.centres = {Vector3d::Zero()};
  seed.shape.radii = {radius};
  seed.mass = 1200.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
  seed.principal_inertia = Vector3d::Constant(0.4 * seed.mass * radius * radius);
  seed.initial.position = position;
  seed.initial.velocity = velocity;
  seed.material = {0.6, 0.5, 0.0};
  return seed;
}

TEST(CellWheelGeometry, RadiiPutAMeanSeedOnTheReleaseRadius) {
  const MeteringWheelSettings wheel;
  const CellWheelGeometry geometry = cellWheelGeometry(wheel, kSeedWidth);
  EXPECT_DOUBLE_EQ(geometry.guard_inner_radius - 0.5 * kSeedWidth, wheel.radius);
  EXPECT_DOUBLE_EQ(geometry.fin_tip_radius, geometry.guard_inner_radius - 0.5e-3);
  EXPECT_DOUBLE_EQ(geometry.hub_radius, wheel.radius - 0.5 * kSeedWidth - 1e-3);
  EXPECT_NEAR(geometry.cellOpening(wheel.radius), 7.944e-3, 1e-6);
  MeteringWheelSettings crowded = wheel;
  crowded.cells = 300;
  EXPECT_THROW(cellWheelGeometry(crowded, kSeedWidth), std::invalid_argument);
}

TEST(CellWheel, PointsMoveWithTheWheelAndTheBelt) {
  RigidWorld world(RigidWorldSettings{});
  for (const ReleaseDirection direction :
       {ReleaseDirection::AgainstBelt, ReleaseDirection::WithBelt}) {
    MeteringWheelSettings settings;
    settings.direction = direction;
    const WheelTrack track{BeltMotion::from(0.5, {}), 0.2};
    const CellWheel wheel(world, settings, cellWheelGeometry(settings, kSeedWidth), track, 0.0, {},
                          0.0);
    const double time = 0.37;
    for (const double angle : {-1.2, 0.0, 0.4}) {
      const Vector3d point = wheel.centre(time) + 0.03 * wheel.radialDirection(angle);
      EXPECT_NEAR(wheel.angleOf(point, time), angle, 1e-12);
      EXPECT_NEAR(wheel.axisDistance(point, time), 0.03, 1e-12);
      const Vector3d expected =
          Vector3d(0.5, 0, 0) + settings.speed * 0.03 * wheel.motionDirection(angle);
      EXPECT_NEAR((wheel.pointVelocity(point, time) - expected).norm(), 0.0, 1e-12);
      // The motion direction is d(radial)/d(phi): a small turn moves the point along it.
      const Vector3d turned = wheel.centre(time) + 0.03 * wheel.radialDirection(angle + 1e-6);
      EXPECT_NEAR(((turned - point) / (0.03e-6) - wheel.motionDirection(angle)).norm(), 0.0, 1e-5);
    }
    const double pitch = 2.0 * std::numbers::pi / settings.cells;
    const double cell = wheel.nearestCellAngle(0.1, time);
    EXPECT_NEAR(std::remainder(cell - wheel.phase(time), pitch), 0.0, 1e-12);
    EXPECT_LE(std::abs(cell - 0.1), 0.5 * pitch);
  }
}

TEST(KinematicCompound, DragsARestingSphereAtItsOwnVelocity) {
  RigidWorld world(RigidWorldSettings{});
  const double plate_speed = 0.07; // m/s, the cell speed
  const KinematicHandle plate = world.addKinematicCompound(
      {{PartShape::Box, {0.05, 0.05, 0.002}, Vector3d::Zero(), Eigen::Quaterniond::Identity()}},
      Vector3d::Zero(), Eigen::Quaterniond::Identity(), {0.6, 0.5, 0.0});
  const double radius = 3.5e-3;
  const BodyHandle sphere =
      world.addSeed(sphereAt({0, 0, 0.002 + radius}, Vector3d::Zero(), radius));
  const double dt = 1e-4;
  for (int step = 1; step <= 2000; ++step) {
    world.moveKinematic(plate, Vector3d(plate_speed * step * dt, 0, 0),
                        Eigen::Quaterniond::Identity());
    world.step(dt);
  }
  // Sliding friction mu g = 0.25 x 9.81 m/s^2 brings it to the plate's speed in 30 ms; a
  // sphere rolls, so it ends at the plate's speed with the contact point at rest on it.
  const RigidBodyState state = world.state(sphere);
  // The lowest point moves at v + omega x (-r e_z), along x: v_x - omega_y r.
  const double contact_speed = state.velocity.x() - state.angular_velocity.y() * radius;
  EXPECT_NEAR(contact_speed, plate_speed, 0.02 * plate_speed);
  EXPECT_GT(state.velocity.x(), 0.2 * plate_speed) << "dragged along, not left behind";
  EXPECT_TRUE(world.touches(sphere, plate));
  world.setState(sphere, {{0, 0, 0.05}, Eigen::Quaterniond::Identity(), {}, {}});
  world.step(dt);
  EXPECT_FALSE(world.touches(sphere, plate));
}

TEST(CellWheel, ASphereInItsCellRidesWithTheWheelWhileTheGuardHoldsIt) {
  RigidWorld world(RigidWorldSettings{});
  MeteringWheelSettings settings;
  settings.rows_y = {0.0};
  settings.guard_end_angle = 0.0;
  const WheelTrack track{BeltMotion::from(0.0, {}), 0.0}; // the wheel's centre stays put
  const CellWheelGeometry geometry = cellWheelGeometry(settings, kSeedWidth);
  const CellWheel wheel(world, settings, geometry, track, 0.0, {0.6, 0.5, 0.0}, 0.0);
  const double radius = 0.5 * kSeedWidth;
  const double start_angle = wheel.nearestCellAngle(-std::numbers::pi / 3.0, 0.0);
  const Vector3d start = wheel.centre(0.0) + (geometry.guard_inner_radius - radius - 1e-4) *
                                                 wheel.radialDirection(start_angle);
  const BodyHandle seed = world.addSeed(sphereAt(start, wheel.pointVelocity(start, 0.0), radius));
  const double dt = 1e-4;
  const double ride = 0.4; // s: 48 degrees, the cell stays 12 degrees before the guard's end
  int touching_steps = 0;
  const int steps = static_cast<int>(std::round(ride / dt));
  for (int step = 1; step <= steps; ++step) {
    wheel.moveTo(world, step * dt);
    world.step(dt);
    touching_steps += wheel.touches(world, seed) ? 1 : 0;
  }
  const double angle = wheel.angleOf(world.state(seed).position, ride);
  // Its cell turned omega t; the sphere lies within the cell's play (half the opening less
  // the radius) of the cell's centreline, on the guard.
  const double cell_angle = start_angle + settings.speed * ride;
  const double play = (0.5 * geometry.cellOpening(geometry.guard_inner_radius - radius) - radius) /
                      (geometry.guard_inner_radius - radius);
  EXPECT_LE(std::abs(angle - cell_angle), play + 1e-3)
      << "angle " << angle << " cell " << cell_angle;
  EXPECT_NEAR(wheel.axisDistance(world.state(seed).position, ride),
              geometry.guard_inner_radius - radius, 1e-4);
  EXPECT_GT(touching_steps, 0.95 * steps) << "held by the guard and a fin";
}

} // namespace
} // namespace seedtwin::machines
