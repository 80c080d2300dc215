#pragma once
// The seed-metering cell wheel in kinematic mode: each cell passage releases one seed at
// the release point with the cell's velocity and the wheel's angular velocity.
//
// Geometry (tray frame, docs/architecture.md): x along the tray from its leading edge, so x
// points against belt travel; y across travel; z up from the soil surface. In this frame the
// wheel centre moves at +v_b along x. The wheel turns about the y axis; a cell at angle phi
// from bottom dead centre, counted in the sense of rotation, sits at s R (sin phi, 0,
// -cos phi) from the centre and moves at s omega R (cos phi, 0, sin phi), with s = +1 when
// the bottom of the wheel moves against the belt and -1 with it. At phi = 0 the cell velocity
// is horizontal: the paper's seed "leaves moving against the belt" at omega R = 0.07 m/s
// (20 r/min, 33.4 mm), so relative to the soil it moves at v_b + omega R, the paper's
// "relative throwing speed". Units SI.

#include "machines/belt_motion.h"
#include "machines/effects_settings.h"
#include "machines/metering_wheel_settings.h"

#include <Eigen/Core>
#include <random>
#include <vector>

namespace seedtwin::machines {

struct SeedRelease {
  int cell = 0;                                               // cell index, counting passages
  int row = 0;                                                // which row (wheel)
  double time = 0.0;                                          // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         // m, tray frame, at release
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         // m/s, tray frame
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero(); // rad/s
};

// Where the wheel centre is over the tray: x = travel(t) - travel(entry_time), so the
// leading edge (x = 0) passes under the centre at the entry time.
struct WheelTrack {
  BeltMotion belt;
  double entry_time = 0.0; // s
  double centreX(double time) const { return belt.travel(time) - belt.travel(entry_time); }
};

// +1 when the bottom of the wheel moves against the belt (the paper), -1 with it.
double releaseSense(const MeteringWheelSettings& wheel);

// Position of the release point relative to the wheel centre, and the cell's velocity
// relative to the tray (the tray's motion under the wheel included), at time t.
Eigen::Vector3d releaseOffset(const MeteringWheelSettings& wheel);
Eigen::Vector3d cellVelocity(const MeteringWheelSettings& wheel, const WheelTrack& track,
                             double time);

// Every release with time in [start, end), cell passages every 2 pi / (cells omega) from
// `start`, each row at the same instants (one shaft), ordered by time then row. Effects
// acting at release (time jitter, lateral velocity, extra spin) are drawn from `random` in
// that order, so the plan is reproducible from the seed.
std::vector<SeedRelease> planReleases(const MeteringWheelSettings& wheel, const WheelTrack& track,
                                      const EffectsSettings& effects, double start, double end,
                                      std::mt19937_64& random);

// The release of a seed of equivalent radius `seed_radius` that tips over the guard's end
// instead of leaving with its cell (wheel.kinematic_release: guard_edge_roll;
// machines/guard_edge_roll.h): `release` (a cell release of planReleases) becomes the
// departure from the edge, later, lower and further along the cell's path, with the rolled-off
// velocity relative to the guard (which moves with the wheel centre) and the rolling spin
// in place of the wheel's. Derived for a guard tangent at the release point; gravity's part
// normal to the guard is g cos(release angle).
void rollOverGuardEdge(SeedRelease& release, const MeteringWheelSettings& wheel,
                       const WheelTrack& track, double seed_radius, double gravity);

} // namespace seedtwin::machines
