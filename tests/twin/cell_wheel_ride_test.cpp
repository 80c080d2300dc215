// Claims (issue #5, geometric metering wheel; twin/cell_wheel_ride.h, machines/cell_wheel.h),
// on the bare belt (Bullet only), SN42, one row, 20 r/min, 33.4 mm:
// - seeds riding in the cells of the geometric wheel leave with the kinematic mode's mean
//   release speed |v| and mean horizontal release velocity within 10 %;
// - the two differ in the vertical: the geometric seed is carried past bottom dead centre by
//   the guard's edge and tips over it, so it leaves below the kinematic release point and
//   already falling, but never faster than free fall from the kinematic release point
//   (0 > v_z >= -sqrt(2 g dz): the fins move horizontally there and do no work downwards);
//   at the paper's fastest belt (1.5 m/s) the whole vector then agrees within 10 %;
// - no seed leaves before the guard ends: its centre's angle at release is at least the
//   guard's end angle (less 0.3 degrees: the guard edge's 0.05 mm rounding and the clump's
//   uneven underside can move the support point by ~0.2 mm, 0.3 degrees at 37 mm), and less
//   than the guard's end plus the angle of a seed width at the release radius (12 degrees),
//   for a guard ending after and before bottom dead centre.
// - a geometric run is reproducible bit for bit; kinematic-release effects and seeds that do
//   not fit their cells are refused with the key to change.
// The test prints where the modes differ: release time lag, angle, vertical velocity, spin.

#include "twin/strip_experiment.h"
#include "twin/strip_twin.h"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>

namespace seedtwin {
namespace {

using Eigen::Vector3d;

constexpr double kDegree = std::numbers::pi / 180.0;

struct WheelRun {
  Layout layout;
  StripRunResult result;
};

WheelRun bareBeltRun(const std::string& mode, std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"belt.surface=bare_belt", "wheel.rows_y_mm=[0]",
                                       "run.time_limit_s=2.5", "wheel.mode=" + mode});
  const StripExperiment experiment = loadStripExperiment("", overrides);
  WheelRun run{experiment.layout.bound.settings, {}};
  run.result = runStripTwin(run.layout, experiment.species(), {},
                            {.threads = 1, .seed = 11, .progress = {}});
  return run;
}

// Angle from bottom dead centre, in the sense of rotation, of a seed's release position.
double releaseAngle(const Layout& layout, const SeedOutcome& seed) {
  const machines::WheelTrack track{machines::BeltMotion::from(layout.belt.speed, {}),
                                   layout.belt.tray_entry_time};
  const double sense = machines::releaseSense(layout.wheel);
  const Vector3d arm = seed.release_position -
                       Vector3d(track.centreX(seed.release_time), 0.0, layout.wheel.centre_height);
  return std::atan2(sense * arm.x(), -arm.z());
}

// Seeds whose cell was filled a whole spawn lead before the guard's end (a cell due before
// that was filled at t = 0, closer to the end).
bool rodeTheWholeLead(const Layout& layout, const SeedOutcome& kinematic) {
  return kinematic.release_time >= layout.wheel.geometric.spawn_lead / layout.wheel.speed - 1e-9;
}

struct ModeComparison {
  int seeds = 0;
  Vector3d kinematic_velocity = Vector3d::Zero(); // mean, m/s
  Vector3d geometric_velocity = Vector3d::Zero();
  double largest_free_fall_speed = 0.0;  // m/s, of the seed that fell furthest
  double steepest_vertical_excess = 0.0; // max over seeds of -v_z / sqrt(2 g dz)
  bool every_seed_below_and_falling = true;
};

