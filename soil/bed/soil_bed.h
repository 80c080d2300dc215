#pragma once
// The DEM soil bed: 1 mm soil particles (single spheres and rigid 3-sphere clumps, paper
// section 3.2) in a box with planar walls and optional periodic lateral boundaries, stepped
// with velocity Verlet under gravity and the soil-soil contact law (EEPA, Table 1; or
// Hertz-Mindlin for the benchmark workload). External rigid bodies made of spheres (seeds)
// are given their pose and velocity; the bed returns the force and torque the soil exerts
// on them. Units SI, world frame, z up. See docs/soil.md for the model and its choices.
//
// Threads: step() runs its force loop on `threads` threads passed in by the caller; the
// result is identical bit for bit for every thread count.

#include "soil/bed/soil_bed_settings.h"
#include "soil/contact/contact.h"
#include "soil/contact/hertz_mindlin.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace seedtwin::soil {

using Quaternion = Eigen::Quaterniond;

// Which soil-soil (and soil-wall) contact law the bed uses.
enum class SoilContactModel {
  Eepa,        // settings.soil_soil (the paper's Table 1)
  HertzMindlin // the non-cohesive reference workload of other DEM codes (benchmark only)
};

// A plane the soil cannot cross: points x with (x - point) . normal >= 0 are inside.
struct Wall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ(); // unit, pointing into the soil
};

// The box the bed lives in: x in [0, length], y in [0, width], floor near z = 0, open top.
// A periodic direction has no side walls; the other directions get two walls each.
struct BedDomain {
  double length = 0.02;             // m, along x
  double width = 0.02;              // m, along y
  bool periodic_x = true;           // periodic along x (else walls at x = 0 and x = length)
  bool periodic_y = true;           // periodic along y (else walls at y = 0 and y = width)
  double floor_tilt_about_y = 0;    // rad, floor rotated about the y axis (leading edge up > 0)
  double floor_tilt_about_x = 0;    // rad, floor rotated about the x axis
  Vec3 gravity = Vec3(0, 0, -9.81); // m/s^2
};

// The soil-soil law and everything else that is not in SoilBedSettings.
struct SoilBedOptions {
  SoilContactModel model = SoilContactModel::Eepa;
  HertzMindlinParameters hertz_mindlin; // used only with SoilContactModel::HertzMindlin
  int threads = 1;                      // threads of the force loop, >= 1
  // Reorder particles along a Morton curve at every neighbour rebuild (cache locality). The
  // order never changes results beyond round-off of the summation order, which is fixed by
  // the order, so determinism per thread count and across thread counts is kept.
  bool sort_along_curve = true;
  // A loop gets a second thread only with at least this many items per thread: spheres for
  // the neighbour search, in-play spheres for the force loop and for the integration around
  // it (which follows the force loop's split of the bodies). Below it waking a thread costs
  // more than it saves, and far more on a loaded machine. Results do not depend on it.
  std::size_t min_work_per_thread = 4096;
  // Keep each touching pair's force for contacts(). Off, contacts() reports the pairs'
  // geometry and NaN forces: the step reads none of them, and storing a 24-byte force per
  // touching pair into an array as long as the neighbour list cost 5 % of the step at 200 000
  // spheres (docs/soil.md, "Contact forces on request"). Results do not depend on it.
  bool record_contact_forces = false;
};

enum class ParticleShape : std::uint8_t { Sphere, Clump3 };

