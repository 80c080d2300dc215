#pragma once
// One sampled seed as a rigid body: the variety's mean sphere model scaled to the seed's size,
// in its principal frame (centre of mass at the origin), ready for Bullet and the soil bed.
// Every experiment builds its seeds with this. Units SI.

#include "machines/rigid_world.h"
#include "seeds/seed_models.h"
#include "soil/contact/eepa_parameters.h"

#include <Eigen/Geometry>

namespace seedtwin {

struct SeedBody {
  machines::SphereClumpShape shape;                            // principal frame
  double mass = 0.0;                                           // kg
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero(); // kg m^2
  // Rotation of the principal axes in the body (L, W, T) frame: a body orientation q is the
  // principal-frame orientation q * principal_to_body.
  Eigen::Quaterniond principal_to_body = Eigen::Quaterniond::Identity();
  double equivalent_radius = 0.0; // m, same-volume sphere
  seeds::SeedAxes axes;           // the seed's own L, W, T
};

SeedBody makeSeedBody(const seeds::SeedModel& mean_model, double scale, double density);

// The radius of the sphere of the same volume as a seed model scaled by `scale`, m
// (SeedBody::equivalent_radius of the body makeSeedBody builds).
double equivalentRadius(const seeds::SeedModel& mean_model, double scale);

// Bullet's description of the seed at a pose given for its body (L, W, T) axes.
// The restitution, sliding and rolling friction of an EEPA pair (paper Tables 1 and 9) as
// Bullet's contact takes them.
machines::ContactPairCoefficients contactCoefficients(const soil::EepaParameters& pair);

// Height of the seed's lowest and highest surface point at `state` (principal frame), m.
double lowestPoint(const SeedBody& body, const machines::RigidBodyState& state);
double highestPoint(const SeedBody& body, const machines::RigidBodyState& state);

machines::SeedBodyDescription bulletSeed(const SeedBody& body,
                                         const machines::BulletMaterial& material,
                                         const machines::RigidBodyState& body_frame_state);

} // namespace seedtwin
