#include "twin/seed_body.h"

#include <algorithm>
#include <limits>

#include "seeds/sphere_body.h"

#include <cmath>
#include <numbers>

namespace seedtwin {

SeedBody makeSeedBody(const seeds::SeedModel& mean_model, double scale, double density) {
  const seeds::SphereBody spheres = seeds::scaled(mean_model.spheres, scale);
  // A body scaled by s about the origin has s^3 the volume, its centre of mass at s times the
  // distance and s^5 the moments of inertia (for the same density), along the same principal
  // axes: the mean model's integrated properties scale exactly, with no second integration.
  const seeds::MassProperties& mean = mean_model.mass;
  const double density_ratio = density * mean.volume / mean.mass;
  seeds::MassProperties mass = mean;
  mass.volume = mean.volume * scale * scale * scale;
  mass.mass = density * mass.volume;
  mass.centre_of_mass = mean.centre_of_mass * scale;
  mass.inertia = mean.inertia * (density_ratio * std::pow(scale, 5));
  mass.principal_moments = mean.principal_moments * (density_ratio * std::pow(scale, 5));
  SeedBody body;
  const Eigen::Matrix3d axes = mass.principal_axes; // columns: principal axes in body frame
  for (size_t i = 0; i < spheres.size(); ++i) {
    body.shape.centres.push_back(axes.transpose() * (spheres.centres[i] - mass.centre_of_mass));
    body.shape.radii.push_back(spheres.radii[i]);
  }
  body.mass = mass.mass;
  body.principal_inertia = mass.principal_moments;
  body.principal_to_body = Eigen::Quaterniond(axes);
  body.equivalent_radius = equivalentRadius(mean_model, scale);
  body.axes = seeds::scaledAxes(mean_model.axes, scale);
  return body;
}

double equivalentRadius(const seeds::SeedModel& mean_model, double scale) {
  return scale * std::cbrt(3.0 * mean_model.mass.volume / (4.0 * std::numbers::pi));
}

machines::ContactPairCoefficients contactCoefficients(const soil::EepaParameters& pair) {
  return {pair.restitution, pair.sliding_friction, pair.rolling_friction};
}

machines::SeedBodyDescription bulletSeed(const SeedBody& body,
                                         const machines::BulletMaterial& material,
                                         const machines::RigidBodyState& body_frame_state) {
  machines::SeedBodyDescription description;
  description.shape = body.shape;
  description.mass = body.mass;
  description.principal_inertia = body.principal_inertia;
  description.material = material;
  description.initial = body_frame_state;
  description.initial.orientation = body_frame_state.orientation * body.principal_to_body;
  return description;
}

double lowestPoint(const SeedBody& body, const machines::RigidBodyState& state) {
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < body.shape.centres.size(); ++i)
    lowest = std::min(lowest, (state.position + state.orientation * body.shape.centres[i]).z() -
                                  body.shape.radii[i]);
  return lowest;
}

double highestPoint(const SeedBody& body, const machines::RigidBodyState& state) {
  double highest = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < body.shape.centres.size(); ++i)
    highest = std::max(highest, (state.position + state.orientation * body.shape.centres[i]).z() +
                                    body.shape.radii[i]);
  return highest;
}

} // namespace seedtwin
