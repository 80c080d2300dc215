#include "twin/strip_twin.h"

#include "twin/cell_wheel_ride.h"
#include "twin/rigid_soil.h"
#include "twin/seed_body.h"

#include "machines/gravity.h"
#include "machines/height_field.h"
#include "machines/metering_wheel.h"
#include "machines/rigid_world.h"
#include "seeds/mass_properties.h"
#include "seeds/mean_model_cache.h"
#include "seeds/orientation.h"
#include "seeds/seed_lot.h"
#include "seeds/seed_models.h"
#include "seeds/sphere_body.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <numbers>
#include <random>
#include <stdexcept>

namespace seedtwin {

namespace {

// Salts of the random streams the soil reliefs draw from (the run's seed xor these).
constexpr std::uint64_t kFirstReliefStream = 0x5eed50115eedULL;
constexpr std::uint64_t kSecondReliefStream = 0x7111ed5011ULL;

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kAirDensity = 1.2; // kg/m^3, dry air at 20 C

struct TrackedSeed {
  SeedOutcome outcome;
  SeedPhase phase = SeedPhase::Waiting;
  SeedBody body;
  machines::SeedRelease release;
  Quaterniond release_orientation = Quaterniond::Identity(); // of the body (L, W, T) axes
  machines::BodyHandle handle = -1;
  std::optional<machines::SoilWindow> window;
  soil::ExternalBodyId bed_body = -1;
  Vector3d soil_force = Vector3d::Zero();
  Vector3d soil_torque = Vector3d::Zero();
  double impact_height = 0.0; // m, centre of mass at first touch
  std::optional<double> slow_since;
  CellRide cell_ride;           // geometric wheel (twin/cell_wheel_ride.h)
  double planned_landing = 0.0; // s, ballistic from the planned release (progress ETA)
};

// A seed Bullet moves: riding in a cell, in flight or on the soil (not yet released, nor
// frozen at rest).
bool isBulletBody(SeedPhase phase) {
  return phase == SeedPhase::Cell || phase == SeedPhase::Flight || phase == SeedPhase::Soil;
}

// Time for a ballistic seed from this release to reach the tray's surface z = 0 (flat tray;
// a release below it counts as on it), s. The twin's planned landing (progress ETA) and
// planStripSeeds' tray filter both use it. gravity: the twin's, downward component, m/s^2.
double timeToSurface(const machines::SeedRelease& release, double gravity) {
  const double drop = std::max(release.position.z(), 0.0);
  const double vz = release.velocity.z();
  return (vz + std::sqrt(vz * vz + 2.0 * gravity * drop)) / gravity;
}

// Gravity in the twin's frame: the tray's (tilted with an inclined tray), or straight down on
// the bare belt, m/s^2.
Vector3d twinGravity(const Layout& layout) {
  return layout.belt.surface == machines::BeltSurface::TrayOnBelt
             ? machines::trayGravity(layout.tray, layout.effects)
             : Vector3d(0.0, 0.0, -machines::kStandardGravity);
}

// Where a ballistic seed from this release first reaches the surface z = 0 (flat tray).
Vector2d ballisticLanding(const machines::SeedRelease& release, double gravity) {
  return release.position.head<2>() + release.velocity.head<2>() * timeToSurface(release, gravity);
}

// How long a seed takes at least from its landing to the end of the rest criterion on the DEM
// soil, s: 0.3-0.9 s at 0.5 m/s (docs/soil.md, "The twin's cost at 3 diameters"), so an
// ETA from it errs short. Only the progress line's ETA uses it.
constexpr double kSettleAllowance = 0.3;

class StripTwin {
public:
  StripTwin(const Layout& layout, const SeedSpecies& species, const std::vector<PlannedSeed>& plan,
            const PatchProvider& patch_provider, const TwinRunOptions& options,
            const SnapshotSink& snapshots)
      : layout_(layout), species_(species), options_(options), snapshots_(snapshots),
        on_soil_(layout.belt.surface == machines::BeltSurface::TrayOnBelt),
        rigid_soil_(on_soil_ && layout.tray.soil_model == machines::SoilModel::Rigid),
        gravity_(twinGravity(layout)),
        belt_(machines::BeltMotion::from(layout.belt.speed, layout.effects.belt_speed_ripple)),
        world_(machines::RigidWorldSettings{.gravity = gravity_}) {
    applySeedSoilEffects();
    trackSeeds(plan);
    buildSurfaces(patch_provider);
    if (layout.wheel.mode == machines::WheelMode::Geometric)
      buildCellWheels();
  }

