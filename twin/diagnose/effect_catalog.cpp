#include "twin/diagnose/effect_catalog.h"

namespace seedtwin::diagnose {

namespace {

Candidate continuous(std::string effect, std::string parameter, std::string unit, double baseline,
                     double low, double high, std::vector<std::string> fixed = {}) {
  Candidate candidate;
  candidate.key = "effects." + effect + "." + parameter;
  candidate.effect = std::move(effect);
  candidate.parameter = std::move(parameter);
  candidate.unit = std::move(unit);
  candidate.baseline = baseline;
  candidate.low = low;
  candidate.high = high;
  candidate.fixed_overrides = std::move(fixed);
  return candidate;
}

Candidate sphereShape() {
  Candidate candidate;
  candidate.effect = "seed_shape";
  candidate.parameter = "model";
  candidate.key = "effects.seed_shape.model";
  candidate.unit = "(0 = clump, 1 = sphere)";
  candidate.discrete = true;
  candidate.low = 0.0;
  candidate.high = 1.0;
  candidate.fixed_overrides = {"effects.seed_shape.model=sphere"};
  return candidate;
}

} // namespace

std::vector<Candidate> stripCandidates() {
  return {
      continuous("air_drag", "drag_coefficient", "1", 0.0, 0.0, 2.0),
      continuous("release_spin", "rate_radps", "rad/s", 0.0, -50.0, 50.0),
      continuous("release_jitter", "sd_s", "s", 0.0, 0.0, 0.01),
      continuous("lateral_release_velocity", "sd_mps", "m/s", 0.0, 0.0, 0.1),
      continuous("belt_speed_ripple", "amplitude", "1", 0.0, 0.0, 0.1,
                 {"effects.belt_speed_ripple.frequency_hz=5"}),
      continuous("tray_cross_slope", "angle_deg", "deg", 0.0, -5.0, 5.0),
      continuous("soil_roughness", "amplitude_mm", "mm", 0.0, 0.0, 1.5,
                 {"effects.soil_roughness.correlation_length_mm=20"}),
      continuous("soil_cohesion", "multiplier", "1", 1.0, 0.0, 6.0),
      continuous("rolling_resistance", "multiplier", "1", 1.0, 0.5, 2.0),
      sphereShape(),
  };
}

std::vector<Candidate> throwingCandidates() {
  return {
      continuous("air_drag", "drag_coefficient", "1", 0.0, 0.0, 2.0),
      continuous("soil_roughness", "amplitude_mm", "mm", 0.0, 0.0, 1.5,
                 {"effects.soil_roughness.correlation_length_mm=20"}),
      continuous("soil_cohesion", "multiplier", "1", 1.0, 0.0, 6.0),
      continuous("rolling_resistance", "multiplier", "1", 1.0, 0.5, 2.0),
      sphereShape(),
  };
}

} // namespace seedtwin::diagnose
