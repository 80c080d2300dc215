#include "machines/cell_wheel.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace seedtwin::machines {

namespace {

constexpr double kSideDiscThickness = 1.0e-3;                      // m
constexpr double kGuardSegment = 3.0 * std::numbers::pi / 180.0;   // rad
constexpr double kGuardUpstream = 15.0 * std::numbers::pi / 180.0; // rad beyond the spawn angle
constexpr double kFinRootOverlap = 0.5e-3; // m, fins reach into the hub (no gap at the root)

// The rotation about y that turns a part's local z axis to point away from the axis at angle
// phi, its local x along the circle: R_y(gamma) e_z = (sin gamma, 0, cos gamma).
Eigen::Quaterniond radialPose(double angle, double sense) {
  const double gamma = std::atan2(sense * std::sin(angle), -std::cos(angle));
  return Eigen::Quaterniond(Eigen::AngleAxisd(gamma, Eigen::Vector3d::UnitY()));
}

} // namespace

double CellWheelGeometry::cellOpening(double radius) const {
  return 2.0 * std::numbers::pi * radius / cells - fin_thickness;
}

CellWheelGeometry cellWheelGeometry(const MeteringWheelSettings& wheel, double seed_width) {
  const GeometricWheelSettings& settings = wheel.geometric;
  CellWheelGeometry geometry;
  geometry.release_radius = wheel.radius;
  geometry.guard_inner_radius = wheel.radius + 0.5 * seed_width;
  geometry.guard_outer_radius = geometry.guard_inner_radius + settings.guard_thickness;
  geometry.fin_tip_radius = geometry.guard_inner_radius - settings.guard_gap;
  geometry.hub_radius = wheel.radius - 0.5 * seed_width - settings.radial_play;
  geometry.fin_thickness = settings.fin_thickness;
  geometry.cell_width = settings.cell_width;
  geometry.side_disc_thickness = kSideDiscThickness;
  geometry.guard_end_angle = wheel.guard_end_angle;
  geometry.guard_start_angle = wheel.guard_end_angle - settings.spawn_lead - kGuardUpstream;
  geometry.cells = wheel.cells;
  if (geometry.hub_radius <= 0.0)
    throw std::invalid_argument(
        "wheel.mode: geometric: the cells would reach the wheel axis (radius " +
        std::to_string(wheel.radius * 1e3) + " mm for seeds " + std::to_string(seed_width * 1e3) +
        " mm wide); raise wheel.radius_mm or lower wheel.geometric.radial_play_mm");
  if (geometry.cellOpening(geometry.hub_radius) <= 0.0)
    throw std::invalid_argument("wheel.mode: geometric: " + std::to_string(wheel.cells) +
                                " fins overlap at the cell floor; use fewer wheel.cells or "
                                "thinner wheel.geometric.fin_thickness_mm");
  return geometry;
}

