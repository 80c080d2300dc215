#pragma once
// Shared by the diagnosis tests on twin-made strip data (strip_diagnosis_test.cpp, CI label
// slow; strip_diagnosis_long_test.cpp, label long): hide one effect of the catalog in
// synthetic strip data and diagnose it against the baseline over the whole catalog.

#include "twin/diagnose/diagnosis_problem.h"
#include "twin/diagnose/effect_catalog.h"
#include "twin/diagnose/measured_data.h"
#include "twin/diagnose/synthetic_data.h"
#include <algorithm>
#include <gtest/gtest.h>
#include <iostream>

namespace seedtwin::diagnose::testing {

struct Trial {
  HiddenEffect hidden;
  Diagnosis diagnosis;
  DiagnosisProblem problem;
  DiagnosisSettings settings;
};

inline Trial diagnoseHidden(const std::string& effect, std::uint64_t seed) {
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

inline void expectNamed(const Trial& trial, const std::string& effect) {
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

} // namespace seedtwin::diagnose::testing
