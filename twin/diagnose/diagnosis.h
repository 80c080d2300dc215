#pragma once
// The diagnosis engine of `seedtwin diagnose` (issue "Diagnose"): compare the baseline model
// with measured data condition by condition, fit each candidate effect's parameter, rank the
// candidates by a criterion that pays for the extra parameter, and measure the gain on
// held-out conditions. Independent of what is simulated: the experiment (strip runs,
// throwing tests) comes in as conditions, observables and a replicate simulator.
//
// Statistics (what a reader of the report needs to know):
// - An observable is summarised once per replicate run (e.g. the lateral SD of one run's
//   seeds). At condition c, observable k, the measured replicates m_r and the simulated ones
//   y_r give the standardised difference
//       z_ck = (mean(m) - mean(y)) / (s sqrt(1/n_m + 1/n_y)),
//   with s^2 the pooled replicate variance of both samples (floored by the observable's noise
//   floor, e.g. the camera's 0.5 mm, and by the observable's coefficient of variation pooled
//   over conditions times the condition's mean), so z is a two-sample t statistic; p from Student's
//   t with n_m + n_y - 2 degrees of freedom. A difference "exceeds replicate noise" when p < 0.05.
// - chi^2(theta) = sum z_ck^2 is -2 log L up to a constant for Gaussian replicate means, so
//   AIC = chi^2 + 2k (Akaike 1974; k = 1 per candidate, 0 for the baseline). A candidate's
//   score is AIC(baseline) - AIC(candidate): Burnham & Anderson (2002) read a difference above
//   10 as essentially no support for the worse model, 4-7 as considerably less.
// - Each candidate's parameter is profiled on a grid of values with common random numbers
//   (the same run seeds at every value), refined once for every candidate and twice for the
//   leaders by simulating values between the best point's neighbours, and its minimum
//   located by a parabola through the best point and its neighbours; the 95 % interval is
//   where the profile stays within F(1, dof)_0.95 of its minimum (Wilks' 3.84 with the
//   replicate variances estimated from dof = n_m + n_y - 2; Birge-scaled when the best
//   chi^2 exceeds the number of terms), from the parabola near the minimum; widened, where
//   wider, to the jackknife interval over the hold-out refits (theta +- t SE_jackknife).
// - Held out: every hold-out group (e.g. one belt speed) is left out in turn, the parameter
//   refitted on the rest, and the held-out conditions predicted by interpolating the
//   simulated means between grid values; the held-out error is the RMS of measured minus
//   predicted, per observable in its unit.
// - A cause is named only when the best candidate's score is at least `name_score` (10), it
//   beats the runner-up by at least `name_margin` (6) and its held-out chi^2 is below the
//   baseline's; otherwise the report says which candidates the data cannot tell apart, or
//   that the best fit does not generalise.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace seedtwin::diagnose {

// A quantity summarised once per replicate run. Values are SI; display_scale converts to the
// unit shown (1e3 for m -> mm).
struct Observable {
  std::string name; // "lateral_sd"
  std::string unit; // "mm"
  double display_scale = 1.0;
  double noise_floor = 0.0; // SI, smallest replicate SD assumed (measurement error)
};

// One measured condition.
struct Condition {
  std::string label; // "SN42 at 0.50 m/s"
  std::vector<std::pair<std::string, double>>
      factors;                               // for residual plots: ("belt_speed_mps", 0.5)
  std::string holdout_group;                 // held out together, e.g. "0.50 m/s"
  std::vector<std::vector<double>> measured; // [replicate][observable], NaN = missing
  // A measured row that is already the mean of this many replicates (the paper's printed
  // means): its weight in the comparison.
  int replicates_per_row = 1;
};

// One replicate run of the simulation at a condition, with extra layout overrides (the
// candidate effect at a value); returns one value per observable (NaN = not available).
// Called from several threads at once.
using ReplicateSimulator = std::function<std::vector<double>(
    std::size_t condition, const std::vector<std::string>& overrides, std::uint64_t seed)>;

// A value of a candidate's parameter and the layout overrides that set it.
struct CandidateValue {
  double value = 0.0; // in the candidate's unit
  std::vector<std::string> overrides;
};

// A physical effect of the twin's catalog, with its parameter's physical range.
struct Candidate {
  std::string effect;    // "lateral_release_velocity"
  std::string parameter; // "sd_mps"
  std::string key;       // "effects.lateral_release_velocity.sd_mps"
  std::string unit;      // "m/s"
  double baseline = 0.0; // the value at which the effect does nothing
  double low = 0.0;      // physical range
  double high = 0.0;
  bool discrete = false; // a model switch (seed shape): value 1 is the alternative
  std::vector<std::string> fixed_overrides; // set with every value (e.g. a ripple frequency)
  // Layout overrides at a value of the parameter.
  std::vector<std::string> overridesAt(double value) const;
};

