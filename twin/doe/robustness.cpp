#include "twin/doe/robustness.h"

#include "twin/doe/anova.h"
#include "twin/doe/distributions.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>

namespace seedtwin::doe {

namespace {

constexpr double kNotEstimable = std::numeric_limits<double>::quiet_NaN();

std::vector<double> rowValues(const Eigen::MatrixXd& matrix, int row) {
  std::vector<double> values(static_cast<size_t>(matrix.cols()));
  for (Eigen::Index j = 0; j < matrix.cols(); ++j)
    values[static_cast<size_t>(j)] = matrix(row, j);
  return values;
}

std::vector<int> includedRows(int row_count, const std::vector<int>& excluded) {
  std::vector<int> rows;
  for (int i = 0; i < row_count; ++i)
    if (std::find(excluded.begin(), excluded.end(), i) == excluded.end())
      rows.push_back(i);
  return rows;
}

std::optional<RegressionFit> tryFit(const Model& model, const Coding& coding,
                                    const Eigen::MatrixXd& natural_factors,
                                    const Eigen::VectorXd& response, const std::vector<int>& rows) {
  try {
    return fitRegression(model, coding, selectRows(natural_factors, rows),
                         selectRows(response, rows));
  } catch (const std::invalid_argument&) {
    return std::nullopt; // too few runs left: the test cannot be made
  }
}

// The prediction of `row` from a fit without it, with the half width of its 95 % interval.
void predictFromOthers(RunFlag& flag, const Model& model, const Coding& coding,
                       const Eigen::MatrixXd& natural_factors, const Eigen::VectorXd& response,
                       const std::vector<int>& other_rows, int row) {
  const std::optional<RegressionFit> others =
      tryFit(model, coding, natural_factors, response, other_rows);
  if (!others)
    return;
  const std::vector<double> point = rowValues(natural_factors, row);
  flag.predicted_without = others->surface.predict(point);
  if (others->residual_dof > 0)
    flag.prediction_half_width = tQuantile(0.975, others->residual_dof) * others->sigma *
                                 std::sqrt(1.0 + others->leverageOf(point));
}

// A run tested against the others: its row, Bonferroni-adjusted p value and what to report.
struct RunTest {
  int row = 0;
  double adjusted_p = 1.0; // min(1, p x runs tested)
  RunFlag flag;
};

// Far from its replicates: each run of a design point with >= 3 runs, tested against the mean
// of the others with the pure-error spread of every other replicate.
std::vector<RunTest> replicateTests(const Eigen::MatrixXd& natural_factors,
                                    const Eigen::VectorXd& response, const std::vector<int>& rows,
                                    const std::vector<int>& run_numbers) {
  const std::vector<std::vector<int>> local_groups =
      replicateGroups(selectRows(natural_factors, rows));
  std::vector<RunTest> tests;
  for (const std::vector<int>& group : local_groups) {
    if (group.size() < 3)
      continue; // with two runs nothing says which one is wrong
    for (int candidate : group) {
      double others_mean = 0.0;
      for (int member : group)
        if (member != candidate)
          others_mean += response(rows[member]) / static_cast<double>(group.size() - 1);
      // Pure error of all replicates without the candidate.
      double pure_ss = 0.0;
      int pure_dof = 0;
      for (const std::vector<int>& other_group : local_groups) {
        std::vector<double> values;
        for (int member : other_group)
          if (member != candidate)
            values.push_back(response(rows[member]));
        if (values.size() < 2)
          continue;
        double mean = 0.0;
        for (double value : values)
          mean += value / static_cast<double>(values.size());
        for (double value : values)
          pure_ss += (value - mean) * (value - mean);
        pure_dof += static_cast<int>(values.size()) - 1;
      }
      if (pure_dof < 2 || pure_ss <= 0.0)
        continue;
      const double spread = std::sqrt(pure_ss / pure_dof);
      const double difference = response(rows[candidate]) - others_mean;
      const double scale = std::sqrt(1.0 + 1.0 / static_cast<double>(group.size() - 1));
      const double t = difference / (spread * scale);
      RunTest test;
      test.row = rows[candidate];
      test.adjusted_p =
          std::min(1.0, tTwoSidedProbability(t, pure_dof) * static_cast<double>(rows.size()));
      test.flag.run = run_numbers[static_cast<size_t>(test.row)];
      test.flag.reason = FlagReason::far_from_replicates;
      test.flag.observed = response(test.row);
      test.flag.predicted_without = others_mean;
      test.flag.prediction_half_width = tQuantile(0.975, pure_dof) * spread * scale;
      test.flag.explanation = fmt::format(
          "{:.4g} differs by {:+.4g} from the mean {:.4g} of its {} replicates (t = {:.3g} on "
          "{} dof of pure error, Bonferroni p = {:.2g} over {} runs)",
          test.flag.observed, difference, others_mean, group.size() - 1, t, pure_dof,
          test.adjusted_p, rows.size());
      tests.push_back(test);
    }
  }
  return tests;
}

// An outlier of the model: each run's externally studentized residual in the fit of `rows`.
std::vector<RunTest> outlierTests(const Model& model, const Coding& coding,
                                  const Eigen::MatrixXd& natural_factors,
                                  const Eigen::VectorXd& response, const std::vector<int>& rows,
                                  const std::vector<int>& run_numbers) {
  const std::optional<RegressionFit> fit = tryFit(model, coding, natural_factors, response, rows);
  if (!fit || fit->residual_dof < 2)
    return {};
  std::vector<int> local_numbers;
  for (int row : rows)
    local_numbers.push_back(run_numbers[static_cast<size_t>(row)]);
  const int external_dof = fit->residual_dof - 1;
  const std::vector<RunDiagnostics> diagnostics = runDiagnostics(*fit, local_numbers);
  std::vector<RunTest> tests;
  for (size_t r = 0; r < diagnostics.size(); ++r) {
    const RunDiagnostics& run = diagnostics[r];
    if (std::isnan(run.externally_studentized))
      continue;
    RunTest test;
    test.row = rows[r];
    const double p = tTwoSidedProbability(run.externally_studentized, external_dof);
    test.adjusted_p = std::min(1.0, p * static_cast<double>(rows.size()));
    test.flag.run = run.run;
    test.flag.reason = FlagReason::outlier;
    test.flag.observed = run.observed;
    std::vector<int> others = rows;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(r));
    predictFromOthers(test.flag, model, coding, natural_factors, response, others, rows[r]);
    test.flag.explanation = fmt::format(
        "externally studentized residual {:.3g} (t on {} dof, Bonferroni p = {:.2g} over {} "
        "runs); the other runs predict {:.4g} +- {:.3g} (95 %)",
        run.externally_studentized, external_dof, test.adjusted_p, rows.size(),
        test.flag.predicted_without, test.flag.prediction_half_width);
    tests.push_back(test);
  }
  return tests;
}

const RunTest* worstTest(const std::vector<RunTest>& tests) {
  const RunTest* worst = nullptr;
  for (const RunTest& test : tests)
    if (worst == nullptr || test.adjusted_p < worst->adjusted_p)
      worst = &test;
  return worst;
}

} // namespace

