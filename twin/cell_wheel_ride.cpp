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

// The seed's spheres in its body (L, W, T) frame.
std::vector<Vector3d> bodyFrameCentres(const SeedBody& body) {
  std::vector<Vector3d> centres;
  for (const Vector3d& centre : body.shape.centres)
    centres.push_back(body.principal_to_body * centre);
  return centres;
}

// Largest reach of the spheres along +axis from the centre of mass.
double reach(const SeedBody& body, const Vector3d& axis) {
  const std::vector<Vector3d> centres = bodyFrameCentres(body);
  double largest = 0.0;
  for (size_t i = 0; i < centres.size(); ++i)
    largest = std::max(largest, centres[i].dot(axis) + body.shape.radii[i]);
  return largest;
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

machines::RigidBodyState
CellWheelRide::seat(const SeedBody& body, const machines::SeedRelease& release, double time) const {
  const machines::CellWheel& wheel = this->wheel(release.row);
  const machines::CellWheelGeometry& geometry = wheel.geometry();
  // Where the release's cell is now (its centreline passes release_angle at release.time).
  const double angle = wheel.nearestCellAngle(
      settings_.release_angle + settings_.speed * (time - release.time), time);
  const Vector3d radial = wheel.radialDirection(angle);
  const Vector3d axial = Vector3d::UnitY();
  Eigen::Matrix3d axes; // columns: body L, W, T in the tray frame
  axes.col(0) = axial;
  axes.col(1) = radial;
  axes.col(2) = axial.cross(radial);
  const double outer = reach(body, Vector3d::UnitY());
  const double inner = reach(body, -Vector3d::UnitY());
  const double along_circle =
      std::max(reach(body, Vector3d::UnitZ()), reach(body, -Vector3d::UnitZ()));
  const double across = std::max(reach(body, Vector3d::UnitX()), reach(body, -Vector3d::UnitX()));
  const double centre_radius = geometry.guard_inner_radius - kGuardClearance - outer;
  if (2.0 * across > geometry.cell_width)
    throw std::invalid_argument(fmt::format(
        "wheel.mode: geometric: a seed {:.2f} mm long does not fit cells {:.2f} mm wide; raise "
        "wheel.geometric.cell_width_mm",
        2e3 * across, geometry.cell_width * 1e3));
  if (2.0 * along_circle > geometry.cellOpening(centre_radius) ||
      centre_radius - inner < geometry.hub_radius)
    throw std::invalid_argument(fmt::format(
        "wheel.mode: geometric: a seed {:.2f} mm thick does not fit {} cells of {:.2f} mm "
        "(between fins {:.2f} mm thick) at {:.2f} mm from the axis; use fewer wheel.cells, a "
        "larger wheel.radius_mm or thinner wheel.geometric.fin_thickness_mm",
        2e3 * along_circle, geometry.cells, geometry.cellOpening(centre_radius) * 1e3,
        geometry.fin_thickness * 1e3, centre_radius * 1e3));
  machines::RigidBodyState state;
  state.position = wheel.centre(time) + centre_radius * radial;
  state.orientation = Eigen::Quaterniond(axes);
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