struct DiagnosisSettings {
  int simulated_replicates = 4; // per condition and parameter value
  int grid_values = 5;          // coarse profile points across the physical range
  int refine_values = 4;        // extra points between the best point's neighbours
  int refine_candidates = 2;    // leaders refined a second time
  double name_score = 10.0;     // AIC units
  double name_margin = 6.0;     // AIC units over the runner-up
  double significance = 0.05;
  std::uint64_t seed = 1;
  int threads = 1;
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// Measured against simulated at one condition and observable.
struct Comparison {
  std::size_t condition = 0;
  std::size_t observable = 0;
  double measured_mean = 0.0; // SI
  double measured_sd = 0.0;
  int measured_count = 0;
  double simulated_mean = 0.0;
  double simulated_sd = 0.0;
  int simulated_count = 0;
  double replicate_variance = 0.0; // SI^2, pooled and floored, as used in z
  double standard_error = 0.0;     // SI, of measured mean - simulated mean
  double z = 0.0;
  double p = 1.0;
  bool exceeds_noise = false;
};

struct ProfilePoint {
  double value = 0.0;
  double chi2 = 0.0;
};

struct CandidateResult {
  Candidate candidate;
  double value = 0.0; // fitted
  double interval_low = 0.0;
  double interval_high = 0.0;
  double chi2 = 0.0;
  double score = 0.0;                // AIC(baseline) - AIC(candidate)
  std::vector<double> heldout_error; // per observable, SI (RMS of measured - predicted)
  double heldout_chi2 = 0.0;         // sum of held-out z^2
  std::vector<ProfilePoint> profile;
  std::vector<Comparison> comparisons; // at the fitted value (nearest simulated grid value)
};

// The named cause checked at a second fidelity (issue "Diagnose", cost: screen fast, "the full
// twin to confirm the winner"): the baseline and the fitted value are simulated with that
// fidelity's simulator at a subset of the conditions and compared with the measured data as
// in the screening (two passes, floored variances). Both models' chi^2 are then taken on one
// scale: each comparison's squared difference over the mean of the two models' squared
// standard errors. With each model on its own standard error, an effect that only adds
// scatter (a rough soil) lowers chi^2 while its mean moves away from the data: on the paper's
// throwing data such a run read "confirmed" with both errors larger (docs/diagnosis.md). The
// cause is confirmed when the extended model's chi^2 is below the baseline's at that
// fidelity; the errors are the RMS over the conditions of measured minus simulated mean, per
// observable.
struct Confirmation {
  std::string fidelity;                // of the confirming simulations ("dem")
  std::vector<std::size_t> conditions; // indices into Diagnosis::conditions
  std::vector<bool> observables_used;  // per observable; the rest are not compared
  std::vector<Comparison> baseline;    // condition indices refer to Diagnosis::conditions
  std::vector<Comparison> extended;
  double baseline_chi2 = 0.0; // on the common scale (above)
  double extended_chi2 = 0.0;
  std::vector<double> baseline_error; // per observable, SI; NaN where not used
  std::vector<double> extended_error;
  bool confirmed = false;
  std::size_t simulations = 0;
  std::string failure; // why the confirming simulations stopped; empty when they ran
};

struct Diagnosis {
  std::vector<Observable> observables;
  std::vector<Condition> conditions;
  std::vector<Comparison> baseline;
  double baseline_chi2 = 0.0;
  std::vector<double> baseline_heldout_error; // per observable, SI
  double baseline_heldout_chi2 = 0.0;
  std::vector<CandidateResult> candidates;  // best score first
  std::optional<std::size_t> named;         // index into candidates
  std::string verdict;                      // one paragraph: the cause, or why none is named
  std::size_t simulations = 0;              // replicate runs made
  std::optional<Confirmation> confirmation; // of the named cause, when asked for
};

// Up to `count` conditions spread evenly over the list, first and last included.
std::vector<std::size_t> spreadConditions(std::size_t condition_count, int count);

Confirmation confirmCause(const Diagnosis& diagnosis, const CandidateResult& cause,
                          const std::vector<std::size_t>& conditions,
                          const std::vector<bool>& observables_used,
                          const ReplicateSimulator& simulate, const std::string& fidelity,
                          const DiagnosisSettings& settings);

Diagnosis diagnose(const std::vector<Observable>& observables,
                   const std::vector<Condition>& conditions, const ReplicateSimulator& simulate,
                   const std::vector<Candidate>& candidates, const DiagnosisSettings& settings);

// The two-sample comparison of replicate values (NaNs skipped) as described above.
Comparison compareReplicates(const std::vector<double>& measured, int replicates_per_row,
                             const std::vector<double>& simulated, double noise_floor,
                             double significance);

} // namespace seedtwin::diagnose
