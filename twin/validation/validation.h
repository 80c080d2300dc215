#pragma once
// The comparison of the twin with the paper: replicate statistics of each twin quantity,
// its difference from the paper's value, and the verdict on each stated trend. Pure
// functions on numbers, so every rule is testable without running the twin.
//
// Spread. A condition's value is the mean of its replicates; its spread is their sample SD
// (n - 1) and, beside it, the half-width of the 95 % confidence interval of the mean
// (t_{0.975, n-1} SD / sqrt(n)). A range of condition means (largest minus smallest) has as
// spread the standard error of the difference of those two means, sqrt(SE_1^2 + SE_2^2).
//
// Agreement. A value agrees when |twin - paper| <= tolerance, the tolerance being the
// paper's own simulation's difference from its test where the paper states one, else
// agreement_relative x |paper| (paper_values.yaml). Trends are judged on the means.

#include "twin/validation/paper_values.h"

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace seedtwin::validation {

struct Estimate {
  double mean = 0.0;  // the quantity's value
  double sd = 0.0;    // SD over the replicates; for a range, the SE of the difference
  double ci95 = 0.0;  // half-width of the 95 % interval (0 with fewer than 2 replicates)
  int replicates = 0; // 0: not run
  bool valid() const { return replicates > 0; }
};

// Mean, sample SD and 95 % interval of replicate values; replicates = 0 for none.
Estimate estimateOf(std::span<const double> replicates);

// Largest minus smallest of the means, with the SE of that difference; `largest` and
// `smallest` receive their positions. Invalid when any estimate is.
Estimate rangeOfMeans(std::span<const Estimate> means, size_t* largest = nullptr,
                      size_t* smallest = nullptr);

struct Difference {
  double absolute = 0.0; // twin - paper, in the value's unit
  double relative = 0.0; // (twin - paper) / |paper|
};
Difference differenceOf(double twin, double paper);

enum class Agreement { Agrees, Disagrees, NoPaperNumber, NotRun };
std::string agreementName(Agreement agreement);

// The allowed |twin - paper| for a value (see the header comment).
double toleranceOf(const PaperValue& value, double agreement_relative);

// --- trend judges, on the series' means in axis order -------------------------------------
// `resolution` is the smallest difference that counts (the paper prints 0.01 mm, deg, %):
// a step up must rise by more than it, an extreme must stand out from the rest by more.
bool strictlyIncreasing(std::span<const double> values, double resolution = 0.0);
bool strictlyDecreasing(std::span<const double> values, double resolution = 0.0);
// Least-squares slope of values over x > 0 and the last value above the first.
bool overallIncreasing(std::span<const double> x, std::span<const double> values,
                       double resolution = 0.0);
double leastSquaresSlope(std::span<const double> x, std::span<const double> values);
// The point at x == at (within 1e-9 relative) lies below the point before it.
bool dipAt(std::span<const double> x, std::span<const double> values, double at,
           double resolution = 0.0);
bool allAtMost(std::span<const double> values, double limit);
// (max - min) <= max(relative_range x |mean of the values|, resolution)
bool nearlyConstant(std::span<const double> values, double relative_range, double resolution = 0.0);
// The smallest value lies below both ends.
bool minimumInside(std::span<const double> values, double resolution = 0.0);
// The position of the largest and the smallest value (first of ties).
size_t positionOfLargest(std::span<const double> values);
size_t positionOfSmallest(std::span<const double> values);
// The position of the value above (below) every other by more than `resolution`, if any.
std::optional<size_t> clearlyLargest(std::span<const double> values, double resolution);
std::optional<size_t> clearlySmallest(std::span<const double> values, double resolution);

struct TrendVerdict {
  bool evaluated = false;  // every point was run
  bool reproduced = false; // the twin shows the trend
  std::string evidence;    // the numbers the verdict rests on
};

struct SeriesValues {
  std::string name;
  std::vector<std::string> labels;
  std::vector<double> x;
  std::vector<Estimate> points;
};

TrendVerdict judgeSeries(const TrendJudge& judge, const SeriesValues& series,
                         const std::string& unit);

// --- the twin's measurements and the whole comparison --------------------------------------

// A condition's runs: each measure's replicate values, in the paper's units.
struct ConditionMeasurements {
  std::map<Measure, std::vector<double>> replicates;
  int not_settled = 0; // seeds or heaps not at rest by run.time_limit_s
  std::string note;    // what differs from the paper's conditions, what did not happen
};
using Measurements = std::map<std::string, ConditionMeasurements>; // by Condition::key()

// The quantity's estimate from the measurements; invalid when a condition was not run.
Estimate twinEstimate(const TwinQuantity& quantity, const Measurements& measurements);

struct ValueResult {
  PaperValue value;
  Estimate twin;
  std::optional<Difference> difference; // when the paper has a number and the twin ran
  double tolerance = 0.0;
  Agreement agreement = Agreement::NotRun;
};

struct SeriesResult {
  SeriesValues values;
  TrendVerdict verdict;
};

struct TrendResult {
  PaperTrend trend;
  std::vector<SeriesResult> series;
  TrendVerdict verdict; // reproduced when every series reproduces it
};

struct ValidationResult {
  std::vector<ValueResult> values;
  std::vector<TrendResult> trends;
};

ValidationResult compareWithPaper(const PaperValues& paper, const Measurements& measurements);

} // namespace seedtwin::validation
