#include "twin/diagnose/diagnosis.h"

#include "seeds/random.h"
#include "twin/doe/distributions.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace seedtwin::diagnose {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint64_t replicateSeed(std::uint64_t seed, std::size_t condition, int replicate) {
  // The same streams at every parameter value (common random numbers), independent across
  // conditions and replicates.
  return seeds::splitmix64(seed + 0x9e3779b97f4a7c15ULL * (condition * 1009 + replicate));
}

struct MeanAndSd {
  double mean = kNaN;
  double sd = kNaN;
  int count = 0;
};

MeanAndSd meanAndSd(const std::vector<double>& values) {
  MeanAndSd summary;
  double sum = 0.0;
  for (double value : values)
    if (!std::isnan(value)) {
      sum += value;
      ++summary.count;
    }
  if (summary.count == 0)
    return summary;
  summary.mean = sum / summary.count;
  double squares = 0.0;
  for (double value : values)
    if (!std::isnan(value))
      squares += (value - summary.mean) * (value - summary.mean);
  summary.sd = summary.count > 1 ? std::sqrt(squares / (summary.count - 1)) : kNaN;
  return summary;
}

// Simulated replicate statistics at one parameter value: [condition][replicate][observable].
using ValueRuns = std::vector<std::vector<std::vector<double>>>;

// Everything known at one simulated parameter value.
struct SimulatedValue {
  double value = 0.0;
  ValueRuns runs;
  std::vector<Comparison> comparisons; // condition-major, every (condition, observable)
  std::vector<double> condition_chi2;  // per condition
  double chi2 = 0.0;
};

class Engine {
public:
  Engine(const std::vector<Observable>& observables, const std::vector<Condition>& conditions,
         const ReplicateSimulator& simulate, const DiagnosisSettings& settings)
      : observables_(observables), conditions_(conditions), simulate_(simulate),
        settings_(settings) {}

  void setPlannedRuns(std::size_t total) { total_ = total; }
  std::size_t runsMade() const { return done_; }