// One soil particle as the bed's user sees it (stable id, not its array slot).
struct ParticleState {
  std::uint32_t id = 0;
  ParticleShape shape = ParticleShape::Sphere;
  bool fixed = false; // held in place by the user (never integrated)
  Vec3 position = Vec3::Zero();
  Quaternion orientation = Quaternion::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

// One sphere of a soil particle the bed integrated at the last step (for snapshots).
struct IntegratedSphere {
  std::uint32_t particle_id = 0; // stable id of its particle (a clump's three share it)
  Vec3 position = Vec3::Zero();  // centre, m, bed frame
  double radius = 0.0;           // m
  Vec3 velocity = Vec3::Zero();  // of the sphere's centre, m/s
};

// One sphere of an external rigid body, in the body frame relative to its centre of mass.
struct ExternalSphere {
  Vec3 centre = Vec3::Zero(); // m
  double radius = 0.0;        // m
};

// A rigid body made of spheres (a seed) that is moved from outside (Bullet).
struct ExternalBodyDescription {
  std::vector<ExternalSphere> spheres;
  double mass = 0.0;          // kg, for the contact's effective mass (damping)
  double shear_modulus = 0.0; // G, Pa
  double poisson_ratio = 0.3; // nu, 1
  EepaParameters contact;     // body-soil EEPA parameters (paper Table 9)
};

// Pose and velocity of an external body at the current time. Between two calls the bed
// moves the body kinematically with this velocity and angular velocity.
struct ExternalBodyState {
  Vec3 position = Vec3::Zero(); // centre of mass, m
  Quaternion orientation = Quaternion::Identity();
  Vec3 velocity = Vec3::Zero();         // m/s
  Vec3 angular_velocity = Vec3::Zero(); // world frame, rad/s
};

// Force and torque (about the centre of mass) the soil exerts on an external body.
struct ExternalBodyWrench {
  Vec3 force = Vec3::Zero();  // N
  Vec3 torque = Vec3::Zero(); // N m
};

struct ExternalBodyReport {
  ExternalBodyWrench last; // at the last step
  ExternalBodyWrench mean; // averaged over the steps since the last setExternalBodyState
  int steps_averaged = 0;
  int contacts = 0; // soil particles touched at the last step (one contact per particle)
};

using ExternalBodyId = int;

// A contact in the bed at the last force evaluation (for statistics and tests).
struct BedContact {
  std::uint32_t sphere_i = 0; // stable sphere id
  std::uint32_t sphere_j = 0; // stable sphere id; kWallContact for a wall
  int wall = -1;              // wall index, or -1
  double overlap = 0.0;       // m
  double effective_radius = 0.0;
  // N, > 0 repulsive; for a pair of spheres NaN unless SoilBedOptions::record_contact_forces
  double normal_force = 0.0;
  Vec3 normal = Vec3::UnitZ();
  Vec3 force = Vec3::Zero(); // N, on sphere i; as normal_force
};

// Where the time of step() went (wall-clock seconds, accumulated since construction).
struct BedTimings {
  double neighbour_search = 0.0;
  double contact_forces = 0.0;
  double integration = 0.0;
  long long rebuilds = 0;
};

// Thrown by step() when a health check fails; the message names the particle, the step,
// the cause and a remedy.
class SoilBedHealthError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class SoilBed {
public:
  // Throws std::invalid_argument when the settings are invalid (e.g. a fixed time step above
  // the stable limit; the message names the limit).
  SoilBed(const SoilBedSettings& settings, const BedDomain& domain,
          const SoilBedOptions& options = {});
  ~SoilBed();
  SoilBed(SoilBed&&) noexcept;
  SoilBed& operator=(SoilBed&&) noexcept;

  // --- particles -------------------------------------------------------------------------
  // Adds a soil particle of the settings' diameter; returns its stable id.
  std::uint32_t addSphere(const Vec3& position, const Vec3& velocity = Vec3::Zero(),
                          bool fixed = false);
  // A rigid 3-sphere clump (docs/soil.md: three spheres of the settings' diameter, centres
  // on an equilateral triangle of side one radius); position is its centre of mass.
  std::uint32_t addClump(const Vec3& position, const Quaternion& orientation,
                         const Vec3& velocity = Vec3::Zero(), bool fixed = false);
  // A sphere of any radius (test bodies, fixed bed layers). Fixed ones are held in place.
  std::uint32_t addSphereOfRadius(const Vec3& position, double radius,
                                  const Vec3& velocity = Vec3::Zero(), bool fixed = false);
  // Removes particles (by stable id); contacts with them are forgotten.
  void removeParticles(const std::vector<std::uint32_t>& ids);
  void setParticleVelocity(std::uint32_t id, const Vec3& velocity, const Vec3& angular_velocity);

  std::size_t particleCount() const;            // bodies (a clump counts once)
  std::size_t sphereCount() const;              // spheres (a clump counts three times)
  std::vector<ParticleState> particles() const; // ordered by id
  ParticleState particle(std::uint32_t id) const;
  double particleMass(std::uint32_t id) const;
  double sphereRadius() const; // the settings' radius, m

  // --- walls ---------------------------------------------------------------------------
  const std::vector<Wall>& walls() const;
  // Adds a wall beside the domain's own (floor, side walls). Returns its index.
  int addWall(const Wall& wall);

