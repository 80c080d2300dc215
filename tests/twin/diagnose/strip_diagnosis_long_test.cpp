// Claim (issue "Diagnose", tests hide an effect), out of CI for its cost (label long, about
// two CPU-minutes at the screening fidelity; CI keeps the lateral-velocity case and the
// control): a tray cross slope hidden in twin-made strip data is named with its angle inside
// the reported interval. Last run in CI's slow set on 2026-12-13: -2.562 deg hidden, named
// -2.553 deg [-2.606, -2.493].

#include "strip_diagnosis_fixture.h"

namespace seedtwin::diagnose::testing {
namespace {

TEST(StripDiagnosis, FindsAHiddenTrayCrossSlope) {
  expectNamed(diagnoseHidden("tray_cross_slope", 12), "tray_cross_slope");
}

} // namespace
} // namespace seedtwin::diagnose::testing
