#include "twin/piling_experiment.h"

#include "machines/gravity.h"
#include "machines/rigid_world.h"
#include "seeds/mean_model_cache.h"
#include "seeds/orientation.h"
#include "seeds/random.h"
#include "seeds/seed_lot.h"
#include "twin/analysis/angle_of_repose.h"
#include "twin/rigid_soil.h"
#include "twin/seed_body.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <random>

namespace seedtwin {

namespace {

// Seed against the box's walls. The paper does not name the box's material; we take acrylic
// sheet, with seed-acrylic values of the order DEM seed studies use (restitution 0.5,
// sliding 0.35, rolling 0.05). The walls only hold the seeds before the plate lifts.
constexpr machines::ContactPairCoefficients kSeedWall{0.5, 0.35, 0.05};

std::uint64_t replicateSeed(std::uint64_t seed, int replicate) {
  // Replicates are independent streams of the run seed.
  return seeds::splitmix64(seed + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(replicate));
}

} // namespace

PilingInputs pilingInputs(const Layout& layout, const SeedSpecies& species) {
  PilingInputs inputs;
  inputs.box = layout.piling;
  inputs.variety = species.variety;
  inputs.shape = seedShapeModel(layout);
  inputs.min_volume_fraction = layout.seeds.min_volume_fraction;
  inputs.seed_seed = contactCoefficients(species.seed_seed);
  // The heap rests on the twin's rigid soil (twin/rigid_soil.h), the surface of its rigid
  // fidelity: Table 9's sliding friction with the restitution and rolling friction fitted to
  // the paper's bounce, and the seed-soil adhesion as a pull-off force. Table 9's own rolling
  // friction (0.011) belongs to the EEPA contact with 1 mm grains, where the crater and the
  // adhesion hold a seed; on a plane it lets the seeds that leave the box roll away, and no
  // heap forms (docs/validation.md).
  inputs.seed_soil = rigidSoilCoefficients(layout.tray.rigid, species.seed_soil.sliding_friction,
                                           layout.effects.rolling_resistance.enabled
                                               ? layout.effects.rolling_resistance.multiplier
                                               : 1.0);
  inputs.seed_soil_surface_energy = species.seed_soil.surface_energy;
  inputs.soil_particle_diameter = layout.soil.particle_diameter;
  inputs.time_step = layout.run.flight_step;
  inputs.time_limit = layout.run.time_limit;
  inputs.rest_speed = layout.run.rest_speed;
  inputs.rest_duration = layout.run.rest_duration;
  return inputs;
}

PileRecord runPile(const PilingInputs& inputs, std::uint64_t seed, int replicate) {
  const auto wall_start = std::chrono::steady_clock::now();
  const machines::LoadingBoxSettings& box_settings = inputs.box;
  std::mt19937_64 random(seed);
  machines::RigidWorld world(
      machines::RigidWorldSettings{.gravity = {0.0, 0.0, -machines::kStandardGravity}});
  const seeds::SeedModel model = seeds::cachedMeanSeedModel(inputs.variety, inputs.shape);
  const double mean_radius = equivalentRadius(model, 1.0);
  const machines::SurfacePairMapping soil =
      machines::mapSeedAndSurface(inputs.seed_seed, inputs.seed_soil, mean_radius);
  const machines::SurfacePairMapping walls =
      machines::mapSeedAndSurface(inputs.seed_seed, kSeedWall, mean_radius);
  world.addStaticPlane({0.0, 0.0, 1.0}, 0.0, soil.surface);
  const double pull_off_force =
      rigidSoilPullOff(inputs.seed_soil_surface_energy, mean_radius, inputs.soil_particle_diameter);
  machines::LoadingBox box(box_settings, world, walls.surface);

  const auto lot =
      seeds::sampleSeedLot(seeds::volumeDistribution(inputs.variety), inputs.min_volume_fraction,
                           box_settings.seed_count, random);
  const double largest_scale =
      std::max_element(lot.begin(), lot.end(), [](const auto& a, const auto& b) {
        return a.scale < b.scale;
      })->scale;
  // A lattice cell holds the largest seed in any orientation.
  const double cell = 1.05 * model.axes.length * largest_scale;
  const auto positions = machines::pourPositions(box_settings, cell, random);
  std::vector<SeedBody> bodies;
  std::vector<machines::BodyHandle> handles;
  for (size_t i = 0; i < lot.size(); ++i) {
    bodies.push_back(makeSeedBody(model, lot[i].scale, inputs.variety.density));
    const machines::RigidBodyState initial{positions[i], seeds::uniformRotation(random),
                                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    handles.push_back(world.addSeed(bulletSeed(bodies.back(), soil.seed, initial)));
  }

  PileRecord record;
  record.replicate = replicate;
  const double dt = inputs.time_step;
  const double lifted =
      box_settings.settle_time + box_settings.lift_height / box_settings.lift_speed;
  double time = 0.0;
  double slow_since = -1.0;
  while (time < inputs.time_limit) {
    box.step(time + dt);
    if (pull_off_force > 0.0)
      for (size_t i = 0; i < handles.size(); ++i)
        if (lowestPoint(bodies[i], world.state(handles[i])) < kRigidSoilTouchGap)
          world.applyWrench(handles[i], {0.0, 0.0, -pull_off_force}, Eigen::Vector3d::Zero());
    world.step(dt);
    time += dt;
    ++record.steps;
    if (time < lifted)
      continue;
    double fastest = 0.0;
    for (size_t i = 0; i < handles.size(); ++i) {
      const machines::RigidBodyState state = world.state(handles[i]);
      fastest = std::max({fastest, state.velocity.norm(),
                          state.angular_velocity.norm() * bodies[i].equivalent_radius});
    }
    if (fastest >= inputs.rest_speed) {
      slow_since = -1.0;
    } else if (slow_since < 0.0) {
      slow_since = time;
    } else if (time - slow_since >= inputs.rest_duration) {
      record.settled = true;
      break;
    }
  }

  // The heap's surface runs from the back wall, over the seeds left in the box, through the
  // opening and down onto the soil: the profile is taken along x from the back wall. In a box
  // short enough to drain (configs/piling_test.yaml) that surface is one free slope.
  std::vector<analysis::HeapSurfacePoint> tops;
  for (size_t i = 0; i < handles.size(); ++i) {
    const machines::RigidBodyState state = world.state(handles[i]);
    // The central third across the box: the side edges of the heap slump sideways.
    if (std::abs(state.position.y()) < box_settings.width / 6.0)
      tops.push_back({state.position.x(), highestPoint(bodies[i], state)});
    if (state.position.x() > box_settings.length)
      ++record.seeds_out;
  }
  analysis::HeapProfileSettings profile;
  profile.bin_width = model.axes.width;
  const analysis::AngleOfRepose angle = analysis::angleOfRepose(tops, profile);
  profile.outflow_start = box_settings.length;
  const analysis::AngleOfRepose outflow = analysis::angleOfRepose(tops, profile);
  record.outflow_angle = outflow.angle;
  record.outflow_bins_fitted = outflow.bins_fitted;
  record.angle = angle.angle;
  record.bins_fitted = angle.bins_fitted;
  record.peak_height = angle.peak_height;
  record.profile = angle.profile;
  record.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return record;
}

PilingRun runPilingTest(const Layout& layout, const SeedSpecies& species,
                        const TwinRunOptions& options) {
  const PilingInputs inputs = pilingInputs(layout, species);
  PilingRun run;
  run.piles.resize(static_cast<size_t>(layout.piling.replicates));
  // Heaps are independent: one per thread.
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, options.threads))
  for (int replicate = 0; replicate < layout.piling.replicates; ++replicate)
    run.piles[static_cast<size_t>(replicate)] =
        runPile(inputs, replicateSeed(options.seed, replicate), replicate);
  return run;
}