std::string flagReasonName(FlagReason reason) {
  switch (reason) {
  case FlagReason::outside_physical_range:
    return "outside physical range";
  case FlagReason::far_from_replicates:
    return "far from replicates";
  case FlagReason::outlier:
    return "outlier";
  case FlagReason::influential:
    return "influential";
  }
  return "unknown";
}

bool RobustnessReport::excluded(int row) const {
  return std::find(excluded_rows.begin(), excluded_rows.end(), row) != excluded_rows.end();
}

std::vector<RunDiagnostics> runDiagnostics(const RegressionFit& fit,
                                           const std::vector<int>& run_numbers) {
  const int n = fit.runs();
  const int p = static_cast<int>(fit.surface.model.terms.size());
  std::vector<RunDiagnostics> diagnostics;
  for (int i = 0; i < n; ++i) {
    RunDiagnostics run;
    run.run = run_numbers[static_cast<size_t>(i)];
    run.observed = fit.response(i);
    run.fitted = fit.fitted(i);
    run.residual = fit.residuals(i);
    run.leverage = fit.leverage(i);
    const double scale = fit.sigma * std::sqrt(1.0 - run.leverage);
    run.internally_studentized = scale > 0.0 ? run.residual / scale : kNotEstimable;
    const double r2 = run.internally_studentized * run.internally_studentized;
    const int external_dof = n - p - 1;
    if (external_dof >= 1 && std::isfinite(r2)) {
      const double remaining = static_cast<double>(n - p) - r2;
      run.externally_studentized =
          remaining > 0.0 ? run.internally_studentized * std::sqrt(external_dof / remaining)
                          : std::copysign(std::numeric_limits<double>::infinity(), run.residual);
    } else {
      run.externally_studentized = kNotEstimable;
    }
    run.cooks_distance = r2 * run.leverage / (static_cast<double>(p) * (1.0 - run.leverage));
    diagnostics.push_back(run);
  }
  return diagnostics;
}

