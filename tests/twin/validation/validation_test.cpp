// Claims: a twin value's spread is the sample SD of its replicates with the 95 % t interval of
// the mean; a range of condition means carries the standard error of the difference of the
// two extreme means; the difference from the paper is twin - paper, absolute and relative to
// |paper|; a value agrees within the paper's own simulation's difference where stated, else
// within the relative tolerance; the monotone judges say no to a series with one step the
// wrong way or a flat step, the overall judge accepts one dip, the dip judge finds it at its
// x, the extreme judges name the orientation and refuse a tie; steps smaller than the paper's
// printed resolution (0.01) do not count; a trend over several varieties is reproduced
// only when every variety shows it, and a condition that was not run makes values and trends
// "not run" rather than agreeing. All numbers are worked by hand.

#include "twin/validation/validation.h"

#include <cmath>
#include <gtest/gtest.h>

namespace seedtwin::validation {
namespace {

TEST(Validation, EstimateIsMeanSampleSdAndTInterval) {
  const std::vector<double> replicates = {1.0, 2.0, 3.0, 4.0};
  const Estimate estimate = estimateOf(replicates);
  EXPECT_EQ(estimate.replicates, 4);
  EXPECT_DOUBLE_EQ(estimate.mean, 2.5);
  EXPECT_NEAR(estimate.sd, std::sqrt(5.0 / 3.0), 1e-12);                 // squares 5 over n - 1 = 3
  EXPECT_NEAR(estimate.ci95, 3.182 * std::sqrt(5.0 / 3.0) / 2.0, 1e-12); // t_{0.975,3}
  const Estimate single = estimateOf(std::vector<double>{7.0});
  EXPECT_DOUBLE_EQ(single.mean, 7.0);
  EXPECT_DOUBLE_EQ(single.sd, 0.0);
  EXPECT_FALSE(estimateOf(std::vector<double>{}).valid());
}

TEST(Validation, RangeOfMeansHasTheStandardErrorOfTheDifference) {
  const std::vector<Estimate> means = {{.mean = 5.0, .sd = 1.0, .ci95 = 0.0, .replicates = 4},
                                       {.mean = 2.0, .sd = 2.0, .ci95 = 0.0, .replicates = 4},
                                       {.mean = 3.0, .sd = 9.0, .ci95 = 0.0, .replicates = 4}};
  size_t largest = 9;
  size_t smallest = 9;
  const Estimate range = rangeOfMeans(means, &largest, &smallest);
  EXPECT_DOUBLE_EQ(range.mean, 3.0);
  EXPECT_EQ(largest, 0u);
  EXPECT_EQ(smallest, 1u);
  // SE 1/2 and 2/2: sqrt(0.25 + 1).
  EXPECT_NEAR(range.sd, std::sqrt(1.25), 1e-12);
  std::vector<Estimate> with_missing = means;
  with_missing[2] = Estimate{};
  EXPECT_FALSE(rangeOfMeans(with_missing).valid());
}

TEST(Validation, DifferenceIsTwinMinusPaperAbsoluteAndRelative) {
  const Difference over = differenceOf(508.0, 43.16);
  EXPECT_NEAR(over.absolute, 464.84, 1e-9);
  EXPECT_NEAR(over.relative, 464.84 / 43.16, 1e-12);
  const Difference under = differenceOf(0.75, 5.09);
  EXPECT_NEAR(under.absolute, -4.34, 1e-12);
  EXPECT_NEAR(under.relative, -4.34 / 5.09, 1e-12);
  EXPECT_NEAR(differenceOf(-3.0, -2.0).relative, -0.5, 1e-12); // relative to |paper|
}

TEST(Validation, ToleranceIsThePaperSimulationDifferenceElseRelative) {
  PaperValue angle;
  angle.paper = 19.79;
  angle.paper_simulation_difference = 0.68;
  EXPECT_DOUBLE_EQ(toleranceOf(angle, 0.25), 0.68);
  PaperValue roll;
  roll.paper = 40.0;
  EXPECT_DOUBLE_EQ(toleranceOf(roll, 0.25), 10.0);
  PaperValue no_number;
  EXPECT_DOUBLE_EQ(toleranceOf(no_number, 0.25), 0.0);
}

TEST(Validation, MonotoneJudgesRefuseAWrongOrFlatStep) {
  EXPECT_TRUE(strictlyIncreasing(std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_FALSE(strictlyIncreasing(std::vector<double>{1.0, 3.0, 2.0, 4.0}));
  EXPECT_FALSE(strictlyIncreasing(std::vector<double>{1.0, 2.0, 2.0, 3.0}));
  EXPECT_FALSE(strictlyIncreasing(std::vector<double>{1.0})); // one point shows no trend
  EXPECT_TRUE(strictlyDecreasing(std::vector<double>{3.0, 2.0, 1.0}));
  EXPECT_FALSE(strictlyDecreasing(std::vector<double>{3.0, 1.0, 2.0}));
}

TEST(Validation, StepsWithinTheResolutionDoNotCount) {
  // The paper prints 0.01 mm: a rise of 0.005 mm could not show in its numbers.
  EXPECT_TRUE(strictlyIncreasing(std::vector<double>{1.0, 1.005}, 0.0));
  EXPECT_FALSE(strictlyIncreasing(std::vector<double>{1.0, 1.005}, 0.01));
  EXPECT_TRUE(strictlyIncreasing(std::vector<double>{1.0, 1.02}, 0.01));
  EXPECT_FALSE(strictlyDecreasing(std::vector<double>{1.02, 1.015}, 0.01));
  EXPECT_FALSE(minimumInside(std::vector<double>{1.0, 0.995, 1.2}, 0.01));
  EXPECT_TRUE(nearlyConstant(std::vector<double>{0.0, 0.004, 0.0}, 0.3, 0.01)); // 0.004 <= 0.01
  EXPECT_FALSE(nearlyConstant(std::vector<double>{0.0, 0.004, 0.0}, 0.3, 0.0)); // 300 % of mean
  // An extreme must stand out from every other point by more than the resolution.
  EXPECT_EQ(clearlyLargest(std::vector<double>{1.0, 1.5, 1.495}, 0.01), std::nullopt);
  EXPECT_EQ(clearlyLargest(std::vector<double>{1.0, 1.5, 1.48}, 0.01), 1u);
  EXPECT_EQ(clearlySmallest(std::vector<double>{0.0, 0.0, 0.0}, 0.01), std::nullopt);
  EXPECT_EQ(clearlySmallest(std::vector<double>{0.3, 0.0, 0.2}, 0.01), 1u);
}

TEST(Validation, OverallIncreasingAcceptsOneDipAndDipAtFindsIt) {
  const std::vector<double> speeds = {0.57, 0.82, 1.07, 1.32, 1.57};
  const std::vector<double> dip = {10.0, 12.0, 15.0, 14.0, 18.0};
  EXPECT_FALSE(strictlyIncreasing(dip));
  EXPECT_TRUE(overallIncreasing(speeds, dip));
  EXPECT_TRUE(dipAt(speeds, dip, 1.32));
  EXPECT_FALSE(dipAt(speeds, dip, 1.07));
  EXPECT_FALSE(dipAt(speeds, dip, 0.57)); // the first point has nothing before it
  // Slope by hand: x mean 1.07, y mean 13.8, sum dx dy = 4.5, sum dx^2 = 0.625.
  EXPECT_NEAR(leastSquaresSlope(speeds, dip), 7.2, 1e-9);
  const std::vector<double> falling_end = {10.0, 14.0, 15.0, 16.0, 9.0};
  EXPECT_FALSE(overallIncreasing(speeds, falling_end)); // last below first
}

TEST(Validation, NearlyConstantMinimumInsideAndAtMost) {
  EXPECT_TRUE(nearlyConstant(std::vector<double>{10.0, 11.0, 12.0}, 0.3)); // 2 <= 3.3
  EXPECT_FALSE(nearlyConstant(std::vector<double>{5.0, 10.0}, 0.3));       // 5 > 2.25
  EXPECT_TRUE(minimumInside(std::vector<double>{3.0, 1.0, 2.0}));
  EXPECT_FALSE(minimumInside(std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_FALSE(minimumInside(std::vector<double>{2.0, 1.0, 1.0})); // tied with the end
  EXPECT_TRUE(allAtMost(std::vector<double>{0.0, 5.0}, 5.0));
  EXPECT_FALSE(allAtMost(std::vector<double>{0.0, 5.1}, 5.0));
}

SeriesValues orientationSeries(double horizontal, double lateral, double vertical) {
  SeriesValues series;
  series.name = "JD17";
  series.labels = {"horizontal", "lateral", "vertical"};
  series.x = {0.0, 1.0, 2.0};
  for (double mean : {horizontal, lateral, vertical})
    series.points.push_back({.mean = mean, .sd = 0.1, .ci95 = 0.0, .replicates = 5});
  return series;
}

TEST(Validation, ExtremesJudgeNamesTheOrientation) {
  const TrendJudge judge{.kind = JudgeKind::Extremes,
                         .parameter = 0.0,
                         .largest = "vertical",
                         .smallest = "horizontal",
                         .resolution = 0.01};
  const TrendVerdict yes = judgeSeries(judge, orientationSeries(4.0, 5.0, 6.0), "mm");
  EXPECT_TRUE(yes.evaluated);
  EXPECT_TRUE(yes.reproduced);
  const TrendVerdict no = judgeSeries(judge, orientationSeries(5.0, 4.0, 6.0), "mm");
  EXPECT_FALSE(no.reproduced);
  EXPECT_NE(no.evidence.find("smallest lateral"), std::string::npos) << no.evidence;
  // Three equal rolls have no largest: a tie is no extreme, whichever comes first.
  const TrendVerdict tie = judgeSeries(judge, orientationSeries(0.0, 0.0, 0.0), "mm");
  EXPECT_FALSE(tie.reproduced);
  EXPECT_NE(tie.evidence.find("largest none clearly (within 0.01 mm)"), std::string::npos)
      << tie.evidence;
  SeriesValues missing = orientationSeries(4.0, 5.0, 6.0);
  missing.points[1] = Estimate{};
  EXPECT_FALSE(judgeSeries(judge, missing, "mm").evaluated);
}

// A two-variety trend and a value from a small reference file, on hand-made measurements.
const char* kPaper = R"(version: 1
source: test
agreement: {relative: 0.25}
values:
  - id: roll_at_15deg.SN42
    what: roll at 15 deg
    paper: 40
    unit: mm
    source: section 5.2
    twin: {experiment: throwing, variety: SN42, height_mm: 100, inclination_deg: 15, orientation: vertical, measure: roll}
  - id: roll_at_15deg.JD17
    what: roll at 15 deg
    paper: 25
    unit: mm
    source: section 5.2
    twin: {experiment: throwing, variety: JD17, height_mm: 100, inclination_deg: 15, orientation: vertical, measure: roll}
trends:
  - id: roll_grows
    statement: roll grows with inclination
    source: section 5.2
    judge: increasing
    twin: {experiment: throwing, variety: [SN42, JD17], height_mm: 100, inclination_deg: [0, 15], orientation: vertical, measure: roll}
)";

Condition throwAt(const std::string& variety, double inclination) {
  Condition condition;
  condition.experiment = Experiment::Throwing;
  condition.variety = variety;
  condition.height_mm = 100.0;
  condition.inclination_deg = inclination;
  condition.orientation = "vertical";
  return condition;
}

TEST(Validation, ComparisonJudgesEveryValueAndTrendOnTheMeasurements) {
  const PaperValues paper = parsePaperValues(kPaper, "paper.yaml");
  Measurements measurements;
  measurements[throwAt("SN42", 0).key()].replicates[Measure::Roll] = {1.0, 3.0};
  measurements[throwAt("SN42", 15).key()].replicates[Measure::Roll] = {48.0, 52.0}; // +10
  measurements[throwAt("JD17", 0).key()].replicates[Measure::Roll] = {30.0, 30.0};
  measurements[throwAt("JD17", 15).key()].replicates[Measure::Roll] = {20.0, 24.0}; // -3
  const ValidationResult result = compareWithPaper(paper, measurements);
  ASSERT_EQ(result.values.size(), 2u);
  EXPECT_DOUBLE_EQ(result.values[0].twin.mean, 50.0);
  EXPECT_DOUBLE_EQ(result.values[0].difference->absolute, 10.0);
  EXPECT_DOUBLE_EQ(result.values[0].difference->relative, 0.25);
  EXPECT_EQ(result.values[0].agreement, Agreement::Agrees); // 10 <= 0.25 x 40
  EXPECT_DOUBLE_EQ(result.values[1].difference->absolute, -3.0);
  EXPECT_EQ(result.values[1].agreement, Agreement::Agrees);
  // SN42 rises (2 -> 50), JD17 falls (30 -> 22): the trend is not reproduced.
  ASSERT_EQ(result.trends.size(), 1u);
  ASSERT_EQ(result.trends[0].series.size(), 2u);
  EXPECT_TRUE(result.trends[0].series[0].verdict.reproduced);
  EXPECT_FALSE(result.trends[0].series[1].verdict.reproduced);
  EXPECT_TRUE(result.trends[0].verdict.evaluated);
  EXPECT_FALSE(result.trends[0].verdict.reproduced);

  measurements[throwAt("SN42", 15).key()].replicates[Measure::Roll] = {60.0, 60.0}; // +20
  measurements.erase(throwAt("JD17", 0).key());
  const ValidationResult partial = compareWithPaper(paper, measurements);
  EXPECT_EQ(partial.values[0].agreement, Agreement::Disagrees); // 20 > 10
  EXPECT_FALSE(partial.trends[0].verdict.evaluated);
  EXPECT_FALSE(partial.trends[0].verdict.reproduced);
  measurements.erase(throwAt("JD17", 15).key());
  EXPECT_EQ(compareWithPaper(paper, measurements).values[1].agreement, Agreement::NotRun);
}

} // namespace
} // namespace seedtwin::validation