  StripRunResult run() {
    const auto wall_start = std::chrono::steady_clock::now();
    StepContext context;
    while (!finished(context.time)) {
      context.dt = anySeedIn(SeedPhase::Soil) ? dem_step_ : layout_.run.flight_step;
      if (anySeedIn(SeedPhase::Cell))
        context.dt = std::min(context.dt, layout_.wheel.geometric.cell_step);
      step(context);
      context.time += context.dt;
      ++context.step;
      if (options_.progress && context.step % 2000 == 0)
        options_.progress(context.time, expectedEnd(context.time), context.step, activeParticles());
    }
    StripRunResult result;
    for (TrackedSeed& seed : seeds_) {
      if (isBulletBody(seed.phase))
        recordFinalState(seed, world_.state(seed.handle), context.time);
      result.seeds.push_back(seed.outcome);
    }
    statistics_.steps = context.step;
    statistics_.simulated_time = context.time;
    statistics_.dem_time_step = dem_step_;
    statistics_.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.statistics = statistics_;
    return result;
  }

private:
  // The step pipeline (docs/architecture.md): machine kinematics -> Bullet -> bed forces ->
  // coupling -> events.
  void step(const StepContext& context) {
    releaseDueSeeds(context);
    applyWrenchesToBullet(context);
    world_.step(context.dt);
    releaseSeedsLeavingTheirCells(context);
    handOverSeedsNearTheSoil(context);
    stepSoilAndCouple(context);
    recordEvents(context);
    takeSnapshotIfDue();
  }

  // --- set-up ------------------------------------------------------------------------------

  void applySeedSoilEffects() {
    const machines::EffectsSettings& effects = layout_.effects;
    if (effects.soil_cohesion.enabled)
      species_.seed_soil.surface_energy *= effects.soil_cohesion.multiplier;
    if (effects.rolling_resistance.enabled)
      species_.seed_soil.rolling_friction *= effects.rolling_resistance.multiplier;
  }

  seeds::SeedShapeModel shapeModel() const { return seedShapeModel(layout_); }

  void trackSeeds(const std::vector<PlannedSeed>& plan) {
    const seeds::SeedModel mean_model = seeds::cachedMeanSeedModel(species_.variety, shapeModel());
    for (size_t i = 0; i < plan.size(); ++i) {
      TrackedSeed seed;
      seed.release = plan[i].release;
      seed.body = makeSeedBody(mean_model, plan[i].scale, species_.variety.density);
      seed.release_orientation = plan[i].orientation;
      seed.outcome.seed_id = static_cast<int>(i);
      seed.planned_landing = seed.release.time + timeToSurface(seed.release, -gravity_.z());
      seed.outcome.row = plan[i].release.row;
      seed.outcome.release_time = plan[i].release.time;
      seed.outcome.release_position = plan[i].release.position;
      seed.outcome.release_velocity = plan[i].release.velocity;
      seed.outcome.release_spin = plan[i].release.angular_velocity;
      seed.outcome.length = seed.body.axes.length;
      seed.outcome.width = seed.body.axes.width;
      seed.outcome.thickness = seed.body.axes.thickness;
      seeds_.push_back(std::move(seed));
    }
  }

  void buildSurfaces(const PatchProvider& patch_provider) {
    const double seed_radius = seeds_.empty() ? 3.5e-3 : seeds_.front().body.equivalent_radius;
    const machines::ContactPairCoefficients seed_seed = contactCoefficients(species_.seed_seed);
    const machines::ContactPairCoefficients seed_belt{layout_.belt.seed_restitution,
                                                      layout_.belt.seed_friction,
                                                      layout_.belt.seed_rolling_friction};
    if (rigid_soil_) {
      buildRigidSoil(seed_seed, seed_radius);
      return;
    }
    materials_ = machines::mapSeedAndSurface(seed_seed, seed_belt, seed_radius);
    if (!on_soil_) {
      world_.addStaticPlane({0, 0, 1}, 0.0, materials_.surface);
      dem_step_ = layout_.run.flight_step;
      return;
    }
    // The tray floor under the soil: a seed reaching it fell through the bed (health check).
    world_.addStaticPlane({0, 0, 1}, -layout_.tray.depth, materials_.surface);
    const machines::RandomSurface relief = demSurfaceRelief();
    const bool rough = relief.amplitude() > 0.0;
    // The relief is carved from below the patch's surface (machines::reliefCarveDepth), so a
    // rough bed is poured that much deeper: its mean surface stays tray.depth above the floor
    // and its deepest valleys (about 3 amplitudes down) keep soil under them. Carved from the
    // plain patch, a 1.5 mm relief left half a grain above the floor there and the seed
    // pressed grains into it (overlap health error).
    const double relief_allowance = rough ? machines::reliefCarveDepth(relief.amplitude()) : 0.0;
    // Seed i lands on pour i mod patch_pours (openWindow): with several pours a run's figures
    // average over arrangements of grains instead of holding for one.
    // The patch is poured at its own step (tray.patch_pour_rayleigh_fraction) and the run
    // steps at the soil's: a window loads the settled grains at rest with fresh contacts.
    soil::SoilBedSettings pour_soil = layout_.soil;
    pour_soil.rayleigh_fraction = layout_.tray.patch_pour_rayleigh_fraction;
    pour_soil.time_step = 0.0;
    std::vector<machines::SoilPatch> pours;
    for (int pour = 0; pour < layout_.tray.patch_pours; ++pour)
      pours.push_back(patch_provider(
          pour_soil,
          SoilPatchSpec{layout_.tray.depth + relief_allowance, layout_.tray.patch_size,
                        static_cast<std::uint32_t>(layout_.tray.patch_pour_seed + pour)}));
    tray_.emplace(layout_.soil, std::move(pours), gravity_, relief);
    soil::SoilBedOptions probe_options;
    probe_options.threads = 1;
    dem_step_ = soil::SoilBed(layout_.soil, soil::BedDomain{}, probe_options).timeStep();
  }

