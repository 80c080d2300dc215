// The time step of SoilBed: velocity Verlet for spheres and rigid clumps, the health checks
// (docs/soil.md, "Integration" and "Health checks").

#include "soil/bed/soil_bed_helpers.h"
#include "soil/bed/soil_bed_impl.h"

#include <omp.h>

#include <cmath>
#include <sstream>
#include <string>

namespace seedtwin::soil {

namespace {

// q advanced by a rotation of angle |theta| about theta (world frame). A DEM step turns a
// particle by 1e-3 rad or less: there the series of cos(a/2) and sin(a/2)/a to a^6 are exact
// to round-off (next terms below 1e-19) and much cheaper than sincos.
Quaternion rotated(const Quaternion& orientation, const Vec3& theta) {
  const double angle_squared = theta.squaredNorm();
  if (angle_squared == 0.0) {
    return orientation;
  }
  double cos_half = 0.0;
  double sin_half_over_angle = 0.0;
  if (angle_squared < 1e-6) {
    const double a2 = 0.25 * angle_squared; // (angle / 2)^2
    cos_half = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0));
    sin_half_over_angle = 0.5 * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0)));
  } else {
    const double angle = std::sqrt(angle_squared);
    cos_half = std::cos(0.5 * angle);
    sin_half_over_angle = std::sin(0.5 * angle) / angle;
  }
  const Quaternion turn(cos_half, sin_half_over_angle * theta.x(), sin_half_over_angle * theta.y(),
                        sin_half_over_angle * theta.z());
  return (turn * orientation).normalized();
}

} // namespace

void SoilBed::Impl::updateSpheresOfBody(std::uint32_t body) {
  const std::uint32_t first = bodies.first_sphere[body];
  if (bodies.shape[body] == ParticleShape::Sphere) {
    spheres.position[first] = bodies.position[body];
    return;
  }
  const Eigen::Matrix3d& rotation = bodies.rotation[body];
  for (int member = 0; member < 3; ++member) {
    const Vec3 arm = rotation * clump.member_offsets[member];
    spheres.arm[first + member] = arm;
    spheres.position[first + member] = bodies.position[body] + arm;
  }
}

// ---------------------------------------------------------------------------------------
// integration: velocity Verlet (kick - drift - force - kick); rigid clumps rotate with the
// angular momentum kicked by the torque and the orientation turned by the angular velocity
// that this momentum gives in the current orientation (a symplectic splitting).
// ---------------------------------------------------------------------------------------

void SoilBed::Impl::kickBody(std::uint32_t body, double half_step) {
  bodies.velocity[body] += (half_step / bodies.mass[body]) * bodies.force[body];
  if (bodies.shape[body] == ParticleShape::Sphere) {
    bodies.angular_velocity[body] +=
        (half_step / bodies.principal_inertia[body].x()) * bodies.torque[body];
  } else {
    const Eigen::Matrix3d& rotation = bodies.rotation[body];
    const Vec3& inertia = bodies.principal_inertia[body];
    const Vec3 momentum =
        rotation * inertia.cwiseProduct(rotation.transpose() * bodies.angular_velocity[body]) +
        half_step * bodies.torque[body];
    bodies.angular_velocity[body] =
        rotation * (rotation.transpose() * momentum).cwiseQuotient(inertia);
  }
}

void SoilBed::Impl::kick(double half_step) {
  const std::size_t moving_count = moving_bodies.size();
#pragma omp parallel for schedule(static) num_threads(forceThreads())
  for (std::size_t k = 0; k < moving_count; ++k) {
    kickBody(moving_bodies[k], half_step);
  }
}