  // --- external bodies -----------------------------------------------------------------
  ExternalBodyId addExternalBody(const ExternalBodyDescription& body,
                                 const ExternalBodyState& state);
  void setExternalBodyState(ExternalBodyId body, const ExternalBodyState& state);
  // The pose and velocity the body has at the end of the coming step, where the bed evaluates
  // its forces: for a body stepped by another integrator before the bed (the twin's Bullet
  // seeds). The next step places the body there instead of moving it on by one step; after
  // that step the bed moves it kinematically again until the next call. Handing a body's
  // new pose to setExternalBodyState instead would put it a step ahead of the soil, and the
  // contact force, read a step ahead (f(x + v dt) = f(x) - k dt v for a spring k), would
  // carry a spurious dashpot k dt: damping that grows with the step.
  void setExternalBodyStateAtStepEnd(ExternalBodyId body, const ExternalBodyState& state);
  ExternalBodyState externalBodyState(ExternalBodyId body) const;
  ExternalBodyReport externalBodyReport(ExternalBodyId body) const;
  void removeExternalBody(ExternalBodyId body);

  // --- active region -------------------------------------------------------------------
  // Integrate only particles whose centre lies within `distance` (m) of the surface of an
  // external body; the particles in a shell of one interaction range around them are held
  // fixed as a boundary, and the rest is left out of the computation entirely (frozen
  // contacts keep their history). distance <= 0 switches the active region off (the whole
  // bed is integrated, the default). With no external body nothing moves.
  void setActiveRegion(double distance);
  std::size_t activeParticleCount() const; // bodies integrated at the last step
  // Their spheres: each sphere of a clump counts, as the particles of bench/soil_bed do.
  std::size_t activeSphereCount() const;
  // The spheres of those bodies (every body when the active region is off), by body slot.
  std::vector<IntegratedSphere> integratedSpheres() const;

  // --- stepping ------------------------------------------------------------------------
  double timeStep() const; // s
  void setThreads(int threads);
  void step(); // one time step; throws SoilBedHealthError when a health check fails
  void steps(long long count);
  long long stepCount() const;
  double time() const;

  // --- measurements --------------------------------------------------------------------
  double kineticEnergy() const;                // translational + rotational, J
  double translationalKineticEnergy() const;   // J
  double gravitationalPotentialEnergy() const; // - sum m g . x, J
  double maxParticleSpeed() const;             // m/s
  std::vector<BedContact> contacts() const;    // touching pairs and wall contacts (BedContact)
  // Mean number of soil-soil contacts per sphere and per body (walls excluded).
  double contactsPerSphere() const;
  double contactsPerParticle() const;
  // Share of the box [lower, upper] filled by soil, from a point lattice of given spacing.
  double solidFraction(const Vec3& lower, const Vec3& upper, double spacing) const;
  // Top of the bed: height below which `fraction` of the sphere centres lie.
  double heightQuantile(double fraction) const;
  // FNV-1a hash of every particle's id, pose and velocity bits (sorted by id) and of the
  // contact histories: equal hashes mean equal states bit for bit.
  std::uint64_t stateHash() const;
  BedTimings timings() const;

  const SoilBedSettings& settings() const;
  const BedDomain& domain() const;
  const SoilBedOptions& options() const;

  // --- persistence (soil/bed/bed_file.h uses these) ------------------------------------
  struct Snapshot;
  Snapshot snapshot() const;
  static SoilBed fromSnapshot(const SoilBedSettings& settings, const BedDomain& domain,
                              const SoilBedOptions& options, const Snapshot& snapshot);

  class Impl;

private:
  std::unique_ptr<Impl> impl_;
};

// Everything needed to restart a bed exactly: particles and their contact histories.
struct SoilBed::Snapshot {
  struct Particle {
    ParticleState state;
    double radius = 0.0; // sphere radius, m
    // Force and torque of the last evaluation: velocity Verlet's first half kick of the next
    // step needs them, and re-evaluating them would advance the contact springs twice.
    Vec3 force = Vec3::Zero();  // N
    Vec3 torque = Vec3::Zero(); // N m
  };
  struct PairHistory {
    std::uint32_t sphere_lo = 0; // stable sphere ids, lo < hi; history as seen from lo
    std::uint32_t sphere_hi = 0;
    ContactHistory history;
  };
  struct WallHistory {
    std::uint32_t sphere = 0;
    int wall = 0;
    ContactHistory history;
  };
  std::vector<Particle> particles; // ordered by id
  std::vector<PairHistory> pair_histories;
  std::vector<WallHistory> wall_histories;
  std::vector<Wall> extra_walls;
  std::uint32_t next_id = 0;
  long long step = 0;
  double time = 0.0;
};

} // namespace seedtwin::soil