  // Runs the simulation at several override sets, all replicates of all conditions, in
  // parallel; the result does not depend on the thread count (each run has its own seed).
  std::vector<SimulatedValue>
  simulateValues(const std::vector<double>& values,
                 const std::vector<std::vector<std::string>>& overrides) {
    const std::size_t conditions = conditions_.size();
    const int replicates = settings_.simulated_replicates;
    std::vector<SimulatedValue> results(values.size());
    for (std::size_t v = 0; v < values.size(); ++v) {
      results[v].value = values[v];
      results[v].runs.assign(
          conditions, std::vector<std::vector<double>>(static_cast<std::size_t>(replicates)));
    }
    const long long tasks =
        static_cast<long long>(values.size() * conditions) * static_cast<long long>(replicates);
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(tasks));
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, settings_.threads))
    for (long long task = 0; task < tasks; ++task) {
      const auto replicate = static_cast<int>(task % replicates);
      const auto condition = static_cast<std::size_t>((task / replicates) % conditions);
      const auto v =
          static_cast<std::size_t>(task / replicates / static_cast<long long>(conditions));
      try {
        results[v].runs[condition][static_cast<std::size_t>(replicate)] =
            simulate_(condition, overrides[v], replicateSeed(settings_.seed, condition, replicate));
      } catch (...) {
        errors[static_cast<std::size_t>(task)] = std::current_exception();
      }
      const std::size_t done = ++done_;
      if (settings_.progress) {
#pragma omp critical(diagnosis_progress)
        settings_.progress(done, std::max(total_, done));
      }
    }
    for (const std::exception_ptr& error : errors)
      if (error)
        std::rethrow_exception(error);
    for (SimulatedValue& result : results)
      compare(result);
    return results;
  }

  // Two passes: the replicate variance of a condition comes from a few replicates (4 dof with
  // 3 + 3), and a chance underestimate at one condition would dominate chi^2. The second pass
  // floors each condition's variance at the observable's coefficient of variation pooled over
  // all conditions, times the condition's simulated mean squared.
  void compare(SimulatedValue& result) const {
    const std::size_t observables = observables_.size();
    std::vector<double> pooled_cv2(observables, 0.0);
    std::vector<int> pooled_count(observables, 0);
    for (int pass = 0; pass < 2; ++pass) {
      result.comparisons.clear();
      result.condition_chi2.assign(conditions_.size(), 0.0);
      result.chi2 = 0.0;
      for (std::size_t c = 0; c < conditions_.size(); ++c)
        for (std::size_t k = 0; k < observables; ++k) {
          std::vector<double> measured;
          for (const auto& row : conditions_[c].measured)
            measured.push_back(row.at(k));
          std::vector<double> simulated;
          for (const auto& run : result.runs[c])
            simulated.push_back(run.at(k));
          double floor = observables_[k].noise_floor;
          if (pass == 1 && pooled_count[k] > 0) {
            const double mean = meanAndSd(simulated).mean;
            if (std::isfinite(mean))
              floor = std::max(floor, std::sqrt(pooled_cv2[k] / pooled_count[k]) * std::abs(mean));
          }
          Comparison comparison = compareReplicates(measured, conditions_[c].replicates_per_row,
                                                    simulated, floor, settings_.significance);
          comparison.condition = c;
          comparison.observable = k;
          if (pass == 0 && std::isfinite(comparison.replicate_variance) &&
              std::abs(comparison.simulated_mean) > observables_[k].noise_floor) {
            pooled_cv2[k] += comparison.replicate_variance /
                             (comparison.simulated_mean * comparison.simulated_mean);
            ++pooled_count[k];
          }
          if (std::isfinite(comparison.z)) {
            result.condition_chi2[c] += comparison.z * comparison.z;
            result.chi2 += comparison.z * comparison.z;
          }
          result.comparisons.push_back(comparison);
        }
    }
  }

  const std::vector<Observable>& observables() const {
    return observables_;
  }
  const std::vector<Condition>& conditions() const {
    return conditions_;
  }

private:
  const std::vector<Observable>& observables_;
  const std::vector<Condition>& conditions_;
  const ReplicateSimulator& simulate_;
  const DiagnosisSettings& settings_;
  std::atomic<std::size_t> done_{0};
  std::size_t total_ = 0;
};

std::vector<double> evenlySpaced(double low, double high, int count) {
  std::vector<double> values;
  for (int i = 0; i < count; ++i)
    values.push_back(count == 1 ? low : low + (high - low) * i / (count - 1));
  return values;
}

// The minimum of a profile: the best point, refined by the parabola through it and its
// neighbours when it has two (clamped to them).
ProfilePoint profileMinimum(const std::vector<ProfilePoint>& profile) {
  const auto best = std::min_element(profile.begin(), profile.end(),
                                     [](const auto& a, const auto& b) { return a.chi2 < b.chi2; });
  const auto index = static_cast<std::size_t>(best - profile.begin());
  if (index == 0 || index + 1 >= profile.size())
    return *best;
  const ProfilePoint& left = profile[index - 1];
  const ProfilePoint& right = profile[index + 1];
  // Vertex of the parabola through three points with unequal spacing.
  const double a1 = (left.chi2 - best->chi2) / (left.value - best->value);
  const double a2 = (right.chi2 - best->chi2) / (right.value - best->value);
  const double curvature = (a2 - a1) / (right.value - left.value);
  if (curvature <= 0.0)
    return *best;
  const double vertex =
      0.5 * (best->value + right.value) - a2 / (2.0 * curvature); // where the slope vanishes
  const double clamped = std::clamp(vertex, left.value, right.value);
  const double chi2 = best->chi2 + a2 * (clamped - best->value) +
                      curvature * (clamped - best->value) * (clamped - right.value);
  return {clamped, std::max(0.0, std::min(chi2, best->chi2))};
}