  // The DEM bed's relief: the tray's own (tray.relief, the tilled surface) plus the
  // soil_roughness effect's, two independent fields drawn from the run's seed. The first of
  // them draws from the stream the effect always drew from, so the tray's relief of amplitude
  // a is to the bit the effect at a (on which it was calibrated, docs/diagnosis.md) and the
  // effect alone keeps its bits.
  machines::RandomSurface demSurfaceRelief() const {
    machines::RandomSurface relief;
    const machines::SurfaceRelief& tilled = layout_.tray.relief;
    if (tilled.amplitude > 0.0)
      relief = machines::RandomSurface(tilled.amplitude, tilled.correlation_length,
                                       options_.seed ^ kFirstReliefStream);
    const machines::SoilRoughnessEffect& roughness = layout_.effects.soil_roughness;
    if (roughness.enabled && roughness.amplitude > 0.0)
      relief.add(machines::RandomSurface(
          roughness.amplitude, roughness.correlation_length,
          options_.seed ^ (tilled.amplitude > 0.0 ? kSecondReliefStream : kFirstReliefStream)));
    return relief;
  }

  // The fast fidelity (twin/rigid_soil.h): the soil surface as a rigid plane, or a height
  // field sampled from the soil_roughness relief, with the seed-soil pair's coefficients.
  void buildRigidSoil(const machines::ContactPairCoefficients& seed_seed, double seed_radius) {
    const machines::RigidSoilContact& rigid = layout_.tray.rigid;
    const machines::RollingResistanceEffect& rolling = layout_.effects.rolling_resistance;
    const machines::ContactPairCoefficients seed_soil = rigidSoilCoefficients(
        rigid, species_.seed_soil.sliding_friction, rolling.enabled ? rolling.multiplier : 1.0);
    materials_ = machines::mapSeedAndSurface(seed_seed, seed_soil, seed_radius);
    dem_step_ = layout_.run.flight_step;
    pull_off_force_ = rigidSoilPullOff(species_.seed_soil.surface_energy, seed_radius,
                                       layout_.soil.particle_diameter);
    const machines::SoilRoughnessEffect& roughness = layout_.effects.soil_roughness;
    if (!roughness.enabled || roughness.amplitude <= 0.0) {
      world_.addStaticPlane({0, 0, 1}, 0.0, materials_.surface);
      return;
    }
    const machines::RandomSurface relief(roughness.amplitude, roughness.correlation_length,
                                         options_.seed ^ kFirstReliefStream);
    // Four grid points per correlation length resolve the relief's bumps.
    const double spacing = 0.25 * roughness.correlation_length;
    relief_field_ =
        machines::sampleHeightField(relief, 0.0, layout_.tray.length, -0.5 * layout_.tray.width,
                                    0.5 * layout_.tray.width, spacing);
    world_.addStaticHeightField(*relief_field_, materials_.surface);
  }

  // Height of the surface the seeds land on, at (x, y) of the tray frame.
  double surfaceHeight(double x, double y) const {
    return relief_field_ ? relief_field_->height(x, y) : 0.0;
  }

  // Smallest distance between the seed's spheres and the surface below them, m.
  double surfaceGap(const SeedBody& body, const machines::RigidBodyState& state) const {
    if (!relief_field_)
      return lowestPoint(body, state);
    double gap = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < body.shape.centres.size(); ++i) {
      const Vector3d centre = state.position + state.orientation * body.shape.centres[i];
      gap = std::min(gap, centre.z() - body.shape.radii[i] - surfaceHeight(centre.x(), centre.y()));
    }
    return gap;
  }

