#pragma once
// What `seedtwin diagnose` writes: report.md (for people), report.json (for programs: keys
// `baseline`, `candidates` with `effect, parameter, value, interval, score, heldout_error`,
// `named_cause` or null, `gain`), extended.yaml (the layout with the named effect switched on
// at its fitted value, the interval in a comment) and residual plots against each factor.

#include "twin/diagnose/diagnosis.h"
#include "twin/plots/chart.h"

#include <string>
#include <vector>

namespace seedtwin::diagnose {

struct ReportContext {
  std::string data_file;
  std::string kind;     // strip, throwing
  std::string fidelity; // tray.soil_model of the simulations
  std::string layout;   // the layout the simulations used (path or built-in name)
  std::vector<std::string> layout_overrides;
  int simulated_replicates = 0;
  std::uint64_t seed = 1;
  int threads = 1;
  double wall_seconds = 0.0;
  std::vector<std::string> notes;     // set-up remarks (fidelity, seed counts)
  std::vector<std::string> warnings;  // from reading the data
  std::string separating_measurement; // when no cause is named
};

// The candidate whose gain is reported: the named cause, else the best-scoring candidate.
const CandidateResult* reportedCandidate(const Diagnosis& diagnosis);

std::string diagnosisMarkdown(const Diagnosis& diagnosis, const ReportContext& context);
std::string diagnosisJson(const Diagnosis& diagnosis, const ReportContext& context);
std::string extendedLayoutYaml(const Diagnosis& diagnosis, const ReportContext& context);

// The factors the conditions vary in ("belt_speed_mps", "height_mm", ...).
std::vector<std::string> diagnosisFactors(const Diagnosis& diagnosis);

// Residual (measured - simulated) panels, one per observable, against `factor`, error bars
// of one standard error: the baseline and the reported candidate as two series.
std::vector<plots::ChartPanel> residualPanels(const Diagnosis& diagnosis,
                                              const std::string& factor);

} // namespace seedtwin::diagnose
