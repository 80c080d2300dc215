#pragma once
// Stages shared by the contact laws after the normal force: the incremental tangential spring
// with its dashpot and Coulomb cap, and rolling resistance.
//
// Tangential (paper eqs. 6-11; Cundall and Strack 1979):
//   f_ts = R(f_ts,prev) - k_t v_t dt                              (eqs. 7-8, incremental)
//   f_td = -c_t v_t,  c_t = 2 zeta sqrt(m* k_t)                   (eqs. 9-10)
//   |f_ts + f_td| <= f_ct                                         (eq. 11; f_ct from the law)
// v_t = v_rel - (v_rel . n) n the tangential relative velocity at the contact point, m/s;
// k_t tangential stiffness, N/m; f_ct the Coulomb limit, N. R() turns the stored spring into the
// current tangent plane: it removes the component along the current normal n, turns it about n
// by (omega_mean . n) dt (the pair's rigid twist), and keeps its magnitude (so a rigidly rotated
// contact keeps its spring; LIGGGHTS does the first and last parts). While sliding, the total
// force is f_ct along the trial force and the stored spring becomes that force (no dashpot), so
// a reversal unloads elastically from the friction force.
//
// Rolling resistance (Ai, Chen, Rotter, Ooi 2011, Powder Technol. 206:269), on the rolling part
// of the relative angular velocity w_r = w_rel - (w_rel . n) n:
//   type A (paper eq. 12): M_r = -mu_r R* |f| w_r / |w_r|
//   type C: M_k = R(M_k,prev) - k_r w_r dt, k_r = 2.25 k_n mu_r^2 R*^2, capped at mu_r R* |f|;
//           dashpot M_d = -eta_r 2 sqrt(I_r k_r) w_r, off while the spring is at its cap.
// |f| the normal force magnitude the law chooses, N; k_n the normal (secant) stiffness, N/m.

#include "soil/contact/contact.h"
#include "soil/contact/eepa_parameters.h"

#include <cmath>

namespace seedtwin::soil {

// R(): a stored spring turned into the tangent plane of `normal`, magnitude kept.
inline Vec3 turnIntoTangentPlane(const Vec3& stored, const ContactKinematics& kinematics);

struct TangentialStage {
  Vec3 force = Vec3::Zero();  // f_t on body i, N
  Vec3 spring = Vec3::Zero(); // f_ts to store, N
};

inline TangentialStage tangentialForce(const Vec3& stored_spring,
                                       const ContactKinematics& kinematics, double stiffness,
                                       double damping_coefficient, double coulomb_limit);

struct RollingStage {
  Vec3 torque = Vec3::Zero(); // M_r on body i, N m
  Vec3 spring = Vec3::Zero(); // type-C spring torque M_k to store, N m
};

struct RollingResistance {
  RollingResistanceModel model = RollingResistanceModel::ConstantTorque;
  double friction = 0.0;      // mu_r, 1
  double damping_ratio = 0.0; // eta_r (type C only), 1
};

inline RollingStage rollingTorque(const RollingResistance& rolling, const Vec3& stored_spring,
                                  const ContactKinematics& kinematics,
                                  double normal_force_magnitude, double normal_stiffness);

// Definitions inline: the bed's force loop calls these once per contact and per step.

inline Vec3 turnIntoTangentPlane(const Vec3& stored, const ContactKinematics& kinematics) {
  const double stored_squared = stored.squaredNorm();
  if (stored_squared == 0.0) {
    return Vec3::Zero();
  }
  const Vec3& normal = kinematics.normal;
  Vec3 in_plane = stored - stored.dot(normal) * normal;
  // Twist about the normal by the pair's mean spin; first order, the rescale below makes it an
  // exact rotation by atan(angle), within angle^3/3 of the true one (angle ~ 1e-5 per step).
  const double twist_angle = kinematics.mean_angular_velocity.dot(normal) * kinematics.dt;
  in_plane += twist_angle * normal.cross(in_plane);
  const double in_plane_squared = in_plane.squaredNorm();
  if (in_plane_squared == 0.0) {
    return Vec3::Zero();
  }
  return in_plane * std::sqrt(stored_squared / in_plane_squared);
}

// Always inlined: GCC left it a call in eepaContact, which passes and returns it through
// memory once per contact and step. Inlining changes no operation.
[[gnu::always_inline]] inline TangentialStage
tangentialForce(const Vec3& stored_spring, const ContactKinematics& kinematics, double stiffness,
                double damping_coefficient, double coulomb_limit) {
  const Vec3& normal = kinematics.normal;
  const Vec3 tangential_velocity =
      kinematics.relative_velocity - kinematics.relative_velocity.dot(normal) * normal;
  const Vec3 spring = turnIntoTangentPlane(stored_spring, kinematics) -
                      stiffness * kinematics.dt * tangential_velocity;
  const Vec3 trial_force = spring - damping_coefficient * tangential_velocity;
  const double trial_squared = trial_force.squaredNorm();
  if (trial_squared <= coulomb_limit * coulomb_limit) {
    return TangentialStage{trial_force, spring};
  }
  // Sliding: the friction force along the trial force; the spring holds exactly that force.
  const Vec3 sliding_force = trial_force * (coulomb_limit / std::sqrt(trial_squared));
  return TangentialStage{sliding_force, sliding_force};
}

inline RollingStage rollingTorque(const RollingResistance& rolling, const Vec3& stored_spring,
                                  const ContactKinematics& kinematics,
                                  double normal_force_magnitude, double normal_stiffness) {
  if (rolling.friction == 0.0) {
    return RollingStage{};
  }
  const Vec3& normal = kinematics.normal;
  const Vec3 rolling_velocity = kinematics.relative_angular_velocity -
                                kinematics.relative_angular_velocity.dot(normal) * normal;
  const double arm =
      kinematics.rolling_arm > 0.0 ? kinematics.rolling_arm : kinematics.effective_radius;
  const double limit = rolling.friction * arm * normal_force_magnitude;
  switch (rolling.model) {
  case RollingResistanceModel::ConstantTorque: {
    const double speed_squared = rolling_velocity.squaredNorm();
    if (speed_squared == 0.0) {
      return RollingStage{};
    }
    return RollingStage{-limit / std::sqrt(speed_squared) * rolling_velocity, Vec3::Zero()};
  }
  case RollingResistanceModel::ElasticPlasticSpring:
    break;
  }
  const double radius = kinematics.effective_radius;
  const double rolling_stiffness =
      2.25 * normal_stiffness * rolling.friction * rolling.friction * radius * radius;
  const Vec3 spring = turnIntoTangentPlane(stored_spring, kinematics) -
                      rolling_stiffness * kinematics.dt * rolling_velocity;
  const double spring_squared = spring.squaredNorm();
  if (spring_squared > limit * limit) {
    const Vec3 capped = spring * (limit / std::sqrt(spring_squared));
    return RollingStage{capped, capped};
  }
  const double damping_coefficient =
      rolling.damping_ratio > 0.0
          ? 2.0 * rolling.damping_ratio * std::sqrt(kinematics.rolling_inertia * rolling_stiffness)
          : 0.0;
  return RollingStage{spring - damping_coefficient * rolling_velocity, spring};
}

} // namespace seedtwin::soil
