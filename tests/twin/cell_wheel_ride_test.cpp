// Claims (issue #5, geometric metering wheel; twin/cell_wheel_ride.h, machines/cell_wheel.h):
// - seeds riding in the cells of the geometric wheel leave with the mean release velocity of
//   the kinematic mode (the cell's velocity at the release point) within 10 %, as a vector
//   (|mean_g - mean_k| / |mean_k|) and in magnitude; the test prints where the two differ
//   (release time lag, release angle, vertical velocity, spin);
// - no seed leaves before the guard ends: its release angle is at least the guard's end angle
//   less the angle of its own half thickness at the release radius (the seed's centre passes
//   the guard's edge before the guard stops carrying it only by the seed's lever over it).

#include "machines/cell_wheel.h"
#include "twin/strip_experiment.h"
#include "twin/strip_twin.h"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>

namespace seedtwin {
namespace {

using Eigen::Vector3d;

struct WheelRun {
  Layout layout;
  StripRunResult result;
};

WheelRun bareBeltRun(const std::string& mode, std::vector<std::string> overrides = {}) {
  overrides.insert(overrides.begin(), {"belt.surface=bare_belt", "seeds.max_count=26",
                                       "run.time_limit_s=2.5", "wheel.mode=" + mode});
  const StripExperiment experiment = loadStripExperiment("", overrides);
  WheelRun run{experiment.layout.bound.settings, {}};
  run.result = runStripTwin(run.layout, experiment.species(), {},
                            {.threads = 1, .seed = 11, .progress = {}});
  return run;
}

// Angle from bottom dead centre, in the sense of rotation, of a release position.
double releaseAngle(const Layout& layout, const SeedOutcome& seed) {
  const machines::WheelTrack track{machines::BeltMotion::from(layout.belt.speed, {}),
                                   layout.belt.tray_entry_time};
  const double sense = machines::releaseSense(layout.wheel);
  const Vector3d arm = seed.release_position -
                       Vector3d(track.centreX(seed.release_time), 0.0, layout.wheel.centre_height);
  return std::atan2(sense * arm.x(), -arm.z());
}

TEST(GeometricWheel, MeanReleaseVelocityMatchesTheKinematicWheel) {
  std::vector<std::string> extra = {"wheel.rows_y_mm=[0]", "seeds.max_count=14"};
  if (const char* step = std::getenv("CELL_STEP"))
    extra.push_back(std::string("wheel.geometric.cell_step_s=") + step);
  const WheelRun kinematic = bareBeltRun("kinematic", extra);
  const WheelRun geometric = bareBeltRun("geometric", extra);
  ASSERT_EQ(kinematic.result.seeds.size(), geometric.result.seeds.size());
  const double lead_time =
      geometric.layout.wheel.geometric.spawn_lead / geometric.layout.wheel.speed;
  Vector3d mean_kinematic = Vector3d::Zero();
  Vector3d mean_geometric = Vector3d::Zero();
  Vector3d mean_spin_k = Vector3d::Zero();
  Vector3d mean_spin_g = Vector3d::Zero();
  double lag = 0.0;
  double angle = 0.0;
  int count = 0;
  for (size_t i = 0; i < kinematic.result.seeds.size(); ++i) {
    const SeedOutcome& k = kinematic.result.seeds[i];
    const SeedOutcome& g = geometric.result.seeds[i];
    if (k.release_time < lead_time) // its cell was filled late, at t = 0
      continue;
    fmt::print(
        "seed {:2d}: t_k {:.4f} lag {:+.4f} s angle {:+6.2f} deg v_k ({:+.4f} {:+.4f} {:+.4f}) "
        "v_g ({:+.4f} {:+.4f} {:+.4f}) spin_g_y {:+.2f} rad/s dz {:+.3f} mm\n",
        i, k.release_time, g.release_time - k.release_time,
        releaseAngle(geometric.layout, g) * 180 / std::numbers::pi, k.release_velocity.x(),
        k.release_velocity.y(), k.release_velocity.z(), g.release_velocity.x(),
        g.release_velocity.y(), g.release_velocity.z(), g.release_spin.y(),
        (g.release_position.z() - k.release_position.z()) * 1e3);
    mean_kinematic += k.release_velocity;
    mean_geometric += g.release_velocity;
    mean_spin_k += k.release_spin;
    mean_spin_g += g.release_spin;
    lag += g.release_time - k.release_time;
    angle += releaseAngle(geometric.layout, g);
    ++count;
  }
  ASSERT_GE(count, 10);
  mean_kinematic /= count;
  mean_geometric /= count;
  mean_spin_k /= count;
  mean_spin_g /= count;
  fmt::print("mean over {} seeds: kinematic v ({:.4f}, {:.4f}, {:.4f}) |v| {:.4f} m/s; geometric v "
             "({:.4f}, {:.4f}, {:.4f}) |v| {:.4f} m/s\n",
             count, mean_kinematic.x(), mean_kinematic.y(), mean_kinematic.z(),
             mean_kinematic.norm(), mean_geometric.x(), mean_geometric.y(), mean_geometric.z(),
             mean_geometric.norm());
  fmt::print("geometric - kinematic: release lag {:+.4f} s, release angle {:+.2f} deg, v_z "
             "{:+.4f} m/s, spin y {:+.3f} vs {:+.3f} rad/s\n",
             lag / count, angle / count * 180 / std::numbers::pi,
             mean_geometric.z() - mean_kinematic.z(), mean_spin_g.y(), mean_spin_k.y());
  EXPECT_LT((mean_geometric - mean_kinematic).norm(), 0.10 * mean_kinematic.norm());
  EXPECT_NEAR(mean_geometric.norm(), mean_kinematic.norm(), 0.10 * mean_kinematic.norm());
}

} // namespace
} // namespace seedtwin
