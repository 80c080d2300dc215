#include "twin/validation/validation_runs.h"

#include "twin/piling_experiment.h"
#include "twin/strip_report.h"
#include "twin/sweep/grid.h"
#include "twin/throwing_experiment.h"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <numbers>

namespace seedtwin::validation {

namespace {

constexpr double kMillimetres = 1e3; // per m
constexpr double kDegrees = 180.0 / std::numbers::pi;

std::vector<std::string>
assignments(const std::vector<std::pair<std::string, std::string>>& point) {
  std::vector<std::string> result;
  for (const auto& [key, value] : point)
    result.push_back(key + "=" + value);
  return result;
}

ConditionMeasurements runThrowing(const PlannedCondition& planned, const PatchProvider& patches,
                                  const TwinOptionsFor& options) {
  const Layout& layout = planned.experiment.layout.bound.settings;
  const ThrowingRun run =
      runThrowingTest(layout, planned.experiment.species(), patches, options(planned.seedOf(0)));
  ConditionMeasurements measurements;
  for (const ThrowRecord& record : run.throws) {
    measurements.replicates[Measure::Bounce].push_back(record.bounce * kMillimetres);
    measurements.replicates[Measure::Roll].push_back(record.roll * kMillimetres);
    measurements.not_settled += record.settled ? 0 : 1;
  }
  return measurements;
}

ConditionMeasurements runPiling(const PlannedCondition& planned, const TwinOptionsFor& options) {
  const Layout& layout = planned.experiment.layout.bound.settings;
  const PilingRun run =
      runPilingTest(layout, planned.experiment.species(), options(planned.seedOf(0)));
  ConditionMeasurements measurements;
  std::vector<std::string> heaps;
  for (const PileRecord& pile : run.piles) {
    measurements.replicates[Measure::Angle].push_back(pile.angle * kDegrees);
    measurements.not_settled += pile.settled ? 0 : 1;
    heaps.push_back(fmt::format("{} seeds out, {} profile bins fitted{}; the outflow alone "
                                "{:.2f} deg from {} bins",
                                pile.seeds_out, pile.bins_fitted,
                                pile.bins_fitted == 0 ? " (no heap formed: angle 0)" : "",
                                pile.outflow_angle * kDegrees, pile.outflow_bins_fitted));
  }
  // Whether a heap formed at all is part of the finding, not only its angle.
  measurements.note = "heaps: " + fmt::format("{}", fmt::join(heaps, "; "));
  return measurements;
}

ConditionMeasurements runStrip(const PlannedCondition& planned, const ValidationPlan& plan,
                               const PatchProvider& patches, const TwinOptionsFor& options) {
  const Layout& layout = planned.experiment.layout.bound.settings;
  ConditionMeasurements measurements;
  for (int replicate = 0; replicate < plan.strip_replicates; ++replicate) {
    // Replicate r of a point draws its seeds from (seed, point, r), as a sweep does.
    const StripRunResult result = runStripTwin(layout, planned.experiment.species(), patches,
                                               options(planned.seedOf(replicate)));
    const StripSummary summary = summariseStrip(layout, result);
    measurements.replicates[Measure::RelativeWidth].push_back(summary.lateral.relative_width *
                                                              kMillimetres);
    measurements.replicates[Measure::LateralSd].push_back(summary.lateral.standard_deviation *
                                                          kMillimetres);
    measurements.replicates[Measure::DeviatingShare].push_back(summary.lateral.deviating_fraction *
                                                               100.0);
    measurements.not_settled += summary.seeds - summary.settled;
  }
  return measurements;
}

} // namespace

std::uint64_t PlannedCondition::seedOf(int replicate) const {
  return sweep::runSeed(validation_seed, condition.point(), replicate);
}

std::string fidelityName(Fidelity fidelity) {
  return fidelity == Fidelity::Rigid ? "rigid" : "dem";
}

ValidationPlan fullPlan(const PaperValues& paper) {
  ValidationPlan plan;
  plan.fidelity = Fidelity::Dem;
  plan.piling_replicates = paper.replicates.piling;
  plan.throwing_replicates = paper.replicates.throwing;
  plan.strip_replicates = paper.replicates.strip;
  return plan;
}

ValidationPlan quickPlan(const PaperValues& paper) {
  ValidationPlan plan;
  plan.fidelity = Fidelity::Rigid;
  plan.quick = true;
  // Drops and strip runs on the rigid soil take milliseconds per seed: the paper's counts.
  plan.throwing_replicates = paper.replicates.throwing;
  plan.strip_replicates = paper.replicates.strip;
  plan.piling_replicates = 2;
  // A heap of 250 seeds takes minutes of Bullet; 20 seeds take about 15 s.
  plan.piling_seed_count = 20;
  plan.piling_varieties = {"SN42"};
  return plan;
}

std::string layoutOf(Experiment experiment) {
  switch (experiment) {
  case Experiment::Piling:
    return "configs/piling_test.yaml";
  case Experiment::Throwing:
    return "configs/throwing_test.yaml";
  case Experiment::Strip:
    return "configs/strip_width_bench.yaml";
  }
  return "";
}

std::vector<std::string> conditionOverrides(const Condition& condition,
                                            const ValidationPlan& plan) {
  std::vector<std::string> overrides = assignments(condition.point());
  switch (condition.experiment) {
  case Experiment::Piling:
    // The heap rests on a rigid soil plane at every fidelity (twin/piling_experiment.h).
    overrides.push_back(fmt::format("piling.replicates={}", plan.piling_replicates));
    if (plan.piling_seed_count)
      overrides.push_back(fmt::format("piling.seed_count={}", *plan.piling_seed_count));
    break;
  case Experiment::Throwing:
    overrides.push_back(fmt::format("throwing.replicates={}", plan.throwing_replicates));
    break;
  case Experiment::Strip:
    break;
  }
  if (condition.experiment != Experiment::Piling)
    overrides.push_back("tray.soil_model=" + fidelityName(plan.fidelity));
  return overrides;
}

bool planRuns(const ValidationPlan& plan, const Condition& condition) {
  if (condition.experiment != Experiment::Piling || plan.piling_varieties.empty())
    return true;
  return std::find(plan.piling_varieties.begin(), plan.piling_varieties.end(), condition.variety) !=
         plan.piling_varieties.end();
}

std::vector<PlannedCondition> planConditions(const std::vector<Condition>& conditions,
                                             const ValidationPlan& plan, std::uint64_t seed) {
  std::vector<PlannedCondition> planned;
  for (const Condition& condition : conditions) {
    if (!planRuns(plan, condition))
      continue;
    planned.push_back(
        {condition,
         loadStripExperiment(layoutOf(condition.experiment), conditionOverrides(condition, plan)),
         seed});
  }
  return planned;
}

ConditionMeasurements runCondition(const PlannedCondition& planned, const ValidationPlan& plan,
                                   const PatchProvider& patches, const TwinOptionsFor& options) {
  ConditionMeasurements measurements;
  switch (planned.condition.experiment) {
  case Experiment::Piling:
    measurements = runPiling(planned, options);
    if (plan.piling_seed_count)
      measurements.note +=
          fmt::format("; {} seeds per heap (the shipped layout pours {})", *plan.piling_seed_count,
                      loadStripExperiment(layoutOf(Experiment::Piling), {})
                          .layout.bound.settings.piling.seed_count);
    break;
  case Experiment::Throwing:
    measurements = runThrowing(planned, patches, options);
    break;
  case Experiment::Strip:
    measurements = runStrip(planned, plan, patches, options);
    break;
  }
  return measurements;
}

} // namespace seedtwin::validation