  // --- phase 1: machine kinematics ----------------------------------------------------------

  void releaseDueSeeds(const StepContext& context) {
    if (cell_wheel_ride_) {
      putSeedsIntoTheirCells(context);
      return;
    }
    for (TrackedSeed& seed : seeds_) {
      if (seed.phase != SeedPhase::Waiting || seed.release.time > context.time)
        continue;
      // Released between two steps: carry the seed ballistically to the step's start.
      const double late = context.time - seed.release.time;
      const machines::RigidBodyState initial{
          seed.release.position + seed.release.velocity * late + 0.5 * gravity_ * late * late,
          seed.release_orientation, seed.release.velocity + gravity_ * late,
          seed.release.angular_velocity};
      const machines::SeedBodyDescription description =
          bulletSeed(seed.body, materials_.seed, initial);
      seed.handle = world_.addSeed(description);
      seed.phase = SeedPhase::Flight;
    }
  }

  // Geometric wheel (twin/cell_wheel_ride.h): the wheels turn, and each seed is put into its
  // cell a spawn lead before the guard's end; it is released by its contacts, after Bullet.
  void buildCellWheels() {
    const machines::EffectsSettings& effects = layout_.effects;
    if (effects.release_jitter.enabled || effects.lateral_release_velocity.enabled ||
        effects.release_spin.enabled)
      throw std::invalid_argument(
          "effects.release_jitter, lateral_release_velocity and release_spin act on the "
          "kinematic wheel's release; with wheel.mode: geometric the release comes out of the "
          "cell contacts: disable them or use wheel.mode: kinematic");
    const double seed_radius = seeds_.empty() ? 3.5e-3 : seeds_.front().body.equivalent_radius;
    const machines::GeometricWheelSettings& cells = layout_.wheel.geometric;
    const machines::ContactPairCoefficients seed_machine{
        cells.seed_restitution, cells.seed_friction, cells.seed_rolling_friction};
    const machines::SurfacePairMapping wheel_materials = machines::mapSeedAndSurface(
        contactCoefficients(species_.seed_seed), seed_machine, seed_radius);
    cell_wheel_ride_.emplace(world_, layout_.wheel,
                             machines::WheelTrack{belt_, layout_.belt.tray_entry_time},
                             species_.variety.width, wheel_materials.surface);
  }

  void putSeedsIntoTheirCells(const StepContext& context) {
    cell_wheel_ride_->moveTo(world_, context.time + context.dt);
    for (TrackedSeed& seed : seeds_) {
      if (seed.phase != SeedPhase::Waiting ||
          cell_wheel_ride_->entryTime(seed.release) > context.time)
        continue;
      const machines::RigidBodyState seated =
          cell_wheel_ride_->seat(seed.body, seed.release, seed.release_orientation, context.time);
      seed.handle = world_.addSeed(bulletSeed(seed.body, materials_.seed, seated));
      seed.phase = SeedPhase::Cell;
    }
  }

  void releaseSeedsLeavingTheirCells(const StepContext& context) {
    if (!cell_wheel_ride_)
      return;
    for (TrackedSeed& seed : seeds_) {
      if (seed.phase != SeedPhase::Cell)
        continue;
      const std::optional<CellRelease> release =
          cell_wheel_ride_->follow(world_, seed.handle, seed.body, seed.release.row, seed.cell_ride,
                                   context.time + context.dt);
      if (!release)
        continue;
      seed.outcome.release_time = release->time;
      seed.outcome.release_position = release->state.position;
      seed.outcome.release_velocity = release->state.velocity;
      seed.outcome.release_spin = release->state.angular_velocity;
      seed.phase = SeedPhase::Flight;
    }
  }

  // --- phase 2: forces for Bullet -----------------------------------------------------------

  void applyWrenchesToBullet(const StepContext& context) {
    const machines::EffectsSettings& effects = layout_.effects;
    for (TrackedSeed& seed : seeds_) {
      if (!isBulletBody(seed.phase))
        continue;
      Vector3d force = seed.soil_force;
      const Vector3d torque = seed.soil_torque;
      // A rippling belt makes the tray frame non-inertial (machines/belt_motion.h).
      force.x() += seed.body.mass * belt_.acceleration(context.time);
      if (effects.air_drag.enabled) {
        // Still air moves at +v_belt along x relative to the tray.
        const Vector3d air_velocity(belt_.speed(context.time), 0.0, 0.0);
        const Vector3d relative = world_.state(seed.handle).velocity - air_velocity;
        const double frontal_area =
            std::numbers::pi * seed.body.equivalent_radius * seed.body.equivalent_radius;
        force += -0.5 * kAirDensity * effects.air_drag.drag_coefficient * frontal_area *
                 relative.norm() * relative;
      }
      if (rigid_soil_ && pull_off_force_ > 0.0 &&
          surfaceGap(seed.body, world_.state(seed.handle)) < kRigidSoilTouchGap)
        force.z() -= pull_off_force_;
      world_.applyWrench(seed.handle, force, torque);
    }
  }

