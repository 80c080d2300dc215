// Claims (issue "Diagnose", tests hide an effect), out of CI for their cost (label long, two
// to five CPU-minutes each at the screening fidelity; CI keeps the lateral-velocity case):
// - a tray cross slope hidden in twin-made strip data is named with its angle inside the
//   reported interval. Last run in CI's slow set on 2026-12-13: -2.562 deg hidden, named
//   -2.553 deg [-2.606, -2.493];
// - the control: data from the baseline itself names no effect, and no candidate explains it
//   much better than the baseline (best score below 10). In CI until 24 Dec 2026 (passed,
//   about 270 CPU-s on the 2-core machine); CI keeps its closed-form counterpart,
//   Diagnose.BaselineDataNamesNoEffect.

#include "strip_diagnosis_fixture.h"

namespace seedtwin::diagnose::testing {
namespace {

TEST(StripDiagnosis, FindsAHiddenTrayCrossSlope) {
  expectNamed(diagnoseHidden("tray_cross_slope", 12), "tray_cross_slope");
}

TEST(StripDiagnosis, BaselineDataNamesNoEffect) {
  const Trial trial = diagnoseHidden("", 13);
  EXPECT_FALSE(trial.diagnosis.named.has_value()) << trial.diagnosis.verdict;
  EXPECT_LT(trial.diagnosis.candidates.at(0).score, 10.0);
}

} // namespace
} // namespace seedtwin::diagnose::testing