ModeComparison compareModes(const std::string& belt_speed,
                            const std::string& kinematic_release = "cell") {
  // The tray enters late so that the plan (one pass of the tray) holds 14 cells at any speed.
  const std::vector<std::string> overrides{"belt.speed_mps=" + belt_speed, "seeds.max_count=14",
                                           "belt.tray_entry_time_s=1.5"};
  std::vector<std::string> kinematic_overrides = overrides;
  kinematic_overrides.push_back("wheel.kinematic_release=" + kinematic_release);
  const WheelRun kinematic = bareBeltRun("kinematic", kinematic_overrides);
  const WheelRun geometric = bareBeltRun("geometric", overrides);
  EXPECT_EQ(kinematic.result.seeds.size(), geometric.result.seeds.size());
  ModeComparison comparison;
  Vector3d spin_kinematic = Vector3d::Zero();
  Vector3d spin_geometric = Vector3d::Zero();
  double lag = 0.0;
  double angle = 0.0;
  for (size_t i = 0; i < kinematic.result.seeds.size(); ++i) {
    const SeedOutcome& k = kinematic.result.seeds[i];
    const SeedOutcome& g = geometric.result.seeds[i];
    if (!rodeTheWholeLead(geometric.layout, k))
      continue;
    const double drop = k.release_position.z() - g.release_position.z();
    const double free_fall_speed = std::sqrt(2.0 * 9.81 * std::max(drop, 0.0));
    fmt::print(
        "seed {:2d}: lag {:+.4f} s, angle {:+5.2f} deg, {:.2f} mm below; v_k ({:+.4f} "
        "{:+.4f} {:+.4f}) v_g ({:+.4f} {:+.4f} {:+.4f}) m/s; spin_y k {:+.2f}, |spin_g| {:.3f} "
        "rad/s\n",
        i, g.release_time - k.release_time, releaseAngle(geometric.layout, g) / kDegree, drop * 1e3,
        k.release_velocity.x(), k.release_velocity.y(), k.release_velocity.z(),
        g.release_velocity.x(), g.release_velocity.y(), g.release_velocity.z(), k.release_spin.y(),
        g.release_spin.norm());
    comparison.every_seed_below_and_falling &= drop > 0.0 && g.release_velocity.z() < 0.0;
    comparison.largest_free_fall_speed =
        std::max(comparison.largest_free_fall_speed, free_fall_speed);
    comparison.steepest_vertical_excess =
        std::max(comparison.steepest_vertical_excess, -g.release_velocity.z() / free_fall_speed);
    comparison.kinematic_velocity += k.release_velocity;
    comparison.geometric_velocity += g.release_velocity;
    spin_kinematic += k.release_spin;
    spin_geometric += g.release_spin;
    lag += g.release_time - k.release_time;
    angle += releaseAngle(geometric.layout, g);
    ++comparison.seeds;
  }
  const double n = std::max(comparison.seeds, 1);
  comparison.kinematic_velocity /= n;
  comparison.geometric_velocity /= n;
  const Vector3d& vk = comparison.kinematic_velocity;
  const Vector3d& vg = comparison.geometric_velocity;
  fmt::print("belt {} m/s, mean of {} seeds: kinematic v ({:.4f}, {:.4f}, {:.4f}) |v| {:.4f}; "
             "geometric v ({:.4f}, {:.4f}, {:.4f}) |v| {:.4f} m/s; |v_g - v_k| / |v_k| = {:.1f} %\n"
             "geometric - kinematic: release {:+.4f} s later at {:+.2f} deg past bottom dead "
             "centre, v_z {:+.4f} m/s, spin y {:+.3f} vs {:+.3f} rad/s\n",
             belt_speed, comparison.seeds, vk.x(), vk.y(), vk.z(), vk.norm(), vg.x(), vg.y(),
             vg.z(), vg.norm(), 100.0 * (vg - vk).norm() / vk.norm(), lag / n, angle / n / kDegree,
             vg.z() - vk.z(), spin_geometric.y() / n, spin_kinematic.y() / n);
  return comparison;
}

// The difference named above, modelled: a kinematic seed rolled over the guard's end as a
// sphere over an edge (machines/guard_edge_roll.h) leaves with the geometric wheel's whole
// mean release vector at both belt speeds, vertical part included: within 2 % (the issue
// asks 10 %; measured 0.3 % and 0.2 %, where the cell release is 20.5 % and 7.5 % off).
TEST(GeometricWheel, GuardEdgeRollReleaseMatchesTheWholeVectorAtBothBeltSpeeds) {
  for (const std::string speed : {"0.5", "1.5"}) {
    const ModeComparison modes = compareModes(speed, "guard_edge_roll");
    ASSERT_GE(modes.seeds, 6) << speed;
    const Vector3d& vk = modes.kinematic_velocity;
    const Vector3d& vg = modes.geometric_velocity;
    EXPECT_LT((vg - vk).norm(), 0.02 * vk.norm()) << speed << " m/s";
    // The cell release leaves horizontally, 0.11 m/s off the geometric vertical.
    EXPECT_NEAR(vk.z(), vg.z(), 0.02) << speed << " m/s";
  }
}