  // --- phase 3 and 4: bed forces and coupling -----------------------------------------------

  void handOverSeedsNearTheSoil(const StepContext&) {
    if (!tray_)
      return;
    for (TrackedSeed& seed : seeds_) {
      if (seed.phase != SeedPhase::Flight)
        continue;
      const machines::RigidBodyState state = world_.state(seed.handle);
      if (lowestPoint(seed.body, state) > layout_.run.soil_approach_gap)
        continue;
      openWindow(seed, state);
      seed.phase = SeedPhase::Soil;
    }
  }

  void openWindow(TrackedSeed& seed, const machines::RigidBodyState& state) {
    soil::SoilBedOptions options;
    options.threads = options_.threads;
    const std::size_t pour = static_cast<std::size_t>(seed.outcome.seed_id) % tray_->pourCount();
    seed.window =
        tray_->makeWindow(state.position.head<2>(), layout_.tray.window_tiles, options, pour);
    carveSeedFootprint(seed, state);
    seed.window->bed->setActiveRegion(layout_.soil.active_radius_seed_diameters * 2.0 *
                                      seed.body.equivalent_radius);
    soil::ExternalBodyDescription description;
    for (size_t i = 0; i < seed.body.shape.centres.size(); ++i)
      description.spheres.push_back({seed.body.shape.centres[i], seed.body.shape.radii[i]});
    description.mass = seed.body.mass;
    description.shear_modulus = species_.shear_modulus;
    description.poisson_ratio = species_.poisson_ratio;
    description.contact = species_.seed_soil;
    seed.bed_body = seed.window->bed->addExternalBody(description, bedState(seed, state));
    ++statistics_.windows_built;
  }

  // A seed that rolled to the edge of its window gets a fresh one around it; the fresh soil
  // knows nothing of the seed's crater, so the grains the seed would overlap are removed
  // (a clump counts with its bounding radius). A seed handed over from flight overlaps none.
  void carveSeedFootprint(TrackedSeed& seed, const machines::RigidBodyState& state) {
    soil::SoilBed& bed = *seed.window->bed;
    const double grain_reach = 0.5 * layout_.soil.particle_diameter * (1.0 + 1.0 / std::sqrt(3.0));
    std::vector<std::uint32_t> overlapping;
    for (const soil::ParticleState& particle : bed.particles()) {
      for (size_t i = 0; i < seed.body.shape.centres.size(); ++i) {
        const Vector3d centre =
            state.position + state.orientation * seed.body.shape.centres[i] + seed.window->offset;
        if ((particle.position - centre).norm() < seed.body.shape.radii[i] + grain_reach) {
          overlapping.push_back(particle.id);
          break;
        }
      }
    }
    if (!overlapping.empty())
      bed.removeParticles(overlapping);
  }

  soil::ExternalBodyState bedState(const TrackedSeed& seed,
                                   const machines::RigidBodyState& state) const {
    return {state.position + seed.window->offset, state.orientation, state.velocity,
            state.angular_velocity};
  }

  void stepSoilAndCouple(const StepContext&) {
    std::vector<TrackedSeed*> on_soil;
    for (TrackedSeed& seed : seeds_) {
      if (seed.phase != SeedPhase::Soil)
        continue;
      const machines::RigidBodyState state = world_.state(seed.handle);
      const double distance_from_centre =
          (state.position.head<2>() - seed.window->centre).cwiseAbs().maxCoeff();
      if (distance_from_centre > seed.window->half_size - seed.body.axes.length) {
        // The seed rolled towards the window's edge: give it a new window around itself.
        openWindow(seed, state);
      }
      // Bullet has stepped the seed to the time the bed's step ends: the bed evaluates the
      // seed-soil forces with the seed there, beside its grains of that time, not a step
      // further on (soil_bed.h; a step ahead adds a dashpot of k dt to every contact).
      seed.window->bed->setExternalBodyStateAtStepEnd(seed.bed_body, bedState(seed, state));
      on_soil.push_back(&seed);
    }
    stepWindows(on_soil);
    std::size_t active = 0;
    std::size_t active_spheres = 0;
    for (TrackedSeed* seed : on_soil) {
      const soil::SoilBed& bed = *seed->window->bed;
      const soil::ExternalBodyReport report = bed.externalBodyReport(seed->bed_body);
      seed->soil_force = report.last.force;
      seed->soil_torque = report.last.torque;
      active += bed.activeParticleCount();
      active_spheres += bed.activeSphereCount();
      if (!seed->outcome.impacted && report.contacts > 0)
        markImpact(*seed, world_.state(seed->handle));
    }
    statistics_.active_particles_max = std::max(statistics_.active_particles_max, active);
    statistics_.soil_sphere_steps += static_cast<long long>(active_spheres);
    if (active > 0)
      ++statistics_.soil_steps;
    last_active_ = active;
  }

