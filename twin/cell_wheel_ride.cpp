#include "twin/cell_wheel_ride.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>

namespace seedtwin {

namespace {

using Eigen::Vector3d;

constexpr double kGuardClearance = 1.0e-4; // m, seed's outer side to the guard when put in
constexpr double kSeatMargin = 3.0e-4;     // m, room left in a cell beside the seed's pose
constexpr double kYawStep = 0.5 * std::numbers::pi / 180.0;     // rad
constexpr double kLargestYaw = 45.0 * std::numbers::pi / 180.0; // rad

// Largest reach of the seed's spheres along +axis from its centre of mass, with the body
// (L, W, T) frame turned by `pose` within its seat frame.
double reach(const SeedBody& body, const Eigen::Matrix3d& pose, const Vector3d& axis) {
  double largest = 0.0;
  for (size_t i = 0; i < body.shape.centres.size(); ++i)
    largest =
        std::max(largest, (pose * (body.principal_to_body * body.shape.centres[i])).dot(axis) +
                              body.shape.radii[i]);
  return largest;
}

// The seed's extents in its seat frame (x along the wheel axis, y radial, z along the circle).
struct SeatExtents {
  double outer = 0.0;        // m, towards the guard
  double inner = 0.0;        // m, towards the hub
  double along_circle = 0.0; // m, the larger half extent along the circle
  double across = 0.0;       // m, the larger half extent along the wheel axis
};

SeatExtents seatExtents(const SeedBody& body, const Eigen::Matrix3d& pose) {
  return {reach(body, pose, Vector3d::UnitY()), reach(body, pose, -Vector3d::UnitY()),
          std::max(reach(body, pose, Vector3d::UnitZ()), reach(body, pose, -Vector3d::UnitZ())),
          std::max(reach(body, pose, Vector3d::UnitX()), reach(body, pose, -Vector3d::UnitX()))};
}

// Turned by `yaw` about the radial (W) axis, and half a turn more when `flipped`.
Eigen::Matrix3d seatPose(double yaw, bool flipped) {
  return Eigen::AngleAxisd(yaw + (flipped ? std::numbers::pi : 0.0), Vector3d::UnitY())
      .toRotationMatrix();
}

double boundingRadius(const SeedBody& body) {
  double largest = 0.0;
  for (size_t i = 0; i < body.shape.centres.size(); ++i)
    largest = std::max(largest, body.shape.centres[i].norm() + body.shape.radii[i]);
  return largest;
}

} // namespace

CellWheelRide::CellWheelRide(machines::RigidWorld& world,
                             const machines::MeteringWheelSettings& wheel,
                             const machines::WheelTrack& track, double seed_width,
                             const machines::BulletMaterial& material)
    : settings_(wheel) {
  const machines::CellWheelGeometry geometry = machines::cellWheelGeometry(wheel, seed_width);
  for (const double row_y : wheel.rows_y)
    wheels_.emplace_back(world, wheel, geometry, track, row_y, material, 0.0);
}

double CellWheelRide::entryTime(const machines::SeedRelease& release) const {
  const double entry_angle = settings_.guard_end_angle - settings_.geometric.spawn_lead;
  return release.time - (settings_.release_angle - entry_angle) / settings_.speed;
}

machines::RigidBodyState CellWheelRide::seat(const SeedBody& body,
                                             const machines::SeedRelease& release,
                                             const Eigen::Quaterniond& planned_orientation,
                                             double time) const {
  const machines::CellWheel& wheel = this->wheel(release.row);
  const machines::CellWheelGeometry& geometry = wheel.geometry();
  // Where the release's cell is now (its centreline passes release_angle at release.time).
  const double angle = wheel.nearestCellAngle(
      settings_.release_angle + settings_.speed * (time - release.time), time);
  const Vector3d radial = wheel.radialDirection(angle);
  const Vector3d axial = Vector3d::UnitY();
  Eigen::Matrix3d seat; // columns: the seat frame's axes in the tray frame
  seat.col(0) = axial;
  seat.col(1) = radial;
  seat.col(2) = axial.cross(radial);
  const auto fits = [&](const SeatExtents& extents) {
    const double centre_radius = geometry.guard_inner_radius - kGuardClearance - extents.outer;
    return 2.0 * extents.across + kSeatMargin <= geometry.cell_width &&
           2.0 * extents.along_circle + kSeatMargin <= geometry.cellOpening(centre_radius) &&
           centre_radius - extents.inner >= geometry.hub_radius;
  };
  const SeatExtents straight = seatExtents(body, seatPose(0.0, false));
  if (!fits(straight))
    throw std::invalid_argument(fmt::format(
        "wheel.mode: geometric: a seed of {:.2f} x {:.2f} mm (length x thickness) does not fit "
        "{} cells {:.2f} mm wide with {:.2f} mm between fins {:.2f} mm thick at the release "
        "radius; use fewer wheel.cells, a larger wheel.radius_mm, a wider "
        "wheel.geometric.cell_width_mm or thinner wheel.geometric.fin_thickness_mm",
        2e3 * straight.across, 2e3 * straight.along_circle, geometry.cells,
        geometry.cell_width * 1e3, geometry.cellOpening(geometry.release_radius) * 1e3,
        geometry.fin_thickness * 1e3));
  // The seed lies in no particular pose among those that fit: its L axis turned about W by a
  // yaw up to the largest that fits, end for end or not. Both come from the plan's uniform
  // random orientation q (so no random stream is added): the z component of q e_L is uniform
  // on [-1, 1] (Archimedes) and sets the yaw's share, the sign of its x component the flip.
  double largest_yaw = 0.0;
  while (largest_yaw < kLargestYaw &&
         fits(seatExtents(body, seatPose(largest_yaw + kYawStep, false))))
    largest_yaw += kYawStep;
  const Vector3d drawn = planned_orientation * Vector3d::UnitX();
  const Eigen::Matrix3d pose = seatPose(drawn.z() * largest_yaw, drawn.x() < 0.0);
  const SeatExtents extents = seatExtents(body, pose);
  const double centre_radius = geometry.guard_inner_radius - kGuardClearance - extents.outer;
  machines::RigidBodyState state;
  state.position = wheel.centre(time) + centre_radius * radial;
  state.orientation = Eigen::Quaterniond(seat * pose);
  state.velocity = wheel.pointVelocity(state.position, time);
  state.angular_velocity = wheel.angularVelocity();
  return state;
}

void CellWheelRide::moveTo(machines::RigidWorld& world, double time) const {
  for (const machines::CellWheel& wheel : wheels_)
    wheel.moveTo(world, time);
}

std::optional<CellRelease> CellWheelRide::follow(const machines::RigidWorld& world,
                                                 machines::BodyHandle seed, const SeedBody& body,
                                                 int row, CellRide& ride, double time) const {
  const machines::CellWheel& wheel = this->wheel(row);
  const machines::RigidBodyState state = world.state(seed);
  if (wheel.touches(world, seed)) {
    ride.leaving.reset();
  } else if (!ride.leaving) {
    ride.leaving = state;
    ride.leaving_time = time;
  }
  const bool clear = wheel.axisDistance(state.position, time) - boundingRadius(body) >
                     wheel.geometry().guard_outer_radius;
  if (clear) // touching nothing, so the spell has begun
    return CellRelease{ride.leaving_time, *ride.leaving};
  if (wheel.angleOf(state.position, time) > settings_.guard_end_angle + 0.5 * std::numbers::pi)
    throw std::runtime_error(fmt::format(
        "a seed is still in its cell {:.0f} degrees past the guard's end at t = {:.4f} s: it "
        "is stuck; check wheel.geometric (cell size, radial play) against the seed's size",
        (wheel.angleOf(state.position, time) - settings_.guard_end_angle) * 180.0 /
            std::numbers::pi,
        time));
  return std::nullopt;
}

} // namespace seedtwin
