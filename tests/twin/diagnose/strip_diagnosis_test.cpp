// Claims of `seedtwin diagnose` on the twin itself (issue "Diagnose", tests hide an effect):
// strip data made by the twin with one effect of the catalog switched on at a value drawn
// (seeded) from its physical range, plus the camera's 0.5 mm position error, diagnosed
// against the baseline model over the whole catalog: the hidden effect is named, its value
// lies inside the reported 95 % interval, and the held-out error shrinks. Screening fidelity
// (the rolling rigid soil of configs/diagnosis_strip.yaml) and a reduced design (3 belt
// speeds x 3 replicates x 20 seeds) keep the diagnosis to a few minutes on 2 cores; the
// confusion study over all ten effects is bench/diagnose_confusion. The hidden tray cross
// slope and the control on baseline data run outside CI (strip_diagnosis_long_test.cpp,
// label long) to keep CI under 20 minutes; in CI, Diagnose.BaselineDataNamesNoEffect
// (diagnosis_test.cpp) checks on the closed-form bench that baseline data names nothing.

#include "strip_diagnosis_fixture.h"

namespace seedtwin::diagnose::testing {
namespace {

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

} // namespace
} // namespace seedtwin::diagnose::testing
