#pragma once
// The rigid-body world of the bench on Bullet (double precision): seeds as compounds of
// spheres, the belt surface and tray walls as static planes and boxes. Bullet stays behind
// this adapter: no bt* type appears here. The world advances by exactly one fixed step per
// call (stepSimulation(dt, 0): no internal sub-stepping, no interpolation, no dropped time).
//
// Materials. Bullet combines two bodies' coefficients itself: restitution e = e0 e1, sliding
// friction mu = mu0 mu1, rolling friction rho = rho0 mu1 + rho1 mu0, where Bullet's rolling
// friction rho is a length (torque limit = rho x normal force). SurfacePairMapping chooses the
// per-body values so that the seed-seed and seed-surface PAIRS get exactly the configured
// values (paper Table 1 for seed-seed); rho = mu_r R (constant-torque model, eq. 12).
// Units SI.

#include "machines/gravity.h"
#include "machines/height_field.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace seedtwin::machines {

// A rigid body made of spheres, in its principal frame (centre of mass at the origin).
struct SphereClumpShape {
  std::vector<Eigen::Vector3d> centres; // m
  std::vector<double> radii;            // m
};

// Coefficients for one contact pair, as the paper and DEM codes state them.
struct ContactPairCoefficients {
  double restitution = 0.5;       // 1
  double sliding_friction = 0.5;  // 1
  double rolling_friction = 0.02; // mu_r, 1
  bool operator==(const ContactPairCoefficients&) const = default;
};

// Per-body coefficients as Bullet stores them.
struct BulletMaterial {
  double restitution = 0.0;
  double friction = 0.0;
  double rolling_friction = 0.0; // m
};

struct SurfacePairMapping {
  BulletMaterial seed;
  BulletMaterial surface;
  // False when the surface's rolling value would have to be negative: it is clamped at 0 and
  // the seed-surface pair gets seed_surface_rolling_achieved instead (report it).
  bool rolling_exact = true;
  double seed_surface_rolling_achieved = 0.0; // mu_r of the seed-surface pair, 1
};

// Per-body values that reproduce both pairs. `seed_radius` turns mu_r into Bullet's length.
SurfacePairMapping mapSeedAndSurface(const ContactPairCoefficients& seed_seed,
                                     const ContactPairCoefficients& seed_surface,
                                     double seed_radius);

struct RigidBodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); // centre of mass, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         // m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero(); // rad/s, world frame
};

struct SeedBodyDescription {
  SphereClumpShape shape;
  double mass = 0.0;                                           // kg
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero(); // kg m^2
  RigidBodyState initial;
  BulletMaterial material;
};

using BodyHandle = int;
using KinematicHandle = int;

// One solid part of a kinematic compound body (the cell wheel's hub, fins and side discs, the
// guard's segments), posed in the compound's own frame.
enum class PartShape {
  Box,      // half_extents along the part's x, y, z
  CylinderY // a cylinder about the part's y axis: radius half_extents.x, half length .y
};
struct CompoundPart {
  PartShape shape = PartShape::Box;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero(); // m
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();       // m, in the compound's frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct RigidWorldSettings {
  Eigen::Vector3d gravity{0.0, 0.0, -kStandardGravity}; // m/s^2
  int solver_iterations = 20;
  // Bullet zeroes restitution below this approach speed (its default 0.2 m/s would kill the
  // small bounces the paper measures, 1-2 mm, i.e. ~0.15 m/s).
  double restitution_velocity_threshold = 1.0e-3; // m/s
};

class RigidWorld {
public:
  explicit RigidWorld(const RigidWorldSettings& settings);
  ~RigidWorld();
  RigidWorld(const RigidWorld&) = delete;
  RigidWorld& operator=(const RigidWorld&) = delete;

  // A static infinite plane {x : normal . x = offset}.
  void addStaticPlane(const Eigen::Vector3d& normal, double offset, const BulletMaterial& material);
  // A static box (half extents in m) at a pose.
  void addStaticBox(const Eigen::Vector3d& half_extents, const Eigen::Vector3d& centre,
                    const Eigen::Quaterniond& orientation, const BulletMaterial& material);

  // A static height field (the rough soil of the rigid-soil fidelity); the world keeps a copy
  // of the heights, which Bullet reads in place.
  void addStaticHeightField(const HeightField& field, const BulletMaterial& material);
  // A box moved by the machine, not by contacts (an insert plate being lifted): infinite
  // mass, its velocity taken from the pose change between steps, so seeds feel it move.
  KinematicHandle addKinematicBox(const Eigen::Vector3d& half_extents,
                                  const Eigen::Vector3d& centre,
                                  const Eigen::Quaterniond& orientation,
                                  const BulletMaterial& material);
  // The box's centre for the end of the next step.
  void moveKinematic(KinematicHandle box, const Eigen::Vector3d& centre);
  // A rigid assembly of parts moved by the machine (the cell wheel, its guard): infinite
  // mass, pose given for the end of each step; Bullet takes its linear and angular velocity
  // from the pose change over the step, so a contact feels the part's surface velocity
  // v + omega x r.
  KinematicHandle addKinematicCompound(const std::vector<CompoundPart>& parts,
                                       const Eigen::Vector3d& origin,
                                       const Eigen::Quaterniond& orientation,
                                       const BulletMaterial& material);
  // The body's origin and orientation for the end of the next step.
  void moveKinematic(KinematicHandle body, const Eigen::Vector3d& origin,
                     const Eigen::Quaterniond& orientation);
  // True when the seed touched the kinematic body (a contact point at zero or negative
  // distance) in the last step's collision detection.
  bool touches(BodyHandle seed, KinematicHandle body) const;

  BodyHandle addSeed(const SeedBodyDescription& description);
  // Takes a body out of the dynamics (it rests, or is handed to another solver) and back.
  void setSeedActive(BodyHandle body, bool active);

  // An external force and torque (about the centre of mass) applied during the next step
  // only, e.g. seed-soil forces from the DEM bed.
  void applyWrench(BodyHandle body, const Eigen::Vector3d& force, const Eigen::Vector3d& torque);
  void step(double dt);

  RigidBodyState state(BodyHandle body) const;
  void setState(BodyHandle body, const RigidBodyState& state);
  int seedCount() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace seedtwin::machines