// The first half kick and the drift in one pass (each body's kick, then its drift: the same
// operations as two passes). Moves bodies and their spheres; returns the largest squared
// displacement of a sphere since the last neighbour rebuild.
double SoilBed::Impl::kickAndDrift() {
  const std::size_t moving_count = moving_bodies.size();
  double max_displacement_squared = 0.0;
  const int thread_count = forceThreads();
  std::vector<HealthFailure> failures(thread_count);
#pragma omp parallel num_threads(thread_count) reduction(max : max_displacement_squared)
  {
    HealthFailure& failure = failures[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < moving_count; ++k) {
      const std::uint32_t body = moving_bodies[k];
      kickBody(body, 0.5 * dt);
      const Vec3 step_displacement = dt * bodies.velocity[body];
      bodies.position[body] += step_displacement;
      if (bodies.shape[body] == ParticleShape::Clump3) {
        const Eigen::Matrix3d& rotation = bodies.rotation[body];
        const Vec3& inertia = bodies.principal_inertia[body];
        const Vec3 momentum =
            rotation * inertia.cwiseProduct(rotation.transpose() * bodies.angular_velocity[body]);
        // Turn with the angular velocity of the half-turned body (second order; a first-order
        // turn with the start value drifts the energy of a spinning clump).
        const Quaternion half_turned =
            rotated(bodies.orientation[body], 0.5 * dt * bodies.angular_velocity[body]);
        const Eigen::Matrix3d half_rotation = half_turned.toRotationMatrix();
        const Vec3 half_spin =
            half_rotation * (half_rotation.transpose() * momentum).cwiseQuotient(inertia);
        bodies.orientation[body] = rotated(bodies.orientation[body], dt * half_spin);
        bodies.rotation[body] = bodies.orientation[body].toRotationMatrix();
        const Eigen::Matrix3d& turned = bodies.rotation[body];
        bodies.angular_velocity[body] =
            turned * (turned.transpose() * momentum).cwiseQuotient(inertia);
      }
      const double step_length =
          step_displacement.norm() +
          (bodies.shape[body] == ParticleShape::Clump3
               ? dt * bodies.angular_velocity[body].norm() * clump.bounding_radius
               : 0.0);
      const double half_radius = 0.5 * bodies.sphere_radius[body];
      if (!(step_length <= half_radius) && (!failure.failed || body < failure.order)) {
        failure.failed = true;
        failure.order = body;
        failure.message = std::isfinite(step_length)
                              ? "soil particle " + std::to_string(bodies.id[body]) + " moved " +
                                    millimetres(step_length) +
                                    " in one step, more than half its radius (" +
                                    millimetres(half_radius) + ")"
                              : "soil particle " + std::to_string(bodies.id[body]) +
                                    " has a position or velocity that is not a number";
      }
      updateSpheresOfBody(static_cast<std::uint32_t>(body));
      const std::uint32_t first = bodies.first_sphere[body];
      for (std::uint32_t sphere = first; sphere < first + bodies.sphere_count[body]; ++sphere) {
        max_displacement_squared =
            std::max(max_displacement_squared,
                     (spheres.position[sphere] - spheres.reference[sphere]).squaredNorm());
      }
    }
  }
  for (HealthFailure& failure : failures) {
    if (failure.failed && (!health.failed || failure.order < health.order)) {
      health = failure;
      health.order = 0; // motion failures come first
    }
  }
  return max_displacement_squared;
}

void SoilBed::Impl::checkHealth() {
  if (!health.failed) {
    return;
  }
  std::ostringstream message;
  message << "soil bed stopped at step " << step_count << " (t = " << time
          << " s): " << health.message << ". Remedy: reduce the time step (now " << dt
          << " s; soil.time_step_s or soil.rayleigh_fraction), and check the initial state for "
             "overlapping particles or particles inside a wall.";
  health = HealthFailure{};
  throw SoilBedHealthError(message.str());
}

void SoilBed::Impl::step() {
  if (rebuild_needed) {
    rebuild();
  }
  if (forces_from_snapshot) {
    forces_valid = true; // the snapshot carried the forces of its last evaluation
    forces_from_snapshot = false;
  }
  if (!forces_valid) {
    computeForces();
    checkHealth();
  }
  const auto start = Clock::now();
  const double max_displacement_squared = kickAndDrift();
  timings.integration += secondsSince(start);
  checkHealth();

  bool external_moved = false;
  for (ExternalBody& external : externals) {
    if (!external.alive) {
      continue;
    }
    // A body placed at the step's end is already there. (When the forces were invalid, the
    // evaluation at the top of this step also saw it there, v dt ahead of the grains; that
    // happens only on a window's first step, where the twin's seed is 3 mm above the soil or,
    // on a window opened at the edge of the last, off by about 1e-7 m.)
    if (external.state_at_step_end) {
      external.state_at_step_end = false;
    } else {
      external.state.position += dt * external.state.velocity;
      external.state.orientation =
          rotated(external.state.orientation, dt * external.state.angular_velocity);
    }
    if (active_distance > 0.0) {
      const double moved =
          movedSince(external, external.reference_position, external.reference_orientation);
      external_moved = external_moved || moved > 0.5 * settings.verlet_skin;
    }
  }
  const double half_skin = 0.5 * settings.verlet_skin;
  if (rebuild_needed || external_moved || max_displacement_squared > half_skin * half_skin) {
    rebuild();
  }
  computeForces();
  const auto second_kick = Clock::now();
  kick(0.5 * dt);
  timings.integration += secondsSince(second_kick);
  ++step_count;
  time += dt;
  checkHealth();
}

} // namespace seedtwin::soil
