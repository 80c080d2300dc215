#include "twin/validation/validation.h"

#include "twin/sweep/local_sweep.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

namespace seedtwin::validation {

Estimate estimateOf(std::span<const double> replicates) {
  Estimate estimate;
  estimate.replicates = static_cast<int>(replicates.size());
  if (replicates.empty())
    return estimate;
  const double count = static_cast<double>(replicates.size());
  estimate.mean = std::accumulate(replicates.begin(), replicates.end(), 0.0) / count;
  if (replicates.size() < 2)
    return estimate;
  double squares = 0.0;
  for (double value : replicates)
    squares += (value - estimate.mean) * (value - estimate.mean);
  estimate.sd = std::sqrt(squares / (count - 1.0));
  estimate.ci95 = sweep::studentT975(estimate.replicates - 1) * estimate.sd / std::sqrt(count);
  return estimate;
}

namespace {

double standardError(const Estimate& estimate) {
  return estimate.replicates > 0 ? estimate.sd / std::sqrt(estimate.replicates) : 0.0;
}

std::vector<double> meansOf(const std::vector<Estimate>& points) {
  std::vector<double> means;
  for (const Estimate& point : points)
    means.push_back(point.mean);
  return means;
}

bool sameX(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

} // namespace

Estimate rangeOfMeans(std::span<const Estimate> means, size_t* largest, size_t* smallest) {
  Estimate range;
  if (means.empty() ||
      std::any_of(means.begin(), means.end(), [](const Estimate& e) { return !e.valid(); }))
    return range;
  std::vector<double> values;
  for (const Estimate& estimate : means)
    values.push_back(estimate.mean);
  const size_t high = positionOfLargest(values);
  const size_t low = positionOfSmallest(values);
  range.mean = values[high] - values[low];
  range.sd = std::hypot(standardError(means[high]), standardError(means[low]));
  range.replicates = std::min(means[high].replicates, means[low].replicates);
  // Welch-style interval with the smaller sample's degrees of freedom (conservative).
  range.ci95 = range.replicates > 1 ? sweep::studentT975(range.replicates - 1) * range.sd : 0.0;
  if (largest != nullptr)
    *largest = high;
  if (smallest != nullptr)
    *smallest = low;
  return range;
}

Difference differenceOf(double twin, double paper) {
  Difference difference;
  difference.absolute = twin - paper;
  difference.relative = paper != 0.0 ? difference.absolute / std::abs(paper) : std::nan("");
  return difference;
}

std::string agreementName(Agreement agreement) {
  switch (agreement) {
  case Agreement::Agrees:
    return "agrees";
  case Agreement::Disagrees:
    return "disagrees";
  case Agreement::NoPaperNumber:
    return "no paper number";
  case Agreement::NotRun:
    return "not run";
  }
  return "?";
}

double toleranceOf(const PaperValue& value, double agreement_relative) {
  if (value.paper_simulation_difference)
    return *value.paper_simulation_difference;
  return value.paper ? agreement_relative * std::abs(*value.paper) : 0.0;
}

bool strictlyIncreasing(std::span<const double> values, double resolution) {
  for (size_t i = 1; i < values.size(); ++i)
    if (!(values[i] - values[i - 1] > resolution))
      return false;
  return values.size() >= 2;
}

bool strictlyDecreasing(std::span<const double> values, double resolution) {
  for (size_t i = 1; i < values.size(); ++i)
    if (!(values[i - 1] - values[i] > resolution))
      return false;
  return values.size() >= 2;
}

double leastSquaresSlope(std::span<const double> x, std::span<const double> values) {
  const double count = static_cast<double>(x.size());
  const double x_mean = std::accumulate(x.begin(), x.end(), 0.0) / count;
  const double y_mean = std::accumulate(values.begin(), values.end(), 0.0) / count;
  double covariance = 0.0;
  double variance = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    covariance += (x[i] - x_mean) * (values[i] - y_mean);
    variance += (x[i] - x_mean) * (x[i] - x_mean);
  }
  return variance > 0.0 ? covariance / variance : std::nan("");
}

bool overallIncreasing(std::span<const double> x, std::span<const double> values,
                       double resolution) {
  return values.size() >= 2 && leastSquaresSlope(x, values) > 0.0 &&
         values.back() - values.front() > resolution;
}

bool dipAt(std::span<const double> x, std::span<const double> values, double at,
           double resolution) {
  for (size_t i = 1; i < x.size(); ++i)
    if (sameX(x[i], at))
      return values[i - 1] - values[i] > resolution;
  return false;
}

bool allAtMost(std::span<const double> values, double limit) {
  return !values.empty() &&
         std::all_of(values.begin(), values.end(), [limit](double v) { return v <= limit; });
}

bool nearlyConstant(std::span<const double> values, double relative_range, double resolution) {
  if (values.empty())
    return false;
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  const double mean =
      std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  return *high - *low <= std::max(relative_range * std::abs(mean), resolution);
}

bool minimumInside(std::span<const double> values, double resolution) {
  if (values.size() < 3)
    return false;
  const size_t lowest = positionOfSmallest(values);
  // Strictly below both ends: a tie with an end is not a dip.
  return lowest != 0 && lowest != values.size() - 1 &&
         values.front() - values[lowest] > resolution &&
         values.back() - values[lowest] > resolution;
}

size_t positionOfLargest(std::span<const double> values) {
  return static_cast<size_t>(std::max_element(values.begin(), values.end()) - values.begin());
}

size_t positionOfSmallest(std::span<const double> values) {
  return static_cast<size_t>(std::min_element(values.begin(), values.end()) - values.begin());
}

namespace {

// The extreme (sign +1: largest, -1: smallest) if it differs from every other value by more
// than the resolution.
std::optional<size_t> standingOut(std::span<const double> values, double resolution, double sign) {
  if (values.empty())
    return std::nullopt;
  const size_t extreme = sign > 0.0 ? positionOfLargest(values) : positionOfSmallest(values);
  for (size_t i = 0; i < values.size(); ++i)
    if (i != extreme && !(sign * (values[extreme] - values[i]) > resolution))
      return std::nullopt;
  return extreme;
}

} // namespace

std::optional<size_t> clearlyLargest(std::span<const double> values, double resolution) {
  return standingOut(values, resolution, 1.0);
}

std::optional<size_t> clearlySmallest(std::span<const double> values, double resolution) {
  return standingOut(values, resolution, -1.0);
}

namespace {

std::string seriesText(const SeriesValues& series, const std::string& unit) {
  std::string text = series.name + ":";
  for (size_t i = 0; i < series.points.size(); ++i)
    text += fmt::format("{} {:.3g} {}{}", i == 0 ? "" : ",", series.points[i].mean, unit,
                        series.labels[i].empty() ? "" : " at " + series.labels[i]);
  return text;
}

// Where the series breaks a strict monotone rise (or fall): "step 0.82 -> 1.07 goes down".
std::string firstBreak(const SeriesValues& series, bool rising) {
  for (size_t i = 1; i < series.points.size(); ++i) {
    const bool up = series.points[i].mean > series.points[i - 1].mean;
    const bool down = series.points[i].mean < series.points[i - 1].mean;
    if ((rising && !up) || (!rising && !down))
      return fmt::format("; from {} to {} it {}", series.labels[i - 1], series.labels[i],
                         up     ? "rises"
                         : down ? "falls"
                                : "stays equal");
  }
  return "";
}

} // namespace

TrendVerdict judgeSeries(const TrendJudge& judge, const SeriesValues& series,
                         const std::string& unit) {
  TrendVerdict verdict;
  verdict.evaluated =
      !series.points.empty() && std::all_of(series.points.begin(), series.points.end(),
                                            [](const Estimate& point) { return point.valid(); });
  if (!verdict.evaluated) {
    verdict.evidence = series.name + ": not run";
    return verdict;
  }
  const std::vector<double> means = meansOf(series.points);
  verdict.evidence = seriesText(series, unit);
  switch (judge.kind) {
  case JudgeKind::Increasing:
    verdict.reproduced = strictlyIncreasing(means, judge.resolution);
    if (!verdict.reproduced)
      verdict.evidence += firstBreak(series, true);
    break;
  case JudgeKind::Decreasing:
    verdict.reproduced = strictlyDecreasing(means, judge.resolution);
    if (!verdict.reproduced)
      verdict.evidence += firstBreak(series, false);
    break;
  case JudgeKind::OverallIncreasing:
    verdict.reproduced = overallIncreasing(series.x, means, judge.resolution);
    verdict.evidence += fmt::format("; least-squares slope {:.3g} {} per axis unit",
                                    leastSquaresSlope(series.x, means), unit);
    break;
  case JudgeKind::DipAt:
    verdict.reproduced = dipAt(series.x, means, judge.parameter, judge.resolution);
    break;
  case JudgeKind::AtMost:
    verdict.reproduced = allAtMost(means, judge.parameter);
    verdict.evidence += fmt::format(" (limit {:g} {})", judge.parameter, unit);
    break;
  case JudgeKind::NearlyConstant: {
    const auto [low, high] = std::minmax_element(means.begin(), means.end());
    const double mean =
        std::accumulate(means.begin(), means.end(), 0.0) / static_cast<double>(means.size());
    verdict.reproduced = nearlyConstant(means, judge.parameter, judge.resolution);
    if (*high - *low <= judge.resolution)
      verdict.evidence += fmt::format("; range {:.3g} {}, within the {:g} {} resolution",
                                      *high - *low, unit, judge.resolution, unit);
    else
      verdict.evidence +=
          fmt::format("; range {:.3g} {} = {:.0f} % of the mean (limit {:.0f} %)", *high - *low,
                      unit, 100.0 * (*high - *low) / std::abs(mean), 100.0 * judge.parameter);
    break;
  }
  case JudgeKind::MinimumInside:
    verdict.reproduced = minimumInside(means, judge.resolution);
    verdict.evidence += fmt::format("; smallest at {}", series.labels[positionOfSmallest(means)]);
    break;
  case JudgeKind::Extremes: {
    // An extreme within the resolution of the others is no extreme: ties do not count.
    const auto largest = clearlyLargest(means, judge.resolution);
    const auto smallest = clearlySmallest(means, judge.resolution);
    const auto name = [&](const std::optional<size_t>& position) {
      return position ? series.labels[*position]
                      : fmt::format("none clearly (within {:g} {})", judge.resolution, unit);
    };
    verdict.reproduced =
        (judge.largest.empty() || (largest && series.labels[*largest] == judge.largest)) &&
        (judge.smallest.empty() || (smallest && series.labels[*smallest] == judge.smallest));
    verdict.evidence += fmt::format("; largest {}, smallest {}", name(largest), name(smallest));
    break;
  }
  }
  return verdict;
}

Estimate twinEstimate(const TwinQuantity& quantity, const Measurements& measurements) {
  std::vector<Estimate> means;
  for (const Condition& condition : quantity.conditions) {
    const auto found = measurements.find(condition.key());
    if (found == measurements.end())
      return {};
    const auto values = found->second.replicates.find(quantity.measure);
    if (values == found->second.replicates.end())
      return {};
    means.push_back(estimateOf(values->second));
  }
  if (quantity.reduction == Reduction::Range)
    return rangeOfMeans(means);
  return means.size() == 1 ? means.front() : Estimate{};
}

ValidationResult compareWithPaper(const PaperValues& paper, const Measurements& measurements) {
  ValidationResult result;
  for (const PaperValue& value : paper.values) {
    ValueResult row;
    row.value = value;
    row.twin = twinEstimate(value.twin, measurements);
    row.tolerance = toleranceOf(value, paper.agreement_relative);
    if (!row.twin.valid())
      row.agreement = Agreement::NotRun;
    else if (!value.paper)
      row.agreement = Agreement::NoPaperNumber;
    else {
      row.difference = differenceOf(row.twin.mean, *value.paper);
      row.agreement = std::abs(row.difference->absolute) <= row.tolerance ? Agreement::Agrees
                                                                          : Agreement::Disagrees;
    }
    result.values.push_back(row);
  }
  for (const PaperTrend& trend : paper.trends) {
    TrendResult row;
    row.trend = trend;
    row.verdict.evaluated = true;
    row.verdict.reproduced = true;
    for (const TrendSeries& series : trend.series) {
      SeriesResult series_result;
      series_result.values.name = series.name;
      for (const SeriesPoint& point : series.points) {
        series_result.values.labels.push_back(point.label);
        series_result.values.x.push_back(point.x);
        series_result.values.points.push_back(twinEstimate(point.quantity, measurements));
      }
      const std::string unit =
          series.points.empty() ? "" : measureUnit(series.points.front().quantity.measure);
      series_result.verdict = judgeSeries(trend.judge, series_result.values, unit);
      row.verdict.evaluated = row.verdict.evaluated && series_result.verdict.evaluated;
      row.verdict.reproduced = row.verdict.reproduced && series_result.verdict.reproduced;
      row.verdict.evidence +=
          (row.verdict.evidence.empty() ? "" : " | ") + series_result.verdict.evidence;
      row.series.push_back(series_result);
    }
    row.verdict.reproduced = row.verdict.reproduced && row.verdict.evaluated;
    result.trends.push_back(row);
  }
  return result;
}

} // namespace seedtwin::validation