RobustnessReport checkRuns(const Model& model, const Coding& coding,
                           const Eigen::MatrixXd& natural_factors, const Eigen::VectorXd& response,
                           const std::vector<int>& run_numbers,
                           const RobustnessSettings& settings) {
  RobustnessReport report;
  const int n = static_cast<int>(response.size());
  std::vector<int> excluded;
  auto exclude = [&](RunFlag flag, int row) {
    report.flags.push_back(std::move(flag));
    excluded.push_back(row);
  };

  for (int i = 0; i < n; ++i) {
    const double value = response(i);
    if (std::isfinite(value) && value >= settings.physical_min && value <= settings.physical_max)
      continue;
    RunFlag flag;
    flag.run = run_numbers[static_cast<size_t>(i)];
    flag.reason = FlagReason::outside_physical_range;
    flag.excluded = true;
    flag.observed = value;
    flag.explanation = fmt::format("{:.4g} is outside the physical range [{:g}, {:g}]", value,
                                   settings.physical_min, settings.physical_max);
    exclude(flag, i);
  }

  // Gross errors, one at a time, the worst first: far from replicates, then outliers.
  auto excludeWorst = [&](const std::vector<RunTest>& tests) {
    const RunTest* worst = worstTest(tests);
    if (worst == nullptr || !(worst->adjusted_p < settings.exclusion_alpha))
      return false;
    RunFlag flag = worst->flag;
    flag.excluded = true;
    flag.explanation +=
        fmt::format("; a gross error at level {:g}: left out", settings.exclusion_alpha);
    exclude(flag, worst->row);
    return true;
  };
  while (excludeWorst(
      replicateTests(natural_factors, response, includedRows(n, excluded), run_numbers))) {
  }
  while (excludeWorst(outlierTests(model, coding, natural_factors, response,
                                   includedRows(n, excluded), run_numbers))) {
  }
  // Suspects at the reporting level among the runs kept.
  for (const std::vector<RunTest>& tests :
       {replicateTests(natural_factors, response, includedRows(n, excluded), run_numbers),
        outlierTests(model, coding, natural_factors, response, includedRows(n, excluded),
                     run_numbers)})
    for (const RunTest& test : tests)
      if (test.adjusted_p < settings.alpha) {
        RunFlag flag = test.flag;
        flag.explanation += fmt::format("; suspect at level {:g}, kept (not a gross error at {:g})",
                                        settings.alpha, settings.exclusion_alpha);
        report.flags.push_back(flag);
      }

  const std::vector<int> rows = includedRows(n, excluded);
  if (const std::optional<RegressionFit> fit =
          tryFit(model, coding, natural_factors, response, rows);
      fit && fit->residual_dof > 0) {
    std::vector<int> local_numbers;
    for (int row : rows)
      local_numbers.push_back(run_numbers[static_cast<size_t>(row)]);
    const int p = static_cast<int>(model.terms.size());
    const double threshold = fQuantile(0.5, p, fit->residual_dof);
    for (const RunDiagnostics& run : runDiagnostics(*fit, local_numbers)) {
      if (!(run.cooks_distance > threshold))
        continue;
      RunFlag flag;
      flag.run = run.run;
      flag.reason = FlagReason::influential;
      flag.observed = run.observed;
      flag.explanation = fmt::format(
          "Cook's distance {:.3g} above {:.3g}, the median of F({}, {}): the fit leans on this "
          "run (leverage {:.3g}); kept",
          run.cooks_distance, threshold, p, fit->residual_dof, run.leverage);
      report.flags.push_back(flag);
    }
  }

  if (const std::optional<RegressionFit> all =
          tryFit(model, coding, natural_factors, response, includedRows(n, {})))
    report.diagnostics = runDiagnostics(*all, run_numbers);
  std::sort(excluded.begin(), excluded.end());
  report.excluded_rows = excluded;
  return report;
}

} // namespace seedtwin::doe