  // Each seed on the soil has a window of its own, so the windows step independently. With
  // several seeds on the soil the threads take whole windows (chosen when a region of 2 seed
  // diameters held some 4 000 grains, too few to split well; at 3 diameters, some 8 000,
  // stepping every window in turn on both threads was 3 % faster on a 2-seed run, same bits:
  // docs/soil.md, "The twin's cost at 3 diameters"; not switched until the default run is
  // timed both ways); with one, its bed uses all threads. An odd
  // window out would leave a thread idle while the last window steps alone (10 % of the
  // default run's samples were libgomp's wait), so the windows beyond whole rounds of one per
  // thread (on 2 threads: the last of an odd count) step split over all threads. A bed's result
  // does not depend on its thread count (soil/bed/soil_bed.h), so neither does the twin's. A health
  // error inside a thread is carried out and rethrown for the first seed.
  void stepWindows(const std::vector<TrackedSeed*>& on_soil) {
    const int threads = options_.threads;
    const int count = static_cast<int>(on_soil.size());
    // Windows left over from whole rounds of one per thread are split over all threads below.
    int whole_windows = count > 1 && threads > 1 ? count : 0;
    if (whole_windows >= threads)
      whole_windows -= whole_windows % threads;
    if (whole_windows > 0)
      stepWholeWindows(on_soil, whole_windows);
    for (std::size_t i = static_cast<std::size_t>(whole_windows); i < on_soil.size(); ++i) {
      on_soil[i]->window->bed->setThreads(threads);
      on_soil[i]->window->bed->step();
    }
  }

