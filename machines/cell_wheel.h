#pragma once
// The seed-metering cell wheel in geometric mode: the wheel and its guard as kinematic Bullet
// bodies, so a seed's release time, velocity and spin come out of its contacts.
//
// Geometry (tray frame of docs/architecture.md; angles phi from bottom dead centre, counted
// in the sense of rotation, as in machines/metering_wheel.h). A point at angle phi and
// distance r from the wheel axis sits at r (s sin phi, 0, -cos phi) from the centre, with
// s = +1 when the bottom of the wheel moves against the belt. The wheel turns at omega about
// -s e_y; its centre moves with the tray frame's WheelTrack at +v_b along x.
//
//   wheel (rotates): a hub (pocket floor, radius r_hub), two side discs (radius r_fin) and
//     `cells` radial fins (thickness t_fin, hub to r_fin) between the cells; cell j's
//     centreline is at angle phase(t) + 2 pi j / cells, phase(t) = release_angle + omega t,
//     so a cell passes the release angle at t = k 2 pi / (cells omega), the kinematic plan's
//     release times (machines/metering_wheel.h, planReleases from t = 0).
//   guard (does not rotate): an arc shell of inner radius r_guard and thickness t_guard over
//     the wheel's width, from (guard_end - spawn_lead - 15 deg) to guard_end, as flat
//     segments of 3 deg whose inner faces are tangent to the circle r_guard.
//   radii: r_guard = R + w/2 (w the variety's mean seed width), so a mean seed lying on the
//     guard with its width radial has its centre on the release radius R, where the
//     kinematic mode releases it; r_fin = r_guard - guard_gap; r_hub = R - w/2 - radial_play.
//
// The paper (section 5.4) gives only R = 33.4 mm and 20 r/min; every other size is ours
// (machines/metering_wheel_settings.h, GeometricWheelSettings). Units SI.

#include "machines/metering_wheel.h"
#include "machines/rigid_world.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace seedtwin::machines {

struct CellWheelGeometry {
  double release_radius = 0.0;      // R, m
  double hub_radius = 0.0;          // m, the cells' floor
  double fin_tip_radius = 0.0;      // m, also the side discs' radius
  double guard_inner_radius = 0.0;  // m
  double guard_outer_radius = 0.0;  // m
  double fin_thickness = 0.0;       // m
  double cell_width = 0.0;          // m, axial
  double side_disc_thickness = 0.0; // m
  double guard_start_angle = 0.0;   // rad from bottom dead centre
  double guard_end_angle = 0.0;     // rad from bottom dead centre
  int cells = 0;

  // Tangential room between two fins at distance r from the axis, m.
  double cellOpening(double radius) const;
};

// The radii for seeds of mean width `seed_width` (m). Throws std::invalid_argument naming
// the wheel key to change when the cells cannot exist (hub radius <= 0, fins overlapping).
CellWheelGeometry cellWheelGeometry(const MeteringWheelSettings& wheel, double seed_width);

// One wheel and its guard in a RigidWorld, over the row line y = row_y.
class CellWheel {
public:
  CellWheel(RigidWorld& world, const MeteringWheelSettings& wheel,
            const CellWheelGeometry& geometry, const WheelTrack& track, double row_y,
            const BulletMaterial& material, double time);

  // Poses the wheel and guard for the end of the step that ends at `time`.
  void moveTo(RigidWorld& world, double time) const;

  Eigen::Vector3d centre(double time) const; // m, tray frame
  double phase(double time) const;           // rad, angle of cell 0's centreline
  // The centreline angle of the cell nearest `angle` at `time`, rad.
  double nearestCellAngle(double angle, double time) const;
  // Angle from bottom dead centre (sense of rotation) and distance from the axis of a point.
  double angleOf(const Eigen::Vector3d& point, double time) const;
  double axisDistance(const Eigen::Vector3d& point, double time) const;
  // Unit vectors at angle phi: away from the axis, and the direction a wheel point moves.
  Eigen::Vector3d radialDirection(double angle) const;
  Eigen::Vector3d motionDirection(double angle) const;
  Eigen::Vector3d angularVelocity() const; // rad/s
  // Velocity of a point carried by the wheel, relative to the tray, m/s.
  Eigen::Vector3d pointVelocity(const Eigen::Vector3d& point, double time) const;
  // The wheel or the guard touched the seed in the last step.
  bool touches(const RigidWorld& world, BodyHandle seed) const;

  const CellWheelGeometry& geometry() const { return geometry_; }

private:
  Eigen::Quaterniond wheelOrientation(double time) const;

  MeteringWheelSettings wheel_;
  CellWheelGeometry geometry_;
  WheelTrack track_;
  double row_y_ = 0.0;
  double sense_ = 1.0;
  KinematicHandle wheel_body_ = -1;
  KinematicHandle guard_body_ = -1;
};

} // namespace seedtwin::machines
