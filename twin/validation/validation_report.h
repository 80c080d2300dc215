#pragma once
// validation.md, validation.json and the trend charts of `seedtwin validate`, from a
// comparison (validation.h) and the header of the run that produced it. Pure text and chart
// data: nothing here runs the twin.

#include "twin/plots/chart.h"
#include "twin/validation/validation.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seedtwin::validation {

// One condition as it was run, for the report's table of runs.
struct RunRecord {
  std::string condition; // Condition::key()
  int replicates = 0;
  int not_settled = 0;
  double wall_seconds = 0.0; // s, wall time of the condition's runs
  std::string note;
};

struct ReportHeader {
  std::string fidelity; // "rigid" or "dem"
  bool quick = false;
  int piling_replicates = 0;
  int throwing_replicates = 0;
  int strip_replicates = 0;
  PaperReplicates paper_replicates;
  std::string piling_seed_count;    // "20" or "as shipped (250)"
  std::vector<std::string> skipped; // conditions the plan left out, with why
  std::string paper_file;           // where the reference values came from
  std::string paper_source;         // the paper
  double agreement_relative = 0.0;
  std::uint64_t seed = 0;
  int threads = 1;
  std::string version; // seedtwin version and git hash
  double wall_seconds = 0.0;
  std::vector<RunRecord> runs;
};

std::string validationMarkdown(const ValidationResult& result, const ReportHeader& header);
std::string validationJson(const ValidationResult& result, const ReportHeader& header);

// One chart panel per trend with an axis: the twin's series (mean, SD bars) and, where the
// paper prints a value at a point of the series, the paper's points.
struct TrendChart {
  std::string file_stem; // "trend-strip_width_grows.SN42"
  plots::ChartPanel panel;
};
std::vector<TrendChart> trendCharts(const ValidationResult& result);

} // namespace seedtwin::validation