std::string pilingKeyHint(const std::string& key) {
  if (key == "seed_soil.rolling_friction")
    return "the heap rests on the rigid soil, whose rolling friction is "
           "tray.rigid.rolling_friction";
  if (key == "seed_soil.pull_off_rule")
    return "the heap rests on the rigid soil, whose pull-off force follows from "
           "seed_soil.surface_energy_jpm2 alone";
  if (key == "seed_soil.restitution")
    return "the heap rests on the rigid soil, whose restitution is tray.rigid.restitution";
  if (key.starts_with("soil."))
    return "the heap rests on the rigid soil, not on the DEM bed";
  return "";
}

std::string pilesCsvHeader() {
  return "variety,replicate,angle_deg\n";
}

std::string pilesCsvRows(const std::string& variety, const PilingRun& run) {
  std::string rows;
  for (const PileRecord& pile : run.piles)
    rows += fmt::format("{},{},{:.3f}\n", variety, pile.replicate,
                        pile.angle * 180.0 / std::numbers::pi);
  return rows;
}

std::string heapProfilesCsvHeader() {
  return "variety,replicate,distance_mm,height_mm\n";
}

std::string heapProfilesCsvRows(const std::string& variety, const PilingRun& run) {
  std::string rows;
  for (const PileRecord& pile : run.piles)
    for (const analysis::HeapSurfacePoint& point : pile.profile)
      rows += fmt::format("{},{},{:.3f},{:.3f}\n", variety, pile.replicate, point.distance * 1e3,
                          point.height * 1e3);
  return rows;
}

} // namespace seedtwin
