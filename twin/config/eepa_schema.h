#pragma once
// The keys of one EEPA material pair (soil/contact/eepa_parameters.h), shared by every file
// that sets one: the layout's soil_soil and the variety files' seed_seed and seed_soil.

#include "soil/contact/eepa_parameters.h"
#include "twin/config/schema.h"

namespace seedtwin::config {

// The names of the pull-off rules (soil/contact/eepa_parameters.h), for every key that picks one.
inline std::vector<std::pair<std::string, soil::PullOffForceRule>> pullOffRuleNames() {
  return {{"contact_patch", soil::PullOffForceRule::ContactPatch},
          {"effective_radius", soil::PullOffForceRule::EffectiveRadius}};
}

template <class Root>
void describeEepaKeys(SectionBuilder<Root, soil::EepaParameters> section) {
  using soil::EepaParameters;
  using soil::RollingResistanceModel;
  section
      .number("restitution", &EepaParameters::restitution, units::none, openClosed(0, 1),
              "Coefficient of restitution e.")
      .number("sliding_friction", &EepaParameters::sliding_friction, units::none, atLeast(0),
              "Static friction mu_s.")
      .number("rolling_friction", &EepaParameters::rolling_friction, units::none, atLeast(0),
              "Rolling friction mu_r.")
      .number("constant_pull_off_force_n", &EepaParameters::constant_pull_off_force, units::newton,
              atMost(0), "Constant pull-off force f0 (an attraction: <= 0).")
      .number("surface_energy_jpm2", &EepaParameters::surface_energy, units::joule_per_m2,
              atLeast(0), "Surface energy gamma.")
      .number("plasticity_ratio", &EepaParameters::plasticity_ratio, units::none, closedOpen(0, 1),
              "Contact plasticity ratio lambda.")
      .number("slope_exponent", &EepaParameters::slope_exponent, units::none, closed(1, 2),
              "Loading exponent n (n0 in the paper's tables).")
      .number("tensile_exponent", &EepaParameters::tensile_exponent, units::none, closed(1, 2),
              "Adhesive exponent chi (n in the paper's tables).")
      .number("tangential_stiffness_multiplier", &EepaParameters::tangential_stiffness_multiplier,
              units::none, greaterThan(0), "Tangential stiffness over normal stiffness.")
      .choice("rolling_model", &EepaParameters::rolling_model,
              {{"constant_torque", RollingResistanceModel::ConstantTorque},
               {"elastic_plastic_spring", RollingResistanceModel::ElasticPlasticSpring}},
              "Rolling resistance model: type A (eq. 12) or type C (Ai et al. 2011).")
      .choice("pull_off_rule", &EepaParameters::pull_off_rule, pullOffRuleNames(),
              "How the surface energy gives the limit force (not printed in the paper): "
              "-(3/2) pi gamma a with a = sqrt(R* delta_max), or the JKR -(3/2) pi gamma R*.");
}

} // namespace seedtwin::config
