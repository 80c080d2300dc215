#pragma once
// The twin runs behind `seedtwin validate`: each condition the paper's values need
// (paper_values.h), run through the shipped experiment layouts at the paper's settings, read
// off into replicate values in the paper's units.
//
// Fidelity. `dem` runs the layouts as shipped (the EEPA soil bed under every seed-soil
// contact, 60-150 CPU s per seed); `rigid` sets tray.soil_model = rigid (the soil as a rigid
// plane carrying the seed-soil coefficients of Table 9 and a JKR pull-off, milliseconds per
// seed). The piling test always rests its heap on a rigid soil plane
// (twin/piling_experiment.h). Seeds: each run's seed is sweep::runSeed of the validation's
// seed, the condition's layout point and the replicate, so a condition gives the same
// numbers whatever else is run.

#include "twin/strip_experiment.h"
#include "twin/strip_twin.h"
#include "twin/validation/paper_values.h"
#include "twin/validation/validation.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace seedtwin::validation {

enum class Fidelity { Rigid, Dem };
std::string fidelityName(Fidelity fidelity);

struct ValidationPlan {
  Fidelity fidelity = Fidelity::Dem;
  bool quick = false;
  int piling_replicates = 3; // heaps per variety
  int throwing_replicates = 5;
  int strip_replicates = 3;
  std::optional<int> piling_seed_count;      // unset: the layout's piling.seed_count
  std::vector<std::string> piling_varieties; // empty: every variety the values name
};

// The paper's replicate counts and the layouts as shipped (DEM).
ValidationPlan fullPlan(const PaperValues& paper);
// For CI: rigid soil, the paper's drops and strip runs, two SN42 heaps of 20 seeds.
ValidationPlan quickPlan(const PaperValues& paper);

// The shipped layout a condition runs ("configs/throwing_test.yaml").
std::string layoutOf(Experiment experiment);
// The `--set` assignments of a condition under a plan (its point, fidelity, replicates).
std::vector<std::string> conditionOverrides(const Condition& condition, const ValidationPlan& plan);
// Whether the plan runs the condition (quick runs heaps of SN42 only).
bool planRuns(const ValidationPlan& plan, const Condition& condition);

struct PlannedCondition {
  Condition condition;
  StripExperiment experiment;        // loaded and checked
  std::uint64_t validation_seed = 0; // the global --seed
  // sweep::runSeed(validation_seed, condition.point(), replicate): replicate r of a strip
  // condition is one run; a throwing condition's drops and a piling condition's heaps run
  // together from replicate 0's seed.
  std::uint64_t seedOf(int replicate) const;
};

// Every condition the plan runs, its layout loaded and checked before anything runs
// (throws config::ConfigError for a bad one).
std::vector<PlannedCondition> planConditions(const std::vector<Condition>& conditions,
                                             const ValidationPlan& plan, std::uint64_t seed);

// The twin's options for a run of the given seed (threads, progress line), from the caller.
using TwinOptionsFor = std::function<TwinRunOptions(std::uint64_t seed)>;

// Runs a condition's replicates and reads off its measures (bounce and roll in mm for the
// throwing test, angle in deg for the heaps, relative width and lateral SD in mm and the
// deviating share in % for the strip).
ConditionMeasurements runCondition(const PlannedCondition& planned, const ValidationPlan& plan,
                                   const PatchProvider& patches, const TwinOptionsFor& options);

} // namespace seedtwin::validation
