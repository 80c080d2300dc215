#pragma once
// The seed-metering (cell) wheel of the strip-width bench (paper section 5.4).
// Units SI: lengths m, angles rad, angular speed rad/s.

#include <numbers>
#include <vector>

namespace seedtwin::machines {

enum class WheelMode {
  Kinematic, // each cell passage spawns a seed at the release point with the cell's velocity
  Geometric  // the wheel is a kinematic Bullet body; release comes out of the contacts
};

// How the kinematic wheel releases a seed: with its cell's velocity and the wheel's spin at
// the release point (the definition), or rolled over the guard's end
// (machines/guard_edge_roll.h), which is how the geometric wheel's seeds leave.
enum class KinematicRelease { Cell, GuardEdgeRoll };

// Sense of the seed's horizontal release velocity relative to belt travel. The paper's
// "relative throwing speed" = belt speed + 0.07 m/s means the seed leaves moving against
// the belt; zero-relative-velocity planters release with it.
enum class ReleaseDirection { AgainstBelt, WithBelt };

// The cell wheel's solid geometry in geometric mode (machines/cell_wheel.h). The paper gives
// only the release radius and speed; these sizes are ours, chosen to hold the paper's
// soybeans (L x W x T about 7.4 x 7.1 x 6.6 mm, up to about 10 % larger) in 24 cells of a
// 33.4 mm wheel: the cells are 8.7 mm apart at the release radius, so the fins must be thin.
struct GeometricWheelSettings {
  double fin_thickness = 0.8e-3; // m, tangential thickness of the radial fins between cells
  double cell_width = 10.0e-3;   // m, axial width of a cell between the two side discs
  // Radial room between the pocket floor (hub) and a seed lying on the guard, so the seed
  // rides on the guard, not wedged between hub and guard.
  double radial_play = 1.0e-3;   // m
  double guard_gap = 0.5e-3;     // m, between the fin tips and the guard
  double guard_thickness = 1e-3; // m
  // A seed is put into its cell this far (in wheel angle) before the guard ends, at rest in
  // the cell, and rides the rest of the way under gravity.
  double spawn_lead = std::numbers::pi / 2.4; // rad (75 degrees)
  // Time step while a seed rides in a cell. A cell moves 7 um per 1e-4 s step; the flight
  // step suffices: 1e-4 s and 2.5e-5 s give mean release speeds within 0.1 % and vertical
  // release velocities within 2 % of each other (9 SN42 seeds at 0.5 m/s, docs/wheel.md), at
  // a quarter of the cost.
  double cell_step = 1.0e-4; // s
  // Seed-wheel and seed-guard contact. The paper does not give it; Boac et al. 2010 (Trans.
  // ASABE 53(4), single-sphere DEM soybean) used e 0.6, mu_s 0.30 and mu_r 0.05 for soybean on
  // steel (notes section 5). The belt's values (belt.seed_*) are a rubber belt's, whose rolling
  // friction 1.0 would keep a seed from turning in its cell at all.
  double seed_restitution = 0.6;       // 1
  double seed_friction = 0.30;         // 1
  double seed_rolling_friction = 0.05; // 1
};

struct MeteringWheelSettings {
  WheelMode mode = WheelMode::Kinematic;
  KinematicRelease kinematic_release = KinematicRelease::Cell;
  // 20 r/min and 0.07 m/s linear speed (paper 5.4) imply a 33.4 mm release radius.
  double radius = 0.0334;                              // m
  double speed = 20.0 * 2.0 * std::numbers::pi / 60.0; // rad/s (20 r/min)
  // The paper does not state the cell count. 24 cells give a theoretical spacing of
  // 60 v / (cells rpm) = 62.5 mm at 0.5 m/s, eight seeds per row on a 500 mm tray.
  int cells = 24;
  ReleaseDirection direction = ReleaseDirection::AgainstBelt;
  // The drop height of the bench is not stated (notes section 6); we release 100 mm above
  // the soil surface: centre at 100 mm + radius.
  double centre_height = 0.133; // m above the tray surface
  double release_angle = 0.0;   // rad from bottom dead centre
  double guard_end_angle = 0.0; // rad from bottom dead centre
  // Lateral positions of the row lines (one wheel per row), across travel. The paper's
  // Figure 18 shows two rows.
  std::vector<double> rows_y = {-0.1, 0.1}; // m
  GeometricWheelSettings geometric;
};

} // namespace seedtwin::machines