// Where the profile first rises above `level` walking out from the minimum on each side
// (linear between points, the refined minimum counted as a point); the range's end when it
// never does.
std::pair<double, double> profileInterval(const std::vector<ProfilePoint>& profile,
                                          const ProfilePoint& minimum, double level) {
  std::vector<ProfilePoint> left{minimum};
  std::vector<ProfilePoint> right{minimum};
  for (const ProfilePoint& point : profile) {
    if (point.value < minimum.value)
      left.push_back(point);
    else if (point.value > minimum.value)
      right.push_back(point);
  }
  std::sort(left.begin() + 1, left.end(),
            [](const auto& a, const auto& b) { return a.value > b.value; });
  std::sort(right.begin() + 1, right.end(),
            [](const auto& a, const auto& b) { return a.value < b.value; });
  // Near the minimum the profile is a parabola (a parameter that moves the observables
  // linearly gives chi^2 quadratic in it): where the parabola through the minimum and its
  // first neighbours on both sides reaches the level, if that lies within those neighbours.
  if (left.size() > 1 && right.size() > 1) {
    const ProfilePoint& a = left[1];
    const ProfilePoint& b = right[1];
    // chi^2 = chi2_min + c (v - v_min)^2 through both neighbours (least squares in c).
    const double da = a.value - minimum.value;
    const double db = b.value - minimum.value;
    const double curvature =
        ((a.chi2 - minimum.chi2) * da * da + (b.chi2 - minimum.chi2) * db * db) /
        (da * da * da * da + db * db * db * db);
    if (curvature > 0.0) {
      const double half_width = std::sqrt((level - minimum.chi2) / curvature);
      if (minimum.value - half_width >= a.value && minimum.value + half_width <= b.value)
        return {minimum.value - half_width, minimum.value + half_width};
    }
  }
  const auto crossing = [level](const std::vector<ProfilePoint>& side) {
    for (std::size_t i = 1; i < side.size(); ++i)
      if (side[i].chi2 > level) {
        const ProfilePoint& inner = side[i - 1];
        const ProfilePoint& outer = side[i];
        const double t = std::clamp((level - inner.chi2) / (outer.chi2 - inner.chi2), 0.0, 1.0);
        return inner.value + t * (outer.value - inner.value);
      }
    return side.back().value;
  };
  return {crossing(left), crossing(right)};
}

// The held-out fit of one candidate: each hold-out group left out in turn.
struct HeldOut {
  std::vector<double> error; // per observable, SI
  double chi2 = 0.0;
  std::vector<double> refitted; // the parameter fitted without each group in turn
};

// Simulated mean at `value`, linear between the two simulated values around it.
double interpolatedMean(const std::vector<SimulatedValue>& simulated, double value,
                        std::size_t comparison) {
  if (simulated.size() == 1)
    return simulated.front().comparisons[comparison].simulated_mean;
  std::size_t upper = 1;
  while (upper + 1 < simulated.size() && simulated[upper].value < value)
    ++upper;
  const SimulatedValue& a = simulated[upper - 1];
  const SimulatedValue& b = simulated[upper];
  const double t = std::clamp((value - a.value) / (b.value - a.value), 0.0, 1.0);
  return (1.0 - t) * a.comparisons[comparison].simulated_mean +
         t * b.comparisons[comparison].simulated_mean;
}

