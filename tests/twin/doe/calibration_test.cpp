// Claims: the calibration driver runs every design run the asked number of times through the
// evaluator, and on a known quadratic with seeded normal scatter it recovers the quadratic's
// coefficients within four standard errors, finds a solution whose true response is the
// target within the scatter, and keeps a gross error of one evaluation out of the fit.

#include "twin/doe/calibration.h"

#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <random>

namespace seedtwin::doe {
namespace {

// theta = 19 + 3 mu_s + 1 mu_r - 2.5 mu_s^2 - 2 mu_r^2 + 8 mu_s mu_r (Eq. 13 rounded).
double trueAngle(const std::vector<double>& x) {
  return 19 + 3 * x[0] + 1 * x[1] - 2.5 * x[0] * x[0] - 2 * x[1] * x[1] + 8 * x[0] * x[1];
}
const std::vector<double> kTrueCoefficients{19, 3, 1, -2.5, -2, 8};

std::uint64_t testSeed() {
  const char* text = std::getenv("SEEDTWIN_TEST_SEED");
  const std::uint64_t seed = text ? std::strtoull(text, nullptr, 10) : 1731;
  std::cout << "seed " << seed << " (set SEEDTWIN_TEST_SEED to change it)\n";
  return seed;
}

CalibrationSettings settings(double target) {
  CalibrationSettings calibration;
  calibration.replicates = 3;
  calibration.response = "angle_deg";
  calibration.analysis.target = target;
  calibration.analysis.robustness.physical_min = 0.0;
  calibration.analysis.robustness.physical_max = 90.0;
  return calibration;
}

const Design& table4Design() {
  static const Design design =
      centralComposite({{"mu_s", 0.01, 0.7}, {"mu_r", 0.01, 0.5}},
                       {CcdKind::rotatable, 5, FactorLimits::axial_points});
  return design;
}

TEST(doeCalibration, RecoversAKnownQuadraticFromNoisyEvaluations) {
  std::mt19937_64 generator(testSeed());
  std::normal_distribution<double> scatter(0.0, 0.1); // deg
  int calls = 0;
  const Evaluator evaluator = [&](const std::vector<double>& x, int) {
    ++calls;
    return trueAngle(x) + scatter(generator);
  };
  const CalibrationResult result = calibrate(table4Design(), evaluator, settings(19.79));
  EXPECT_EQ(calls, 39); // 13 runs x 3 replicates (the repetitions: the test below)
  EXPECT_TRUE(result.analysis.robustness.excluded_rows.empty());

  // Each coefficient within four of its standard errors, sigma^2 (X'X)^-1 with the known
  // scatter sigma = 0.1 deg and the natural-unit model matrix of the 39 evaluations.
  const SurfaceFit& fit = result.analysis.used();
  const Eigen::MatrixXd x =
      modelMatrix(fit.regression.surface.model, result.analysis.table.factor_values);
  const Eigen::VectorXd standard_errors =
      (0.1 * 0.1 * (x.transpose() * x).inverse().diagonal()).array().sqrt();
  for (size_t t = 0; t < kTrueCoefficients.size(); ++t) {
    const auto term = static_cast<Eigen::Index>(t);
    EXPECT_NEAR(fit.regression.surface.coefficients(term), kTrueCoefficients[t],
                4 * standard_errors(term))
        << fit.regression.surface.model.terms[t].name;
  }

  ASSERT_TRUE(result.analysis.optimisation.has_value());
  const Solution& first = result.analysis.optimisation->solutions.front();
  EXPECT_NEAR(first.response, 19.79, 1e-6);
  EXPECT_NEAR(trueAngle(first.factors), 19.79, 0.2) << "on target on the true surface too";
}

TEST(doeCalibration, AGrossErrorInOneEvaluationIsLeftOut) {
  std::mt19937_64 generator(testSeed());
  std::normal_distribution<double> scatter(0.0, 0.1);
  int calls = 0;
  const Evaluator evaluator = [&](const std::vector<double>& x, int) {
    const double angle = trueAngle(x) + scatter(generator);
    return ++calls == 20 ? angle - 19.0 : angle; // evaluation 20 loses its leading digit
  };
  const CalibrationResult result = calibrate(table4Design(), evaluator, settings(19.79));
  ASSERT_EQ(result.analysis.robustness.excluded_rows, std::vector<int>{19});
  EXPECT_EQ(result.analysis.robustness.flags.front().run, 20);
  EXPECT_EQ(result.analysis.used().runs.size(), 38U);
  const std::vector<double> centre{0.355, 0.255};
  EXPECT_NEAR(result.analysis.used().regression.surface.predict(centre), trueAngle(centre), 0.15);
}

// The centre runs and the replicates repeat a point: each evaluation there gets the next
// repetition, so a simulation seeded from (point, repetition) gives each its own scatter.
TEST(doeCalibration, RepeatedPointsGetSuccessiveRepetitions) {
  std::vector<std::pair<std::vector<double>, int>> calls;
  const Evaluator evaluator = [&](const std::vector<double>& x, int repetition) {
    calls.emplace_back(x, repetition);
    return trueAngle(x) + 0.01 * repetition;
  };
  const CalibrationResult result = calibrate(table4Design(), evaluator, settings(19.79));
  ASSERT_EQ(calls.size(), 39U); // 13 runs x 3 replicates
  std::vector<double> centre;
  for (const DesignRun& run : table4Design().runs)
    if (run.coded == std::vector<double>{0.0, 0.0})
      centre = table4Design().natural(run);
  int centre_calls = 0;
  std::map<std::vector<double>, int> seen;
  for (const auto& [x, repetition] : calls) {
    EXPECT_EQ(repetition, seen[x]++) << "evaluations at one point count up from 0";
    centre_calls += x == centre ? 1 : 0;
  }
  // 5 centre runs x 3 replicates; every other point is evaluated 3 times (0, 1, 2).
  EXPECT_EQ(centre_calls, 15);
  EXPECT_EQ(seen[centre], 15);
  // The scatter between repetitions reaches the pure error.
  const AnovaRow* pure_error = result.analysis.used().anova.find("Pure error");
  ASSERT_NE(pure_error, nullptr);
  EXPECT_GT(pure_error->ss, 0.0);
}

} // namespace
} // namespace seedtwin::doe
