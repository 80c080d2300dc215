#pragma once
// The strip-width twin (paper section 5.4): metering wheels drop seeds onto a soil tray
// riding on the seedbed belt; seeds bounce and roll on the EEPA soil bed until they rest.
// One time-stepped simulation in the tray frame; the step pipeline is written down in
// docs/architecture.md and, in code, in StripTwin::step(). Units SI.

#include "machines/metering_wheel.h"
#include "machines/soil_tray.h"
#include "seeds/seed_models.h"
#include "seeds/variety.h"
#include "soil/contact/eepa_parameters.h"
#include "twin/io/vtk_files.h"
#include "twin/layout.h"
#include "twin/soil_patch_cache.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace seedtwin {

// The seed's material as the twin needs it: the variety file plus elastic constants, which
// the paper does not print.
struct SeedSpecies {
  seeds::Variety variety;
  soil::EepaParameters seed_seed; // paper Table 1
  soil::EepaParameters seed_soil; // paper Table 9
  // The paper does not print the seed's elastic constants. Boac et al. 2010 (Trans. ASABE)
  // used G = 1.04 MPa for single-sphere soybean; against 1 mm soil grains that is so soft
  // that a 1.4 m/s impact presses a seed more than a quarter of a grain radius into a grain
  // (the bed's health check stops it). We take G = 10 MPa, the soil's own value (DEM studies
  // of seeds commonly reduce measured moduli of 50-300 MPa by one to two orders for speed),
  // with Poisson 0.25 as Boac et al.
  double shear_modulus = 1.0e7; // Pa
  double poisson_ratio = 0.25;  // 1
};

struct StepContext {
  double time = 0.0; // s, at the start of the step
  double dt = 0.0;   // s
  long long step = 0;
};

// Cell: riding in its cell of the geometric wheel, not yet released.
enum class SeedPhase { Waiting, Cell, Flight, Soil, Rest };

// One seed from release to rest, in the tray frame.
struct SeedOutcome {
  int seed_id = 0;
  int row = 0;
  // At release: the kinematic wheel's release point, or in geometric mode the instant the
  // seed last lost contact with its cell and the guard (twin/cell_wheel_ride.h); a seed still
  // in its cell at run.time_limit_s keeps the kinematic plan's values (and is not settled).
  double release_time = 0.0;                                  // s
  Eigen::Vector3d release_position = Eigen::Vector3d::Zero(); // m, centre of mass
  Eigen::Vector3d release_velocity = Eigen::Vector3d::Zero(); // m/s
  Eigen::Vector3d release_spin = Eigen::Vector3d::Zero();     // rad/s
  bool impacted = false;
  double impact_time = 0.0;                               // s
  Eigen::Vector2d impact_point = Eigen::Vector2d::Zero(); // m, centre of mass at first touch
  double impact_speed = 0.0;                              // m/s relative to the tray
  double impact_angle = 0.0;                              // rad below the horizontal
  double bounce = 0.0; // m, highest rise of the centre of mass above its first-touch height
  double bounce_apex_time = 0.0; // s
  double roll = 0.0;             // m, largest horizontal distance from the impact point
  Eigen::Vector3d final_position = Eigen::Vector3d::Zero();              // m
  Eigen::Quaterniond final_orientation = Eigen::Quaterniond::Identity(); // body axes L, W, T
  double rest_time = 0.0;                                                // s
  bool settled = false;
  double length = 0.0; // m, the seed's own L, W, T (sampled)
  double width = 0.0;
  double thickness = 0.0;
};

struct StripRunStatistics {
  long long steps = 0;
  long long soil_steps = 0; // steps in lock step with the DEM
  double simulated_time = 0.0;
  double dem_time_step = 0.0;
  std::size_t active_particles_max = 0;
  // The DEM's work: the soil spheres integrated (each sphere of a clump counts, as in
  // bench/soil_bed's particle-steps), summed over the soil steps. Divided by the wall time it
  // is the rate the soil loop reaches inside the twin, to set beside the benchmark's
  // particle-steps per second (the twin's soil has as many 3-sphere clumps as single spheres,
  // about 2 spheres per body; the held boundary shell, which the pair loop also reads, is not
  // integrated and not counted).
  long long soil_sphere_steps = 0;
  std::size_t windows_built = 0;
  double wall_seconds = 0.0;
};

struct StripRunResult {
  std::vector<SeedOutcome> seeds;
  StripRunStatistics statistics;
};

// What the twin shows ParaView at one instant (output.vtk_interval_ms), in the tray frame:
// every released seed's member spheres (owner = seed id) and the soil spheres integrated in
// any seed's window (owner = the id of the seed whose window it is).
struct TwinSnapshot {
  double time = 0.0; // s
  io::SpherePoints seeds;
  io::SpherePoints soil;
};

// Takes the snapshots of a run: called every layout.output.vtk_interval of simulated time
// (from the first step on) when the interval is > 0.
using SnapshotSink = std::function<void(const TwinSnapshot&)>;

struct TwinRunOptions {
  int threads = 1;
  std::uint64_t seed = 1;
  // Called now and then with (simulated time, expected end time, steps, active particles);
  // the strip twin expects its end at the last landing plus a settling allowance, at most the
  // time limit.
  std::function<void(double, double, long long, std::size_t)> progress;
};

// How a settled soil patch is obtained: PatchProvider (twin/soil_patch_cache.h).

// One seed the experiment will release: when, where, how fast, how big and how turned.
struct PlannedSeed {
  machines::SeedRelease release;
  double scale = 1.0; // linear size relative to the variety's mean seed
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); // body (L, W, T) axes
};

// The seed model the twin builds: seeds.shape, unless the seed_shape effect overrides it.
seeds::SeedShapeModel seedShapeModel(const Layout& layout);

// When the tray has passed under the wheel (s from the run's start): its entry time plus its
// length and the wheel's centre height at the belt speed (at least 1 mm/s). The wheels
// release seeds until then, or until run.time_limit_s if that comes first.
double trayPassEnd(const Layout& layout);

// The seeds of the strip experiment: the wheels' release plan over one pass of the tray,
// keeping seeds that land on it (with room for a soil window), sizes sampled from the
// variety's volume distribution and orientations uniform on SO(3).
std::vector<PlannedSeed> planStripSeeds(const Layout& layout, const SeedSpecies& species,
                                        std::mt19937_64& random);

// Runs the twin on the given seeds. The strip run is runTwin(layout, species,
// planStripSeeds(...)); other experiments (the throwing rig) bring their own plan.
StripRunResult runTwin(const Layout& layout, const SeedSpecies& species,
                       const std::vector<PlannedSeed>& plan, const PatchProvider& patch_provider,
                       const TwinRunOptions& options, const SnapshotSink& snapshots = {});

// The strip experiment: planStripSeeds then runTwin, from one random stream seeded by
// options.seed.
StripRunResult runStripTwin(const Layout& layout, const SeedSpecies& species,
                            const PatchProvider& patch_provider, const TwinRunOptions& options,
                            const SnapshotSink& snapshots = {});

} // namespace seedtwin