HeldOut heldOut(const std::vector<SimulatedValue>& simulated,
                const std::vector<Condition>& conditions, std::size_t observable_count,
                bool refit) {
  std::vector<std::string> groups;
  for (const Condition& condition : conditions)
    if (std::find(groups.begin(), groups.end(), condition.holdout_group) == groups.end())
      groups.push_back(condition.holdout_group);
  HeldOut result;
  std::vector<double> squared(observable_count, 0.0);
  std::vector<int> counts(observable_count, 0);
  for (const std::string& group : groups) {
    double fitted = simulated.front().value;
    if (refit && simulated.size() > 1) {
      std::vector<ProfilePoint> profile;
      for (const SimulatedValue& value : simulated) {
        double chi2 = 0.0;
        for (std::size_t c = 0; c < conditions.size(); ++c)
          if (conditions[c].holdout_group != group || groups.size() == 1)
            chi2 += value.condition_chi2[c];
        profile.push_back({value.value, chi2});
      }
      fitted = profileMinimum(profile).value;
      result.refitted.push_back(fitted);
    }
    // The simulated value nearest the refit supplies the standard error of the difference.
    const auto nearest = std::min_element(
        simulated.begin(), simulated.end(), [fitted](const auto& a, const auto& b) {
          return std::abs(a.value - fitted) < std::abs(b.value - fitted);
        });
    for (std::size_t i = 0; i < nearest->comparisons.size(); ++i) {
      const Comparison& reference = nearest->comparisons[i];
      if (conditions[reference.condition].holdout_group != group ||
          std::isnan(reference.measured_mean))
        continue;
      const double predicted = interpolatedMean(simulated, fitted, i);
      const double difference = reference.measured_mean - predicted;
      if (std::isnan(difference))
        continue;
      squared[reference.observable] += difference * difference;
      ++counts[reference.observable];
      if (reference.standard_error > 0.0)
        result.chi2 +=
            (difference / reference.standard_error) * (difference / reference.standard_error);
    }
  }
  for (std::size_t k = 0; k < observable_count; ++k)
    result.error.push_back(counts[k] > 0 ? std::sqrt(squared[k] / counts[k]) : kNaN);
  return result;
}

std::string formatValue(double value) {
  return fmt::format("{:.4g}", value);
}

} // namespace

std::vector<std::string> Candidate::overridesAt(double value) const {
  std::vector<std::string> overrides = fixed_overrides;
  if (discrete)
    return overrides; // the alternative's overrides are fixed_overrides
  overrides.push_back(fmt::format("{}={:.17g}", key, value));
  return overrides;
}

Comparison compareReplicates(const std::vector<double>& measured, int replicates_per_row,
                             const std::vector<double>& simulated, double noise_floor,
                             double significance) {
  Comparison comparison;
  const MeanAndSd m = meanAndSd(measured);
  const MeanAndSd y = meanAndSd(simulated);
  comparison.measured_mean = m.mean;
  comparison.measured_sd = m.sd;
  comparison.measured_count = m.count * std::max(1, replicates_per_row);
  comparison.simulated_mean = y.mean;
  comparison.simulated_sd = y.sd;
  comparison.simulated_count = y.count;
  if (m.count == 0 || y.count == 0) {
    comparison.z = kNaN;
    comparison.p = kNaN;
    return comparison;
  }
  // Pooled replicate variance; a measured mean of several replicates has no spread of its
  // own in the file, so the simulated spread stands for both.
  double variance = 0.0;
  int dof = 0;
  if (m.count > 1 && replicates_per_row <= 1) {
    variance += (m.count - 1) * m.sd * m.sd;
    dof += m.count - 1;
  }
  if (y.count > 1) {
    variance += (y.count - 1) * y.sd * y.sd;
    dof += y.count - 1;
  }
  variance = dof > 0 ? variance / dof : 0.0;
  variance = std::max(variance, noise_floor * noise_floor);
  comparison.replicate_variance = variance;
  const double standard_error =
      std::sqrt(variance * (1.0 / comparison.measured_count + 1.0 / comparison.simulated_count));
  comparison.standard_error = standard_error;
  const double difference = comparison.measured_mean - comparison.simulated_mean;
  comparison.z =
      standard_error > 0.0 ? difference / standard_error : (difference == 0.0 ? 0.0 : kNaN);
  comparison.p = doe::tTwoSidedProbability(comparison.z, std::max(1, dof));
  comparison.exceeds_noise = std::isfinite(comparison.p) && comparison.p < significance;
  return comparison;
}