  // Steps the first `count` windows, one thread each.
  void stepWholeWindows(const std::vector<TrackedSeed*>& on_soil, int count) {
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(count));
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::min(count, options_.threads))
    for (int i = 0; i < count; ++i) {
      try {
        on_soil[i]->window->bed->setThreads(1);
        on_soil[i]->window->bed->step();
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
    for (const std::exception_ptr& error : errors)
      if (error)
        std::rethrow_exception(error);
  }

  // --- phase 5: events ----------------------------------------------------------------------

  void markImpact(TrackedSeed& seed, const machines::RigidBodyState& state) {
    SeedOutcome& outcome = seed.outcome;
    outcome.impacted = true;
    outcome.impact_time = current_time_;
    outcome.impact_point = state.position.head<2>();
    outcome.impact_speed = state.velocity.norm();
    outcome.impact_angle = std::atan2(-state.velocity.z(), state.velocity.head<2>().norm());
    seed.impact_height = state.position.z();
  }

  void recordEvents(const StepContext& context) {
    current_time_ = context.time + context.dt;
    for (TrackedSeed& seed : seeds_) {
      if (seed.phase != SeedPhase::Flight && seed.phase != SeedPhase::Soil)
        continue;
      const machines::RigidBodyState state = world_.state(seed.handle);
      checkHealth(seed, state, context);
      if (!tray_ && !seed.outcome.impacted && surfaceGap(seed.body, state) < 5e-5)
        markImpact(seed, state);
      if (!seed.outcome.impacted)
        continue;
      SeedOutcome& outcome = seed.outcome;
      const double rise = state.position.z() - seed.impact_height;
      if (rise > outcome.bounce) {
        outcome.bounce = rise;
        outcome.bounce_apex_time = current_time_;
      }
      outcome.roll =
          std::max(outcome.roll, (state.position.head<2>() - outcome.impact_point).norm());
      const double speed = std::max(state.velocity.norm(),
                                    state.angular_velocity.norm() * seed.body.equivalent_radius);
      if (speed >= layout_.run.rest_speed) {
        seed.slow_since.reset();
        continue;
      }
      if (!seed.slow_since)
        seed.slow_since = current_time_;
      if (current_time_ - *seed.slow_since >= layout_.run.rest_duration) {
        recordFinalState(seed, state, current_time_);
        outcome.settled = true;
        seed.phase = SeedPhase::Rest;
        world_.setSeedActive(seed.handle, false);
        seed.window.reset();
        seed.soil_force.setZero();
        seed.soil_torque.setZero();
      }
    }
  }

  // --- outputs -----------------------------------------------------------------------------

  // Snapshot k is taken at the end of the first step that reaches k x output.vtk_interval.
  void takeSnapshotIfDue() {
    const double interval = layout_.output.vtk_interval;
    if (interval <= 0.0 || !snapshots_ || current_time_ < next_snapshot_ * interval)
      return;
    TwinSnapshot snapshot;
    snapshot.time = current_time_;
    snapshot.seeds.owner_name = "seed_id";
    snapshot.soil.owner_name = "window_seed_id";
    for (const TrackedSeed& seed : seeds_) {
      if (seed.phase == SeedPhase::Waiting)
        continue;
      const machines::RigidBodyState state = world_.state(seed.handle);
      const bool resting = seed.phase == SeedPhase::Rest;
      for (size_t i = 0; i < seed.body.shape.centres.size(); ++i) {
        const Vector3d arm = state.orientation * seed.body.shape.centres[i];
        snapshot.seeds.positions.push_back(state.position + arm);
        snapshot.seeds.radii.push_back(seed.body.shape.radii[i]);
        snapshot.seeds.velocities.push_back(
            resting ? Vector3d::Zero()
                    : Vector3d(state.velocity + state.angular_velocity.cross(arm)));
        snapshot.seeds.owners.push_back(seed.outcome.seed_id);
      }
      if (!seed.window)
        continue;
      for (const soil::IntegratedSphere& sphere : seed.window->bed->integratedSpheres()) {
        snapshot.soil.positions.push_back(sphere.position - seed.window->offset);
        snapshot.soil.radii.push_back(sphere.radius);
        snapshot.soil.velocities.push_back(sphere.velocity);
        snapshot.soil.owners.push_back(seed.outcome.seed_id);
      }
    }
    snapshots_(snapshot);
    // One snapshot per call even if a step spans several intervals: the next is due at the
    // next multiple of the interval after this time.
    next_snapshot_ = static_cast<long long>(std::floor(current_time_ / interval)) + 1;
  }

  void recordFinalState(TrackedSeed& seed, const machines::RigidBodyState& state, double time) {
    seed.outcome.final_position = state.position;
    seed.outcome.final_orientation = state.orientation * seed.body.principal_to_body.conjugate();
    seed.outcome.rest_time = time;
  }

  void checkHealth(const TrackedSeed& seed, const machines::RigidBodyState& state,
                   const StepContext& context) const {
    if (!state.position.allFinite() || !state.velocity.allFinite())
      throw std::runtime_error(fmt::format(
          "seed {} has a non-finite position or velocity at t = {:.6f} s (step {}): reduce "
          "soil.time_step_s or soil.rayleigh_fraction",
          seed.outcome.seed_id, context.time, context.step));
    if (tray_ && lowestPoint(seed.body, state) < -0.9 * layout_.tray.depth)
      throw std::runtime_error(fmt::format(
          "seed {} sank {:.1f} mm into the soil at t = {:.6f} s (step {}): the seed-soil contact "
          "is too soft for its speed; check the seed's shear modulus and the soil settings",
          seed.outcome.seed_id, -lowestPoint(seed.body, state) * 1e3, context.time, context.step));
  }

  // --- queries ------------------------------------------------------------------------------

  bool anySeedIn(SeedPhase phase) const {
    return std::any_of(seeds_.begin(), seeds_.end(),
                       [phase](const TrackedSeed& seed) { return seed.phase == phase; });
  }

  bool finished(double time) const {
    if (time >= layout_.run.time_limit)
      return true;
    return std::all_of(seeds_.begin(), seeds_.end(),
                       [](const TrackedSeed& seed) { return seed.phase == SeedPhase::Rest; });
  }

  // When the run is expected to end, s, at most the time limit: the latest over the seeds not
  // yet at rest of their impact (or, before it, their planned ballistic landing) plus
  // kSettleAllowance. A seed moving longer than that is due no earlier than one rest duration
  // from now. The run itself ends when every seed rests, so the progress line counts down to
  // this rather than to the limit (which put the ETA of the default run at 9 000 s for a run
  // of about 800).
  double expectedEnd(double now) const {
    double end = 0.0;
    for (const TrackedSeed& seed : seeds_) {
      if (seed.phase == SeedPhase::Rest)
        continue;
      const double landing =
          seed.outcome.impacted ? seed.outcome.impact_time : seed.planned_landing;
      end = std::max({end, landing + kSettleAllowance, now + layout_.run.rest_duration});
    }
    return std::min(end, layout_.run.time_limit);
  }

  std::size_t activeParticles() const {
    return last_active_;
  }

  Layout layout_;
  SeedSpecies species_;
  TwinRunOptions options_;
  SnapshotSink snapshots_;
  bool on_soil_;
  bool rigid_soil_;
  Vector3d gravity_;
  machines::BeltMotion belt_;
  machines::RigidWorld world_;
  machines::SurfacePairMapping materials_;
  std::optional<machines::SoilTray> tray_;
  std::optional<machines::HeightField> relief_field_; // rigid soil with roughness
  std::optional<CellWheelRide> cell_wheel_ride_;      // wheel.mode: geometric
  double pull_off_force_ = 0.0;                       // N, rigid soil's adhesion
  double dem_step_ = 0.0;
  double current_time_ = 0.0;
  std::size_t last_active_ = 0;
  long long next_snapshot_ = 0; // the next snapshot is due at this multiple of the interval
  std::vector<TrackedSeed> seeds_;
  StripRunStatistics statistics_;
};

} // namespace

