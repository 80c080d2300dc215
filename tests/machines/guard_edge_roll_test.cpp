// Claims (machines/guard_edge_roll.h): a sphere rolling without slip over a sharp edge leaves
// it where the normal force vanishes, cos theta_d = (10 + 7 v0^2 / (g r)) / 17, with the speed
// energy gives; the time over the edge is that of the equation of motion; a cell release
// turned into such a departure keeps rolling contact with the guard, leaves below and ahead
// of the release point, and mirrors with the wheel's sense.

#include "machines/guard_edge_roll.h"
#include "machines/metering_wheel.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace seedtwin::machines {
namespace {

constexpr double kGravity = 9.81;
constexpr double kRadius = 3.5e-3; // m, about an SN42 seed's equivalent radius

TEST(GuardEdgeRoll, FromAlmostRestLeavesAtTheClassicAngle) {
  const EdgeRollOff roll = rollOffEdge(1e-9, kRadius, kGravity);
  EXPECT_NEAR(std::cos(roll.departure_angle), 10.0 / 17.0, 1e-12);
  EXPECT_NEAR(roll.speed * roll.speed, 10.0 / 17.0 * kGravity * kRadius, 1e-12);
}

TEST(GuardEdgeRoll, EnergyAndVanishingNormalForceHoldAtDeparture) {
  for (const double approach : {0.02, 0.07, 0.15}) {
    const EdgeRollOff roll = rollOffEdge(approach, kRadius, kGravity);
    const double drop = kRadius * (1.0 - std::cos(roll.departure_angle));
    // Rolling sphere: kinetic energy 7/10 m v^2.
    EXPECT_NEAR(0.7 * (roll.speed * roll.speed - approach * approach), kGravity * drop,
                1e-12 * kGravity * kRadius)
        << approach;
    EXPECT_NEAR(kGravity * std::cos(roll.departure_angle), roll.speed * roll.speed / kRadius,
                1e-12 * kGravity)
        << approach;
  }
}

TEST(GuardEdgeRoll, AFastSeedLeavesAtOnce) {
  const double approach = 1.01 * std::sqrt(kGravity * kRadius);
  const EdgeRollOff roll = rollOffEdge(approach, kRadius, kGravity);
  EXPECT_EQ(roll.departure_angle, 0.0);
  EXPECT_DOUBLE_EQ(roll.speed, approach);
  EXPECT_EQ(roll.time, 0.0);
}

// The time over the edge from the equation of motion, r theta'' = (5/7) g sin theta, by RK4.
TEST(GuardEdgeRoll, TimeOverTheEdgeIsThatOfTheEquationOfMotion) {
  const double approach = 0.07;
  const EdgeRollOff roll = rollOffEdge(approach, kRadius, kGravity);
  double theta = 0.0;
  double rate = approach / kRadius;
  double time = 0.0;
  const double step = 1e-6;
  const auto acceleration = [](double angle) {
    return 5.0 / 7.0 * kGravity * std::sin(angle) / kRadius;
  };
  while (theta < roll.departure_angle) {
    const double k1_theta = rate, k1_rate = acceleration(theta);
    const double k2_theta = rate + 0.5 * step * k1_rate,
                 k2_rate = acceleration(theta + 0.5 * step * k1_theta);
    const double k3_theta = rate + 0.5 * step * k2_rate,
                 k3_rate = acceleration(theta + 0.5 * step * k2_theta);
    const double k4_theta = rate + step * k3_rate, k4_rate = acceleration(theta + step * k3_theta);
    const double next = theta + step / 6.0 * (k1_theta + 2 * k2_theta + 2 * k3_theta + k4_theta);
    if (next >= roll.departure_angle) {
      time += step * (roll.departure_angle - theta) / (next - theta);
      break;
    }
    rate += step / 6.0 * (k1_rate + 2 * k2_rate + 2 * k3_rate + k4_rate);
    theta = next;
    time += step;
  }
  EXPECT_NEAR(roll.time, time, 2e-6);
  EXPECT_NEAR(rate * kRadius, roll.speed, 1e-4);
}

TEST(GuardEdgeRoll, ACellReleaseBecomesARollingDepartureBelowAndAhead) {
  MeteringWheelSettings wheel; // the paper's: 33.4 mm, 20 r/min, bottom dead centre
  const WheelTrack track{BeltMotion{0.5, 0.0, 0.0}, 0.2};
  for (const ReleaseDirection direction :
       {ReleaseDirection::AgainstBelt, ReleaseDirection::WithBelt}) {
    wheel.direction = direction;
    const double sense = releaseSense(wheel);
    SeedRelease release;
    release.time = 1.0;
    release.position = Eigen::Vector3d(0.1, 0.0, 0.1);
    release.velocity = cellVelocity(wheel, track, release.time);
    release.angular_velocity = Eigen::Vector3d(0.0, -sense * wheel.speed, 0.0);
    const SeedRelease cell = release;
    rollOverGuardEdge(release, wheel, track, kRadius, kGravity);
    const EdgeRollOff roll = rollOffEdge(wheel.speed * wheel.radius, kRadius, kGravity);

    EXPECT_DOUBLE_EQ(release.time, cell.time + roll.time);
    EXPECT_NEAR(cell.position.z() - release.position.z(),
                kRadius * (1.0 - std::cos(roll.departure_angle)), 1e-15);
    // Ahead of the cell's release point along its motion, plus the wheel centre's travel.
    EXPECT_NEAR(sense * (release.position.x() - cell.position.x() - 0.5 * roll.time),
                kRadius * std::sin(roll.departure_angle), 1e-15);
    // Relative to the guard (moving at the belt speed) the seed has the rolled-off speed,
    // falling, and its point on the edge (at -r along the edge-to-centre line) is at rest.
    const Eigen::Vector3d relative = release.velocity - Eigen::Vector3d(0.5, 0.0, 0.0);
    EXPECT_NEAR(relative.norm(), roll.speed, 1e-15);
    EXPECT_LT(relative.z(), 0.0);
    EXPECT_GT(sense * relative.x(), wheel.speed * wheel.radius) << "faster than its cell";
    const Eigen::Vector3d edge_to_centre(sense * std::sin(roll.departure_angle), 0.0,
                                         std::cos(roll.departure_angle));
    const Eigen::Vector3d contact =
        relative + release.angular_velocity.cross(-kRadius * edge_to_centre);
    EXPECT_LT(contact.norm(), 1e-15);
  }
  // Above the wheel's axis the seed does not lie on the guard: refused, naming the keys.
  wheel.release_angle = 2.0;
  SeedRelease high;
  try {
    rollOverGuardEdge(high, wheel, track, kRadius, kGravity);
    ADD_FAILURE() << "a release angle of 2 rad was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("wheel.release_angle_deg"), std::string::npos);
  }
}

} // namespace
} // namespace seedtwin::machines