Diagnosis diagnose(const std::vector<Observable>& observables,
                   const std::vector<Condition>& conditions, const ReplicateSimulator& simulate,
                   const std::vector<Candidate>& candidates, const DiagnosisSettings& settings) {
  Engine engine(observables, conditions, simulate, settings);
  const auto per_value =
      conditions.size() * static_cast<std::size_t>(settings.simulated_replicates);
  std::size_t planned_values = 1;
  for (const Candidate& candidate : candidates)
    planned_values += candidate.discrete ? 1 : static_cast<std::size_t>(settings.grid_values);
  for (const Candidate& candidate : candidates)
    planned_values += candidate.discrete ? 0 : static_cast<std::size_t>(settings.refine_values);
  planned_values += static_cast<std::size_t>(settings.refine_candidates * settings.refine_values);
  engine.setPlannedRuns(planned_values * per_value);

  Diagnosis diagnosis;
  diagnosis.observables = observables;
  diagnosis.conditions = conditions;
  const SimulatedValue baseline = engine.simulateValues({0.0}, {{}}).front();
  diagnosis.baseline = baseline.comparisons;
  diagnosis.baseline_chi2 = baseline.chi2;
  const HeldOut baseline_heldout = heldOut({baseline}, conditions, observables.size(), false);
  diagnosis.baseline_heldout_error = baseline_heldout.error;
  diagnosis.baseline_heldout_chi2 = baseline_heldout.chi2;

  // Coarse profiles of every candidate.
  std::vector<std::vector<SimulatedValue>> simulated(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& candidate = candidates[i];
    std::vector<double> values =
        candidate.discrete ? std::vector<double>{1.0}
                           : evenlySpaced(candidate.low, candidate.high, settings.grid_values);
    std::vector<std::vector<std::string>> overrides;
    for (double value : values)
      overrides.push_back(candidate.overridesAt(value));
    simulated[i] = engine.simulateValues(values, overrides);
  }
  const auto profileOf = [](const std::vector<SimulatedValue>& values) {
    std::vector<ProfilePoint> profile;
    for (const SimulatedValue& value : values)
      profile.push_back({value.value, value.chi2});
    return profile;
  };
  const auto coarseScore = [&](std::size_t i) {
    return diagnosis.baseline_chi2 - profileMinimum(profileOf(simulated[i])).chi2;
  };

  // Refinement, between the best point's neighbours: a first round for every continuous
  // candidate (a narrow well can hide between coarse points), a second for the leaders.
  const auto refine = [&](std::size_t i) {
    if (candidates[i].discrete || settings.refine_values <= 0)
      return;
    const std::vector<ProfilePoint> profile = profileOf(simulated[i]);
    const ProfilePoint best = profileMinimum(profile);
    const auto nearest = std::min_element(profile.begin(), profile.end(), [&](auto& a, auto& b) {
      return std::abs(a.value - best.value) < std::abs(b.value - best.value);
    });
    const std::size_t index = static_cast<std::size_t>(nearest - profile.begin());
    const double low = profile[index == 0 ? 0 : index - 1].value;
    const double high = profile[std::min(index + 1, profile.size() - 1)].value;
    std::vector<double> values = evenlySpaced(low, high, settings.refine_values + 2);
    values.erase(values.begin());
    values.pop_back();
    std::vector<std::vector<std::string>> overrides;
    for (double value : values)
      overrides.push_back(candidates[i].overridesAt(value));
    for (SimulatedValue& value : engine.simulateValues(values, overrides))
      simulated[i].push_back(std::move(value));
    std::sort(simulated[i].begin(), simulated[i].end(),
              [](const auto& a, const auto& b) { return a.value < b.value; });
  };
  for (std::size_t i = 0; i < candidates.size(); ++i)
    refine(i);
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return coarseScore(a) > coarseScore(b); });
  for (std::size_t rank = 0;
       rank < order.size() && rank < static_cast<std::size_t>(settings.refine_candidates); ++rank)
    refine(order[rank]);

  // The interval's rise above the minimum. Wilks' 3.84 assumes known replicate variances;
  // here each comes from a few replicates (dof of the pooled estimate), so the rise is the
  // 95 % quantile of F(1, dof) instead (the square of Student's t), and it is scaled by the
  // Birge ratio chi^2_min / (N - 1) when the best fit is worse than the noise allows.
  int pooled_dof = std::numeric_limits<int>::max();
  for (const Condition& condition : conditions) {
    const int measured_dof =
        condition.replicates_per_row > 1 ? 0 : static_cast<int>(condition.measured.size()) - 1;
    pooled_dof = std::min(pooled_dof, measured_dof + settings.simulated_replicates - 1);
  }
  const double wilks = doe::fQuantile(0.95, 1.0, std::max(1, pooled_dof));
  const double terms = static_cast<double>(baseline.comparisons.size());
  double interval_rise = wilks;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    CandidateResult result;
    result.candidate = candidates[i];
    result.profile = profileOf(simulated[i]);
    const ProfilePoint best = profileMinimum(result.profile);
    result.value = best.value;
    result.chi2 = best.chi2;
    interval_rise = wilks * std::max(1.0, best.chi2 / std::max(1.0, terms - 1.0));
    const auto [low, high] = profileInterval(result.profile, best, best.chi2 + interval_rise);
    result.interval_low = candidates[i].discrete ? best.value : low;
    result.interval_high = candidates[i].discrete ? best.value : high;
    // One parameter (or one model choice) more than the baseline: AIC's 2k with k = 1.
    result.score = diagnosis.baseline_chi2 - result.chi2 - 2.0;
    const HeldOut held =
        heldOut(simulated[i], conditions, observables.size(), !candidates[i].discrete);
    result.heldout_error = held.error;
    result.heldout_chi2 = held.chi2;
    // The jackknife over hold-out groups (Efron and Tibshirani 1993, ch. 11) sees every source
    // of scatter in the estimate, also what the replicate variances miss (seeds that tumble
    // off their line make the statistics heavy-tailed); the interval reported is the wider
    // of the profile's and the jackknife's theta +- t(0.975, G - 1) SE.
    const std::size_t groups = held.refitted.size();
    if (groups >= 3) {
      double mean_refit = 0.0;
      for (double value : held.refitted)
        mean_refit += value / static_cast<double>(groups);
      double squares = 0.0;
      for (double value : held.refitted)
        squares += (value - mean_refit) * (value - mean_refit);
      const double jackknife_se =
          std::sqrt(static_cast<double>(groups - 1) / static_cast<double>(groups) * squares);
      const double half_width =
          doe::tQuantile(0.975, static_cast<double>(groups - 1)) * jackknife_se;
      result.interval_low =
          std::max(candidates[i].low, std::min(result.interval_low, best.value - half_width));
      result.interval_high =
          std::min(candidates[i].high, std::max(result.interval_high, best.value + half_width));
    }
    const auto nearest = std::min_element(
        simulated[i].begin(), simulated[i].end(), [&](const auto& a, const auto& b) {
          return std::abs(a.value - best.value) < std::abs(b.value - best.value);
        });
    result.comparisons = nearest->comparisons;
    diagnosis.candidates.push_back(std::move(result));
  }
  std::stable_sort(diagnosis.candidates.begin(), diagnosis.candidates.end(),
                   [](const auto& a, const auto& b) { return a.score > b.score; });
  diagnosis.simulations = engine.runsMade();

  // The verdict.
  if (diagnosis.candidates.empty()) {
    diagnosis.verdict = "No candidate effects were screened.";
    return diagnosis;
  }
  const CandidateResult& best = diagnosis.candidates[0];
  const double runner_up = diagnosis.candidates.size() > 1 ? diagnosis.candidates[1].score : -2.0;
  const double margin = best.score - runner_up;
  const bool generalises = best.heldout_chi2 < diagnosis.baseline_heldout_chi2;
  if (best.score >= settings.name_score && margin >= settings.name_margin && generalises) {
    diagnosis.named = 0;
    diagnosis.verdict = fmt::format(
        "The cause is {}: {} = {} {} (95 % interval {} to {}). It lowers AIC by {:.1f} against "
        "no effect (named from {:.0f}) and beats the runner-up{} by {:.1f} (named from {:.0f}); "
        "held-out chi^2 {:.1f} against the baseline's {:.1f}.",
        best.candidate.effect, best.candidate.parameter, formatValue(best.value),
        best.candidate.unit, formatValue(best.interval_low), formatValue(best.interval_high),
        best.score, settings.name_score,
        diagnosis.candidates.size() > 1 ? " (" + diagnosis.candidates[1].candidate.effect + ")"
                                        : "",
        margin, settings.name_margin, best.heldout_chi2, diagnosis.baseline_heldout_chi2);
    // Named is not the same as explained: say when the fit still misses by far more than the
    // noise, or sits at the edge of the effect's physical range.
    const double per_term = best.chi2 / std::max(1.0, terms);
    if (per_term > 4.0)
      diagnosis.verdict += fmt::format(
          " It explains only part of the disagreement: chi^2 per comparison is still {:.1f} "
          "after the fit (about 1 expected), so a cause outside the catalog remains.",
          per_term);
    if (!best.candidate.discrete &&
        (best.value <= best.candidate.low || best.value >= best.candidate.high))
      diagnosis.verdict += fmt::format(" Its value lies at the edge of its physical range ({} to "
                                       "{} {}).",
                                       formatValue(best.candidate.low),
                                       formatValue(best.candidate.high), best.candidate.unit);
  } else if (best.score >= settings.name_score && margin >= settings.name_margin) {
    diagnosis.verdict = fmt::format(
        "No cause is named: {} fits these conditions (AIC lower by {:.1f}) but does not predict "
        "the held-out ones better than the baseline (held-out chi^2 {:.1f} against {:.1f}), so "
        "the fit does not generalise.",
        best.candidate.effect, best.score, best.heldout_chi2, diagnosis.baseline_heldout_chi2);
  } else if (best.score < settings.name_score) {
    diagnosis.verdict = fmt::format(
        "No effect found: the best candidate, {}, lowers AIC by only {:.1f} against the "
        "baseline (a cause is named from {:.0f}). The data agree with the baseline model "
        "within replicate noise, or the cause is not in the catalog.",
        best.candidate.effect, best.score, settings.name_score);
  } else {
    std::string tied;
    for (const CandidateResult& candidate : diagnosis.candidates)
      if (best.score - candidate.score < settings.name_margin)
        tied += (tied.empty() ? "" : ", ") + candidate.candidate.effect;
    diagnosis.verdict = fmt::format(
        "The data cannot tell the leading candidates apart: {} (AIC margin {:.1f}, a cause is "
        "named from {:.0f}{}).",
        tied, margin, settings.name_margin,
        generalises ? "" : "; and the best one does not improve the held-out conditions");
  }
  return diagnosis;
}

