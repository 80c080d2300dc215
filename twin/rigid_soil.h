#pragma once
// The rigid-soil fidelity (tray.soil_model: rigid): what stands in for the EEPA bed when the
// soil is a rigid surface. Restitution, sliding and rolling friction of the seed-soil pair
// (paper Table 9) go to Bullet's contact; this header adds the one thing Bullet's contact has
// no term for, the seed-soil adhesion. Units SI.
//
// Assumption (the paper is silent; a lumped model of ours): while the seed touches the soil it
// is pulled into it by the JKR pull-off force of one contact, F = (3/2) pi gamma R* (Johnson,
// Kendall and Roberts 1971; the JKR-like f_min rule of soil/contact/eepa.h), with R* the
// effective radius of the seed on one soil grain (1/R* = 1/R_seed + 2/d_grain): the seed
// rests on grain-sized asperities, not on a flat. For SN42 (R 3.6 mm) on 1 mm grains with
// gamma = 0.5 J/m^2 (Table 9) this is 1.0 mN, about 0.4 seed weights; it adds to the normal
// force, so to the sliding and rolling resistance, and it holds slow bounces down.

#include "machines/rigid_world.h"
#include "machines/seedbed_belt_settings.h"

#include <numbers>

namespace seedtwin {

// Bullet's seed-soil coefficients at the rigid fidelity: the effective restitution and
// rolling friction fitted to the paper's SN42 bounce (tray.rigid, docs/fidelity.md) with the
// pair's sliding friction (paper Table 9); `rolling_multiplier` is the rolling-resistance
// effect's factor (1 when it is off). The piling test's heap rests on the same surface.
inline machines::ContactPairCoefficients
rigidSoilCoefficients(const machines::RigidSoilContact& rigid, double sliding_friction,
                      double rolling_multiplier = 1.0) {
  return {rigid.restitution, sliding_friction, rigid.rolling_friction * rolling_multiplier};
}

// N, pulling the seed into the soil while it touches it.
inline double rigidSoilPullOff(double surface_energy, double seed_radius, double grain_diameter) {
  const double effective_radius = 1.0 / (1.0 / seed_radius + 2.0 / grain_diameter);
  return 1.5 * std::numbers::pi * surface_energy * effective_radius;
}

// A seed whose lowest point is within this gap of the rigid soil touches it, m (Bullet keeps
// resting contacts within a few micrometres; the range covers its contact margin).
constexpr double kRigidSoilTouchGap = 1.0e-4;

} // namespace seedtwin
