#pragma once
// "Measured" data made by the twin itself, for the diagnosis's own tests and the confusion
// benchmark: one effect of the catalog switched on at a value drawn from its range, the
// camera's position error added, written in the measured-data format (docs/measured-data.md)
// so it goes through the same reader as real data.

#include "twin/diagnose/diagnosis.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace seedtwin::diagnose {

struct SyntheticStripSettings {
  std::string layout_path = "configs/diagnosis_strip.yaml";
  std::vector<std::string> overrides; // the hidden effect, and anything else
  std::string variety = "SN42";
  std::vector<double> belt_speeds{0.5, 0.75, 1.0, 1.25, 1.5}; // m/s
  int replicates = 3;
  double position_error = 0.5e-3; // m
  bool impacts = false;           // write impact_x_mm, impact_y_mm
  std::uint64_t seed = 1;
};

std::string syntheticStripCsv(const SyntheticStripSettings& settings);

struct HiddenEffect {
  std::string effect;
  double value = 0.0;
  std::vector<std::string> overrides;
};

// A value from the far 40-100 % of the candidate's range, seen from its baseline (either side
// when the baseline lies inside the range); a discrete candidate is simply switched on.
HiddenEffect drawHiddenEffect(const Candidate& candidate, std::mt19937_64& random);

} // namespace seedtwin::diagnose
