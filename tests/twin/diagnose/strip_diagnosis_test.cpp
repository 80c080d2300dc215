// Claims of `seedtwin diagnose` on the twin itself (issue "Diagnose", tests hide an effect):
// strip data made by the twin with one effect of the catalog switched on at a value drawn
// (seeded) from its physical range, plus the camera's 0.5 mm position error, diagnosed
// against the baseline model over the whole catalog: the hidden effect is named, its value
// lies inside the reported 95 % interval, and the held-out error shrinks. Data from the
// baseline itself names no effect. Screening fidelity (rigid soil, configs/diagnosis_strip.yaml)
// and a reduced design (3 belt speeds x 3 replicates x 20 seeds) keep each diagnosis near a
// minute; the confusion study over all ten effects is bench/diagnose_confusion.

#include "twin/diagnose/diagnosis_problem.h"
#include "twin/diagnose/effect_catalog.h"
#include "twin/diagnose/measured_data.h"
#include "twin/diagnose/synthetic_data.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace seedtwin::diagnose {
namespace {

struct Trial {
  HiddenEffect hidden;
  Diagnosis diagnosis;
  DiagnosisProblem problem;
  DiagnosisSettings settings;
};

Trial diagnoseHidden(const std::string& effect, std::uint64_t seed) {
  Trial trial;
  std::vector<Candidate> catalog = stripCandidates();
  SyntheticStripSettings synthetic;
  synthetic.belt_speeds = {0.5, 1.0, 1.5};
  synthetic.replicates = 3;
  synthetic.overrides = {"seeds.max_count=20"};
  synthetic.seed = seed;
  if (!effect.empty()) {
    const auto candidate = std::find_if(catalog.begin(), catalog.end(),
                                        [&](const Candidate& c) { return c.effect == effect; });
    std::mt19937_64 random(seed);
    trial.hidden = drawHiddenEffect(*candidate, random);
    synthetic.overrides.insert(synthetic.overrides.end(), trial.hidden.overrides.begin(),
                               trial.hidden.overrides.end());
    std::cout << "hidden " << effect << " = " << trial.hidden.value << " (seed " << seed << ")\n";
  }
  const MeasuredData data = parseMeasuredData(syntheticStripCsv(synthetic), "synthetic.csv");
  ProblemSettings problem_settings;
  problem_settings.layout_path = synthetic.layout_path;
  problem_settings.layout_overrides = {"seeds.max_count=20"};
  trial.problem = stripProblem(data, problem_settings);
  const DiagnosisProblem& problem = trial.problem;
  DiagnosisSettings& settings = trial.settings;
  settings.simulated_replicates = 3;
  settings.grid_values = 5;
  settings.refine_values = 4;
  settings.refine_candidates = 2;
  settings.threads = 2;
  settings.seed = seed + 101;
  trial.diagnosis = diagnose(problem.observables, problem.conditions, problem.simulate,
                             problem.candidates, settings);
  std::cout << trial.diagnosis.verdict << "\n";
  return trial;
}

void expectNamed(const Trial& trial, const std::string& effect) {
  const Diagnosis& diagnosis = trial.diagnosis;
  ASSERT_TRUE(diagnosis.named.has_value()) << diagnosis.verdict;
  const CandidateResult& named = diagnosis.candidates[*diagnosis.named];
  EXPECT_EQ(named.candidate.effect, effect);
  EXPECT_LE(named.interval_low, trial.hidden.value);
  EXPECT_GE(named.interval_high, trial.hidden.value);
  EXPECT_LT(named.heldout_chi2, diagnosis.baseline_heldout_chi2);
  // The gain in the observable's units: the observable the effect acts on is predicted at
  // least 30 % better on held-out conditions (the others stay at their noise).
  double best_gain = 0.0;
  for (std::size_t k = 0; k < diagnosis.observables.size(); ++k)
    best_gain =
        std::max(best_gain, 1.0 - named.heldout_error[k] / diagnosis.baseline_heldout_error[k]);
  EXPECT_GT(best_gain, 0.3);
}

TEST(StripDiagnosis, FindsAHiddenLateralReleaseVelocity) {
  const Trial trial = diagnoseHidden("lateral_release_velocity", 11);
  expectNamed(trial, "lateral_release_velocity");
  // Confirmed on a fresh sample (new run seeds) at the slowest and fastest speed: the lateral
  // SD, which the effect widens, is predicted better by the extended model. (`diagnose
  // --confirm` does the same at the DEM fidelity; here the screening's own fidelity keeps the
  // test at seconds.)
  ASSERT_TRUE(trial.diagnosis.named.has_value());
  DiagnosisSettings fresh = trial.settings;
  fresh.seed += 7777;
  const Confirmation confirmation =
      confirmCause(trial.diagnosis, trial.diagnosis.candidates[*trial.diagnosis.named],
                   spreadConditions(trial.diagnosis.conditions.size(), 2),
                   std::vector<bool>(trial.diagnosis.observables.size(), true),
                   trial.problem.simulate, "rigid", fresh);
  EXPECT_TRUE(confirmation.confirmed);
  EXPECT_LT(confirmation.extended_chi2, confirmation.baseline_chi2);
  const auto lateral_sd =
      std::find_if(trial.diagnosis.observables.begin(), trial.diagnosis.observables.end(),
                   [](const Observable& observable) { return observable.name == "lateral_sd"; });
  const auto k = static_cast<std::size_t>(lateral_sd - trial.diagnosis.observables.begin());
  std::cout << "confirmation: lateral SD error " << confirmation.baseline_error[k] * 1e3
            << " mm (baseline), " << confirmation.extended_error[k] * 1e3 << " mm (extended)\n";
  EXPECT_LT(confirmation.extended_error[k], 0.5 * confirmation.baseline_error[k]);
}

TEST(StripDiagnosis, FindsAHiddenTrayCrossSlope) {
  expectNamed(diagnoseHidden("tray_cross_slope", 12), "tray_cross_slope");
}

TEST(StripDiagnosis, BaselineDataNamesNoEffect) {
  const Trial trial = diagnoseHidden("", 13);
  EXPECT_FALSE(trial.diagnosis.named.has_value()) << trial.diagnosis.verdict;
  EXPECT_LT(trial.diagnosis.candidates.at(0).score, 10.0);
}

} // namespace
} // namespace seedtwin::diagnose