seeds::SeedShapeModel seedShapeModel(const Layout& layout) {
  const machines::SeedShapeEffect& shape = layout.effects.seed_shape;
  if (!shape.enabled)
    return layout.seeds.shape;
  return shape.model == machines::SeedShapeOverride::Sphere ? seeds::SeedShapeModel::Sphere
                                                            : seeds::SeedShapeModel::Clump13;
}

double trayPassEnd(const Layout& layout) {
  return layout.belt.tray_entry_time +
         (layout.tray.length + layout.wheel.centre_height) / std::max(layout.belt.speed, 1e-3);
}

std::vector<PlannedSeed> planStripSeeds(const Layout& layout, const SeedSpecies& species,
                                        std::mt19937_64& random) {
  const machines::MeteringWheelSettings& wheel = layout.wheel;
  const machines::BeltMotion belt =
      machines::BeltMotion::from(layout.belt.speed, layout.effects.belt_speed_ripple);
  const machines::WheelTrack track{belt, layout.belt.tray_entry_time};
  const double tray_length = layout.tray.length;
  const auto releases =
      machines::planReleases(wheel, track, layout.effects, 0.0,
                             std::min(trayPassEnd(layout), layout.run.time_limit), random);
  // Keep seeds that land on the tray with room for their soil window around them.
  const bool on_soil = layout.belt.surface == machines::BeltSurface::TrayOnBelt;
  const double margin = 0.5 * layout.tray.window_tiles * layout.tray.patch_size;
  const double gravity = -twinGravity(layout).z();
  std::vector<machines::SeedRelease> kept;
  for (const machines::SeedRelease& release : releases) {
    const Vector2d landing = ballisticLanding(release, gravity);
    const bool on_tray = landing.x() > margin && landing.x() < tray_length - margin &&
                         std::abs(landing.y()) < 0.5 * layout.tray.width - margin;
    if (on_tray || !on_soil)
      kept.push_back(release);
    if (layout.seeds.max_count > 0 && static_cast<int>(kept.size()) >= layout.seeds.max_count)
      break;
  }
  const auto lot =
      seeds::sampleSeedLot(seeds::volumeDistribution(species.variety),
                           layout.seeds.min_volume_fraction, static_cast<int>(kept.size()), random);
  // The guard-edge roll-off rolls the sphere of the seed body's volume (the radius the twin's
  // Bullet body gets, SeedBody::equivalent_radius).
  const bool roll_off = wheel.mode == machines::WheelMode::Kinematic &&
                        wheel.kinematic_release == machines::KinematicRelease::GuardEdgeRoll;
  const seeds::SeedModel mean_model =
      roll_off ? seeds::cachedMeanSeedModel(species.variety, seedShapeModel(layout))
               : seeds::SeedModel{};
  std::vector<PlannedSeed> plan;
  for (size_t i = 0; i < kept.size(); ++i) {
    if (roll_off)
      machines::rollOverGuardEdge(kept[i], wheel, track, equivalentRadius(mean_model, lot[i].scale),
                                  machines::kStandardGravity);
    // Seeds leave their cells in no particular orientation.
    plan.push_back({kept[i], lot[i].scale, seeds::uniformRotation(random)});
  }
  return plan;
}

StripRunResult runTwin(const Layout& layout, const SeedSpecies& species,
                       const std::vector<PlannedSeed>& plan, const PatchProvider& patch_provider,
                       const TwinRunOptions& options, const SnapshotSink& snapshots) {
  return StripTwin(layout, species, plan, patch_provider, options, snapshots).run();
}

StripRunResult runStripTwin(const Layout& layout, const SeedSpecies& species,
                            const PatchProvider& patch_provider, const TwinRunOptions& options,
                            const SnapshotSink& snapshots) {
  std::mt19937_64 random(options.seed);
  const std::vector<PlannedSeed> plan = planStripSeeds(layout, species, random);
  return runTwin(layout, species, plan, patch_provider, options, snapshots);
}

} // namespace seedtwin
