#include "machines/metering_wheel.h"

#include "machines/guard_edge_roll.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seedtwin::machines {

double releaseSense(const MeteringWheelSettings& wheel) {
  return wheel.direction == ReleaseDirection::AgainstBelt ? 1.0 : -1.0;
}

Eigen::Vector3d releaseOffset(const MeteringWheelSettings& wheel) {
  const double sense = releaseSense(wheel);
  const double angle = wheel.release_angle;
  return {sense * wheel.radius * std::sin(angle), 0.0, -wheel.radius * std::cos(angle)};
}

Eigen::Vector3d cellVelocity(const MeteringWheelSettings& wheel, const WheelTrack& track,
                             double time) {
  const double sense = releaseSense(wheel);
  const double cell_speed = wheel.speed * wheel.radius;
  const double angle = wheel.release_angle;
  // The tray moves in -x under a fixed wheel: relative to the tray the wheel moves at +v(t).
  return {sense * cell_speed * std::cos(angle) + track.belt.speed(time), 0.0,
          sense * cell_speed * std::sin(angle)};
}

std::vector<SeedRelease> planReleases(const MeteringWheelSettings& wheel, const WheelTrack& track,
                                      const EffectsSettings& effects, double start, double end,
                                      std::mt19937_64& random) {
  const double cell_period = 2.0 * std::numbers::pi / (wheel.cells * wheel.speed);
  const double sense = releaseSense(wheel);
  // The wheel turns about y: omega = -s omega_wheel e_y makes the bottom move along +s x.
  const Eigen::Vector3d wheel_spin(0.0, -sense * wheel.speed, 0.0);
  std::normal_distribution<double> standard_normal(0.0, 1.0);

  std::vector<SeedRelease> releases;
  for (int cell = 0; start + cell * cell_period < end; ++cell) {
    const double nominal_time = start + cell * cell_period;
    for (int row = 0; row < static_cast<int>(wheel.rows_y.size()); ++row) {
      SeedRelease release;
      release.cell = cell;
      release.row = row;
      release.time = nominal_time;
      if (effects.release_jitter.enabled)
        release.time += effects.release_jitter.sd * standard_normal(random);
      release.position =
          releaseOffset(wheel) +
          Eigen::Vector3d(track.centreX(release.time), wheel.rows_y[row], wheel.centre_height);
      release.velocity = cellVelocity(wheel, track, release.time);
      if (effects.lateral_release_velocity.enabled)
        release.velocity.y() += effects.lateral_release_velocity.sd * standard_normal(random);
      release.angular_velocity = wheel_spin;
      if (effects.release_spin.enabled)
        release.angular_velocity.y() -= sense * effects.release_spin.rate;
      releases.push_back(release);
    }
  }
  return releases;
}

void rollOverGuardEdge(SeedRelease& release, const MeteringWheelSettings& wheel,
                       const WheelTrack& track, double seed_radius, double gravity) {
  const double sense = releaseSense(wheel);
  const double angle = wheel.release_angle;
  if (!(std::cos(angle) > 0.0))
    throw std::invalid_argument(
        "wheel.kinematic_release: guard_edge_roll needs the release point in the wheel's lower "
        "half, where the seed lies on the guard: set |wheel.release_angle_deg| below 90, or "
        "wheel.kinematic_release: cell");
  // The cell's direction of motion and the guard's normal towards the wheel centre.
  const Eigen::Vector3d tangent(sense * std::cos(angle), 0.0, sense * std::sin(angle));
  const Eigen::Vector3d normal(-sense * std::sin(angle), 0.0, std::cos(angle));
  const double cell_speed = wheel.speed * wheel.radius;
  const EdgeRollOff roll = rollOffEdge(cell_speed, seed_radius, gravity * std::cos(angle));
  const double theta = roll.departure_angle;
  const Eigen::Vector3d guard_velocity = release.velocity - cell_speed * tangent;
  const Eigen::Vector3d wheel_spin(0.0, -sense * wheel.speed, 0.0);
  const double departure_time = release.time + roll.time;
  release.position +=
      seed_radius * std::sin(theta) * tangent - seed_radius * (1.0 - std::cos(theta)) * normal +
      Eigen::Vector3d(track.centreX(departure_time) - track.centreX(release.time), 0.0, 0.0);
  release.velocity =
      guard_velocity + roll.speed * (std::cos(theta) * tangent - std::sin(theta) * normal);
  // Rolling over the edge: the seed's point on the edge is at rest relative to the guard.
  release.angular_velocity += (roll.speed / seed_radius) * normal.cross(tangent) - wheel_spin;
  release.time = departure_time;
}

} // namespace seedtwin::machines
