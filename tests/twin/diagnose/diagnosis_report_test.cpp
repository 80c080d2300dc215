// Claims of the diagnosis report (twin/diagnose/diagnosis_report.h) about the confirmation of a
// named cause: a confirmation that ran gives its chi^2 and per-observable errors in the
// observable's unit; one that stopped (a DEM health check, say) says so and what stopped it,
// in report.md and in report.json's `confirmation.failure`, and the rest of the report stays.

#include "twin/diagnose/diagnosis_report.h"

#include <cmath>
#include <gtest/gtest.h>

namespace seedtwin::diagnose {
namespace {

Diagnosis namedDiagnosis() {
  Diagnosis diagnosis;
  diagnosis.observables = {{"lateral_sd", "mm", 1e3, 0.5e-3}, {"x_mean", "mm", 1e3, 0.5e-3}};
  Condition slow;
  slow.label = "SN42 at 0.50 m/s";
  Condition fast;
  fast.label = "SN42 at 1.50 m/s";
  diagnosis.conditions = {slow, fast};
  diagnosis.baseline_heldout_error = {4e-3, 1e-3};
  CandidateResult cause;
  cause.candidate.effect = "lateral_release_velocity";
  cause.candidate.parameter = "sd_mps";
  cause.candidate.key = "effects.lateral_release_velocity.sd_mps";
  cause.candidate.unit = "m/s";
  cause.value = 0.05;
  cause.heldout_error = {1e-3, 1e-3};
  diagnosis.candidates = {cause};
  diagnosis.named = 0;
  diagnosis.verdict = "The cause is lateral_release_velocity.";
  return diagnosis;
}

// A confirmation at the DEM fidelity on the slowest and fastest condition.
Confirmation demConfirmation(std::vector<bool> observables_used) {
  Confirmation confirmation;
  confirmation.fidelity = "dem";
  confirmation.conditions = {0, 1};
  confirmation.observables_used = std::move(observables_used);
  return confirmation;
}

TEST(DiagnosisReport, ConfirmationGivesErrorsInTheObservablesUnit) {
  Diagnosis diagnosis = namedDiagnosis();
  Confirmation confirmation = demConfirmation({true, false});
  confirmation.baseline_chi2 = 50.0;
  confirmation.extended_chi2 = 4.0;
  confirmation.baseline_error = {6e-3, std::nan("")};
  confirmation.extended_error = {1.5e-3, std::nan("")};
  confirmation.confirmed = true;
  confirmation.simulations = 8;
  diagnosis.confirmation = confirmation;
  const std::string json = diagnosisJson(diagnosis, {});
  EXPECT_NE(json.find("\"confirmed\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"failure\": null"), std::string::npos);
  EXPECT_NE(json.find("\"lateral_sd_mm\": 6"), std::string::npos); // 6e-3 m shown in mm
  EXPECT_NE(json.find("\"conditions\": [\"SN42 at 0.50 m/s\", \"SN42 at 1.50 m/s\"]"),
            std::string::npos);
  const std::string markdown = diagnosisMarkdown(diagnosis, {});
  EXPECT_NE(markdown.find("## 5. Confirmation at the dem fidelity"), std::string::npos);
  EXPECT_NE(markdown.find("| lateral_sd (mm) | 6 | 1.5 | 75 % |"), std::string::npos) << markdown;
  EXPECT_EQ(markdown.find("| x_mean (mm) | -"), std::string::npos); // not compared, not listed
}

TEST(DiagnosisReport, StoppedConfirmationSaysWhatStoppedIt) {
  Diagnosis diagnosis = namedDiagnosis();
  Confirmation confirmation = demConfirmation({true, true});
  confirmation.baseline_error.assign(2, std::nan(""));
  confirmation.extended_error.assign(2, std::nan(""));
  confirmation.failure = "soil bed stopped at step 836";
  diagnosis.confirmation = confirmation;
  const std::string json = diagnosisJson(diagnosis, {});
  EXPECT_NE(json.find("\"failure\": \"soil bed stopped at step 836\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"confirmed\": false"), std::string::npos);
  EXPECT_NE(json.find("\"named_cause\": {"), std::string::npos); // the screening is kept
  const std::string markdown = diagnosisMarkdown(diagnosis, {});
  EXPECT_NE(markdown.find("**not confirmed**: soil bed stopped at step 836"), std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("## 4. Gain on held-out conditions"), std::string::npos);
}

} // namespace
} // namespace seedtwin::diagnose