std::vector<std::size_t> spreadConditions(std::size_t condition_count, int count) {
  std::vector<std::size_t> picked;
  if (condition_count == 0 || count <= 0)
    return picked;
  const std::size_t wanted =
      std::min<std::size_t>(condition_count, static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < wanted; ++i) {
    const std::size_t index =
        wanted == 1 ? 0 : (i * (condition_count - 1) + (wanted - 1) / 2) / (wanted - 1);
    if (picked.empty() || picked.back() != index)
      picked.push_back(index);
  }
  return picked;
}

Confirmation confirmCause(const Diagnosis& diagnosis, const CandidateResult& cause,
                          const std::vector<std::size_t>& conditions,
                          const std::vector<bool>& observables_used,
                          const ReplicateSimulator& simulate, const std::string& fidelity,
                          const DiagnosisSettings& settings) {
  const std::size_t observable_count = diagnosis.observables.size();
  // The subset, with the observables not compared blanked out (their z is then NaN and
  // leaves chi^2 alone).
  std::vector<Condition> subset;
  for (std::size_t c : conditions) {
    Condition condition = diagnosis.conditions.at(c);
    for (std::vector<double>& row : condition.measured)
      for (std::size_t k = 0; k < observable_count; ++k)
        if (!observables_used.at(k))
          row.at(k) = kNaN;
    subset.push_back(std::move(condition));
  }
  // A fresh sample: run seeds come from the position in the subset, not the screening's.
  const ReplicateSimulator on_subset =
      [&](std::size_t index, const std::vector<std::string>& overrides, std::uint64_t seed) {
        return simulate(conditions.at(index), overrides, seed);
      };
  Engine engine(diagnosis.observables, subset, on_subset, settings);
  engine.setPlannedRuns(2 * subset.size() *
                        static_cast<std::size_t>(settings.simulated_replicates));
  const std::vector<SimulatedValue> values = engine.simulateValues(
      {cause.candidate.baseline, cause.value}, {{}, cause.candidate.overridesAt(cause.value)});

  Confirmation confirmation;
  confirmation.fidelity = fidelity;
  confirmation.conditions = conditions;
  confirmation.observables_used = observables_used;
  confirmation.simulations = engine.runsMade();
  const auto remapped = [&](std::vector<Comparison> rows) {
    for (Comparison& row : rows)
      row.condition = conditions.at(row.condition);
    return rows;
  };
  const auto rmsErrors = [&](const std::vector<Comparison>& rows) {
    std::vector<double> sum(observable_count, 0.0);
    std::vector<int> count(observable_count, 0);
    for (const Comparison& row : rows)
      if (std::isfinite(row.measured_mean) && std::isfinite(row.simulated_mean)) {
        const double difference = row.measured_mean - row.simulated_mean;
        sum[row.observable] += difference * difference;
        ++count[row.observable];
      }
    std::vector<double> error(observable_count, kNaN);
    for (std::size_t k = 0; k < observable_count; ++k)
      if (count[k] > 0 && observables_used[k])
        error[k] = std::sqrt(sum[k] / count[k]);
    return error;
  };
  confirmation.baseline = remapped(values[0].comparisons);
  confirmation.extended = remapped(values[1].comparisons);
  // Both models on one scale per comparison (the rows of the two lists pair up: the same
  // loops over conditions and observables made them).
  for (std::size_t row = 0; row < confirmation.baseline.size(); ++row) {
    const Comparison& baseline = confirmation.baseline[row];
    const Comparison& extended = confirmation.extended.at(row);
    const double common_variance = 0.5 * (baseline.standard_error * baseline.standard_error +
                                          extended.standard_error * extended.standard_error);
    const auto scaled = [&](const Comparison& comparison) {
      const double difference = comparison.measured_mean - comparison.simulated_mean;
      return difference * difference / common_variance;
    };
    if (!std::isfinite(baseline.z) || !std::isfinite(extended.z) || !(common_variance > 0.0))
      continue;
    confirmation.baseline_chi2 += scaled(baseline);
    confirmation.extended_chi2 += scaled(extended);
  }
  confirmation.baseline_error = rmsErrors(confirmation.baseline);
  confirmation.extended_error = rmsErrors(confirmation.extended);
  confirmation.confirmed = confirmation.extended_chi2 < confirmation.baseline_chi2;
  return confirmation;
}

} // namespace seedtwin::diagnose