TEST(GeometricWheel, ReleaseSpeedAndHorizontalVelocityMatchTheKinematicWheel) {
  const ModeComparison modes = compareModes("0.5");
  ASSERT_GE(modes.seeds, 6);
  const Vector3d& vk = modes.kinematic_velocity;
  const Vector3d& vg = modes.geometric_velocity;
  EXPECT_NEAR(vg.norm(), vk.norm(), 0.10 * vk.norm());
  EXPECT_LT((vg.head<2>() - vk.head<2>()).norm(), 0.10 * vk.norm());
  // Where they differ: the kinematic seed leaves horizontally at bottom dead centre; the
  // geometric one lower, falling, and slower than free fall from the kinematic point.
  EXPECT_DOUBLE_EQ(vk.z(), 0.0);
  EXPECT_TRUE(modes.every_seed_below_and_falling);
  EXPECT_LE(modes.steepest_vertical_excess, 1.0);
}

TEST(GeometricWheel, ReleaseVelocityVectorMatchesAtThePapersFastestBelt) {
  const ModeComparison modes = compareModes("1.5");
  ASSERT_GE(modes.seeds, 6);
  const Vector3d& vk = modes.kinematic_velocity;
  EXPECT_LT((modes.geometric_velocity - vk).norm(), 0.10 * vk.norm());
}

// Release angles of the seeds that rode the whole lead, with the guard ending at `guard_end`.
std::vector<double> releaseAngles(double guard_end_deg) {
  const std::string end = fmt::format("{}", guard_end_deg);
  // The kinematic release angle follows the guard, so the plan's cells are due there.
  const WheelRun run = bareBeltRun("geometric", {"wheel.guard_end_angle_deg=" + end,
                                                 "wheel.release_angle_deg=" + end,
                                                 "wheel.geometric.spawn_lead_deg=30",
                                                 "seeds.max_count=8", "run.time_limit_s=1.5"});
  std::vector<double> angles;
  for (const SeedOutcome& seed : run.result.seeds)
    if (seed.release_time >= run.layout.wheel.geometric.spawn_lead / run.layout.wheel.speed)
      angles.push_back(releaseAngle(run.layout, seed));
  return angles;
}

TEST(GeometricWheel, NoSeedLeavesBeforeTheGuardEnds) {
  for (const double guard_end : {10.0, -20.0}) {
    const std::vector<double> angles = releaseAngles(guard_end);
    ASSERT_GE(angles.size(), 4u) << guard_end;
    for (const double angle : angles) {
      fmt::print("guard end {:+.0f} deg: released at {:+.2f} deg\n", guard_end, angle / kDegree);
      EXPECT_GE(angle / kDegree, guard_end - 0.3);
      EXPECT_LT(angle / kDegree, guard_end + 12.0);
    }
  }
}

TEST(GeometricWheel, SameSeedSameBits) {
  const std::vector<std::string> small{"wheel.geometric.spawn_lead_deg=30", "seeds.max_count=4",
                                       "run.time_limit_s=1.0"};
  const WheelRun first = bareBeltRun("geometric", small);
  const WheelRun second = bareBeltRun("geometric", small);
  ASSERT_EQ(first.result.seeds.size(), 4u);
  for (size_t i = 0; i < first.result.seeds.size(); ++i) {
    EXPECT_EQ(first.result.seeds[i].release_time, second.result.seeds[i].release_time);
    EXPECT_EQ(first.result.seeds[i].release_velocity, second.result.seeds[i].release_velocity);
    EXPECT_EQ(first.result.seeds[i].final_position, second.result.seeds[i].final_position);
  }
}

TEST(GeometricWheel, RefusesKinematicReleaseEffectsAndSeedsThatDoNotFit) {
  const auto failure = [](const std::string& setting) {
    try {
      bareBeltRun("geometric", {"seeds.max_count=1", "run.time_limit_s=0.1", setting});
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(failure("effects.release_jitter.sd_s=0.001").find("release comes out of the cell"),
            std::string::npos);
  // A 7.4 mm long seed in 6 mm wide cells; an 6.6 mm thick one between fins 3 mm thick.
  EXPECT_NE(failure("wheel.geometric.cell_width_mm=6").find("wheel.geometric.cell_width_mm"),
            std::string::npos);
  EXPECT_NE(failure("wheel.geometric.fin_thickness_mm=3").find("fewer wheel.cells"),
            std::string::npos);
}

} // namespace
} // namespace seedtwin