CellWheel::CellWheel(RigidWorld& world, const MeteringWheelSettings& wheel,
                     const CellWheelGeometry& geometry, const WheelTrack& track, double row_y,
                     const BulletMaterial& material, double time)
    : wheel_(wheel), geometry_(geometry), track_(track), row_y_(row_y),
      sense_(releaseSense(wheel)) {
  const CellWheelGeometry& g = geometry_;
  const double half_width = 0.5 * g.cell_width;
  std::vector<CompoundPart> wheel_parts;
  // Hub and side discs reach over the full width, so a seed cannot leave a cell sideways.
  wheel_parts.push_back({PartShape::CylinderY,
                         {g.hub_radius, half_width + g.side_disc_thickness, g.hub_radius},
                         Eigen::Vector3d::Zero(),
                         Eigen::Quaterniond::Identity()});
  for (const double side : {-1.0, 1.0})
    wheel_parts.push_back({PartShape::CylinderY,
                           {g.fin_tip_radius, 0.5 * g.side_disc_thickness, g.fin_tip_radius},
                           {0.0, side * (half_width + 0.5 * g.side_disc_thickness), 0.0},
                           Eigen::Quaterniond::Identity()});
  // Fin j lies between cells j and j + 1 (cell j's centreline at 2 pi j / cells).
  const double fin_root = g.hub_radius - kFinRootOverlap;
  for (int fin = 0; fin < g.cells; ++fin) {
    const double angle = 2.0 * std::numbers::pi * (fin + 0.5) / g.cells;
    const Eigen::Vector3d radial = radialDirection(angle);
    wheel_parts.push_back({PartShape::Box,
                           {0.5 * g.fin_thickness, half_width, 0.5 * (g.fin_tip_radius - fin_root)},
                           0.5 * (g.fin_tip_radius + fin_root) * radial,
                           radialPose(angle, sense_)});
  }
  std::vector<CompoundPart> guard_parts;
  const int segments =
      static_cast<int>(std::ceil((g.guard_end_angle - g.guard_start_angle) / kGuardSegment));
  for (int segment = 0; segment < segments; ++segment) {
    // Counted back from the guard's end, so the last segment's edge lies exactly there.
    const double angle = g.guard_end_angle - (segment + 0.5) * kGuardSegment;
    const double thickness = g.guard_outer_radius - g.guard_inner_radius;
    guard_parts.push_back({PartShape::Box,
                           {g.guard_inner_radius * std::tan(0.5 * kGuardSegment),
                            half_width + g.side_disc_thickness, 0.5 * thickness},
                           (g.guard_inner_radius + 0.5 * thickness) * radialDirection(angle),
                           radialPose(angle, sense_)});
  }
  wheel_body_ =
      world.addKinematicCompound(wheel_parts, centre(time), wheelOrientation(time), material);
  guard_body_ = world.addKinematicCompound(guard_parts, centre(time),
                                           Eigen::Quaterniond::Identity(), material);
}

void CellWheel::moveTo(RigidWorld& world, double time) const {
  world.moveKinematic(wheel_body_, centre(time), wheelOrientation(time));
  world.moveKinematic(guard_body_, centre(time), Eigen::Quaterniond::Identity());
}

Eigen::Vector3d CellWheel::centre(double time) const {
  return {track_.centreX(time), row_y_, wheel_.centre_height};
}

double CellWheel::phase(double time) const {
  return wheel_.release_angle + wheel_.speed * time;
}

// The rotation by phase(t) about -s e_y: it takes a wheel-frame point at angle phi (the cells
// and fins are laid out from angle 0) to angle phi + phase(t) in the tray frame.
Eigen::Quaterniond CellWheel::wheelOrientation(double time) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-sense_ * phase(time), Eigen::Vector3d::UnitY()));
}

double CellWheel::nearestCellAngle(double angle, double time) const {
  const double pitch = 2.0 * std::numbers::pi / geometry_.cells;
  const double offset = phase(time);
  return offset + std::round((angle - offset) / pitch) * pitch;
}

double CellWheel::angleOf(const Eigen::Vector3d& point, double time) const {
  const Eigen::Vector3d arm = point - centre(time);
  return std::atan2(sense_ * arm.x(), -arm.z());
}

double CellWheel::axisDistance(const Eigen::Vector3d& point, double time) const {
  const Eigen::Vector3d arm = point - centre(time);
  return std::hypot(arm.x(), arm.z());
}

Eigen::Vector3d CellWheel::radialDirection(double angle) const {
  return {sense_ * std::sin(angle), 0.0, -std::cos(angle)};
}

Eigen::Vector3d CellWheel::motionDirection(double angle) const {
  return {sense_ * std::cos(angle), 0.0, std::sin(angle)};
}

Eigen::Vector3d CellWheel::angularVelocity() const {
  return {0.0, -sense_ * wheel_.speed, 0.0};
}

Eigen::Vector3d CellWheel::pointVelocity(const Eigen::Vector3d& point, double time) const {
  const Eigen::Vector3d centre_velocity(track_.belt.speed(time), 0.0, 0.0);
  return centre_velocity + angularVelocity().cross(point - centre(time));
}

bool CellWheel::touches(const RigidWorld& world, BodyHandle seed) const {
  return world.touches(seed, wheel_body_) || world.touches(seed, guard_body_);
}

} // namespace seedtwin::machines
