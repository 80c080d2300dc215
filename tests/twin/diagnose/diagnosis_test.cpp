// Claims of the diagnosis engine (twin/diagnose/diagnosis.h), on a simulator with closed-form
// physics so every number can be checked: the two-sample comparison is Student's t with the
// pooled variance; an effect hidden in the data is named, its parameter recovered inside the
// reported 95 % interval, and it improves the held-out conditions; data from the baseline
// names nothing; two effects that move the data identically are not told apart.

#include "twin/diagnose/diagnosis.h"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <random>

namespace seedtwin::diagnose {
namespace {

TEST(CompareReplicates, IsTheTwoSampleTTestWithPooledVariance) {
  const Comparison comparison = compareReplicates({1, 2, 3}, 1, {2, 3, 4, 5}, 0.0, 0.05);
  // s^2 = (2 x 1 + 3 x 5/3) / 5 = 1.4; se = sqrt(1.4 (1/3 + 1/4)); t = (2 - 3.5) / se.
  const double t = -1.5 / std::sqrt(1.4 * (1.0 / 3.0 + 0.25));
  EXPECT_NEAR(comparison.z, t, 1e-12);
  EXPECT_NEAR(comparison.p, 0.1578, 5e-4); // t = -1.660, 5 dof (tables)
  EXPECT_FALSE(comparison.exceeds_noise);
  // A mean of 5 replicates in one row borrows the simulated spread: se = s_y sqrt(1/5 + 1/4).
  const Comparison mean_row = compareReplicates({10.0}, 5, {2, 3, 4, 5}, 0.0, 0.05);
  EXPECT_NEAR(mean_row.z, (10.0 - 3.5) / (std::sqrt(5.0 / 3.0) * std::sqrt(0.2 + 0.25)), 1e-12);
  EXPECT_TRUE(mean_row.exceeds_noise);
}

// Two observables at five speeds. Effects: "shift" adds p x speed to observable 0, "spread"
// adds p to observable 1, "twin_a" and "twin_b" both add p to observable 1 (indistinguishable).
// Replicate noise SD 0.1 on both.
struct FakeBench {
  std::vector<double> speeds{0.5, 0.75, 1.0, 1.25, 1.5};
  std::vector<double> truth(double speed, double shift, double spread) const {
    return {1.0 + 0.2 * speed + shift * speed, 0.5 + spread};
  }
  std::vector<double> replicate(double speed, double shift, double spread,
                                std::uint64_t seed) const {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> noise(0.0, 0.1);
    std::vector<double> values = truth(speed, shift, spread);
    for (double& value : values)
      value += noise(random);
    return values;
  }
  std::vector<Condition> measure(double shift, double spread) const {
    std::vector<Condition> conditions;
    for (std::size_t s = 0; s < speeds.size(); ++s) {
      Condition condition;
      condition.label = fmt::format("{:.1f} m/s", speeds[s]);
      condition.factors = {{"speed", speeds[s]}};
      condition.holdout_group = condition.label;
      for (int r = 0; r < 4; ++r)
        condition.measured.push_back(replicate(speeds[s], shift, spread, 9000 + s * 10 + r));
      conditions.push_back(condition);
    }
    return conditions;
  }
  ReplicateSimulator simulator() const {
    return [this](std::size_t c, const std::vector<std::string>& overrides, std::uint64_t seed) {
      double shift = 0.0;
      double spread = 0.0;
      for (const std::string& o : overrides) {
        const double value = std::stod(o.substr(o.find('=') + 1));
        if (o.starts_with("effects.shift."))
          shift = value;
        else
          spread = value;
      }
      return replicate(speeds[c], shift, spread, seed);
    };
  }
};

Candidate fakeCandidate(const std::string& effect, double low, double high) {
  return {.effect = effect,
          .parameter = "parameter",
          .key = fmt::format("effects.{}.parameter", effect),
          .unit = "1",
          .baseline = 0.0,
          .low = low,
          .high = high,
          .discrete = false,
          .fixed_overrides = {}};
}

std::vector<Observable> fakeObservables() {
  return {{"level", "1", 1.0, 0.0}, {"spread", "1", 1.0, 0.0}};
}

DiagnosisSettings fakeSettings() {
  DiagnosisSettings settings;
  settings.simulated_replicates = 6;
  settings.grid_values = 9;
  settings.seed = 3;
  return settings;
}

// Data with the shift hidden at 0.3, diagnosed over the shift and the spread.
Diagnosis diagnoseHiddenShift(const FakeBench& bench) {
  return diagnose(fakeObservables(), bench.measure(0.3, 0.0), bench.simulator(),
                  {fakeCandidate("shift", -1.0, 1.0), fakeCandidate("spread", 0.0, 1.0)},
                  fakeSettings());
}

TEST(Diagnose, NamesTheHiddenEffectAndRecoversItsParameter) {
  const FakeBench bench;
  const Diagnosis diagnosis = diagnoseHiddenShift(bench);
  ASSERT_TRUE(diagnosis.named.has_value()) << diagnosis.verdict;
  const CandidateResult& named = diagnosis.candidates[*diagnosis.named];
  EXPECT_EQ(named.candidate.effect, "shift");
  EXPECT_LE(named.interval_low, 0.3);
  EXPECT_GE(named.interval_high, 0.3);
  EXPECT_LT(named.interval_high - named.interval_low, 0.2); // informative, not the whole range
  EXPECT_NEAR(named.value, 0.3, 0.05);
  // Held out: the level's error shrinks from ~0.3 x speed to the noise.
  EXPECT_LT(named.heldout_error[0], 0.5 * diagnosis.baseline_heldout_error[0]);
  EXPECT_LT(named.heldout_chi2, diagnosis.baseline_heldout_chi2);
  EXPECT_GE(diagnosis.candidates[0].score - diagnosis.candidates[1].score, 6.0);
}

TEST(Diagnose, BaselineDataNamesNoEffect) {
  const FakeBench bench;
  const Diagnosis diagnosis = diagnose(
      fakeObservables(), bench.measure(0.0, 0.0), bench.simulator(),
      {fakeCandidate("shift", -1.0, 1.0), fakeCandidate("spread", 0.0, 1.0)}, fakeSettings());
  EXPECT_FALSE(diagnosis.named.has_value());
  EXPECT_NE(diagnosis.verdict.find("No effect found"), std::string::npos) << diagnosis.verdict;
}

TEST(Diagnose, IndistinguishableEffectsAreNotToldApart) {
  const FakeBench bench;
  const Diagnosis diagnosis = diagnose(
      fakeObservables(), bench.measure(0.0, 0.4), bench.simulator(),
      {fakeCandidate("twin_a", 0.0, 1.0), fakeCandidate("twin_b", 0.0, 1.0)}, fakeSettings());
  EXPECT_FALSE(diagnosis.named.has_value());
  EXPECT_NE(diagnosis.verdict.find("twin_a"), std::string::npos) << diagnosis.verdict;
  EXPECT_NE(diagnosis.verdict.find("twin_b"), std::string::npos) << diagnosis.verdict;
  EXPECT_GT(diagnosis.candidates[0].score, 10.0); // both explain the data well
}

TEST(SpreadConditions, TakesTheEndsAndSpacesTheRest) {
  EXPECT_EQ(spreadConditions(5, 2), (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(spreadConditions(5, 3), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(spreadConditions(2, 5), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(spreadConditions(4, 1), (std::vector<std::size_t>{0}));
}

// The shift named on FakeBench's data, and the two end conditions a confirmation runs.
class ConfirmCause : public ::testing::Test {
protected:
  void SetUp() override { ASSERT_TRUE(diagnosis.named.has_value()) << diagnosis.verdict; }
  const CandidateResult& named() const { return diagnosis.candidates[*diagnosis.named]; }
  const FakeBench bench;
  const Diagnosis diagnosis = diagnoseHiddenShift(bench);
  const std::vector<std::size_t> ends = spreadConditions(diagnosis.conditions.size(), 2);
};

// The confirming fidelity is a second simulator: where it carries the named effect the same
// way, the extended model wins there too; where the effect does nothing at that fidelity (an
// artefact of the screening), the extended model is no better and the cause is not confirmed.
TEST_F(ConfirmCause, ConfirmsAnEffectTheSecondFidelityShares) {

  const Confirmation shared = confirmCause(diagnosis, named(), ends, {true, false},
                                           bench.simulator(), "second", fakeSettings());
  EXPECT_TRUE(shared.confirmed);
  EXPECT_LT(shared.extended_chi2, shared.baseline_chi2);
  // At 1.5 m/s the baseline misses the level by 0.3 x 1.5 = 0.45; the extended model by noise.
  EXPECT_GT(shared.baseline_error[0], 0.25);
  EXPECT_LT(shared.extended_error[0], 0.15);
  EXPECT_TRUE(std::isnan(shared.baseline_error[1])); // not compared
  EXPECT_EQ(shared.simulations,
            2u * ends.size() * static_cast<std::size_t>(fakeSettings().simulated_replicates));
  for (const Comparison& row : shared.baseline)
    EXPECT_TRUE(row.condition == ends.front() || row.condition == ends.back());

  const ReplicateSimulator without_the_effect =
      [this](std::size_t c, const std::vector<std::string>&, std::uint64_t seed) {
        return bench.replicate(bench.speeds[c], 0.0, 0.0, seed);
      };
  const Confirmation artefact = confirmCause(diagnosis, named(), ends, {true, true},
                                             without_the_effect, "second", fakeSettings());
  EXPECT_FALSE(artefact.confirmed);
  EXPECT_EQ(artefact.extended_chi2, artefact.baseline_chi2);
}

// A second fidelity where the named effect only scatters the seeds, its mean moving away
// from the data: on each model's own standard error the extended model's chi^2 would fall
// (its z shrinks with its scatter); on the common scale it is not confirmed.
TEST_F(ConfirmCause, AnEffectThatOnlyAddsScatterIsNotConfirmed) {
  const ReplicateSimulator scatter_only =
      [this](std::size_t c, const std::vector<std::string>& overrides, std::uint64_t seed) {
        std::vector<double> values = bench.replicate(bench.speeds[c], 0.0, 0.0, seed);
        if (!overrides.empty()) {
          // 20 times the replicate noise, and the level 0.1 x speed further from the data.
          std::mt19937_64 random(seed + 1);
          std::normal_distribution<double> scatter(0.0, 2.0);
          values[0] += -0.1 * bench.speeds[c] + scatter(random);
        }
        return values;
      };
  const Confirmation confirmation =
      confirmCause(diagnosis, named(), ends, {true, false}, scatter_only, "second", fakeSettings());
  EXPECT_GT(confirmation.extended_error[0], confirmation.baseline_error[0]);
  EXPECT_GT(confirmation.extended_chi2, confirmation.baseline_chi2);
  EXPECT_FALSE(confirmation.confirmed);
  // What the own-scale chi^2 would have said: the extended model's z is the smaller.
  double own_scale_baseline = 0.0;
  double own_scale_extended = 0.0;
  for (std::size_t row = 0; row < confirmation.baseline.size(); ++row) {
    if (std::isfinite(confirmation.baseline[row].z))
      own_scale_baseline += confirmation.baseline[row].z * confirmation.baseline[row].z;
    if (std::isfinite(confirmation.extended[row].z))
      own_scale_extended += confirmation.extended[row].z * confirmation.extended[row].z;
  }
  EXPECT_LT(own_scale_extended, own_scale_baseline);
}

TEST(Diagnose, SameSeedSameResultAtAnyThreadCount) {
  const FakeBench bench;
  DiagnosisSettings one = fakeSettings();
  DiagnosisSettings two = fakeSettings();
  two.threads = 2;
  const std::vector<Candidate> candidates{fakeCandidate("shift", -1.0, 1.0)};
  const Diagnosis a =
      diagnose(fakeObservables(), bench.measure(0.3, 0.0), bench.simulator(), candidates, one);
  const Diagnosis b =
      diagnose(fakeObservables(), bench.measure(0.3, 0.0), bench.simulator(), candidates, two);
  EXPECT_EQ(a.candidates[0].value, b.candidates[0].value);
  EXPECT_EQ(a.baseline_chi2, b.baseline_chi2);
}

} // namespace
} // namespace seedtwin::diagnose
