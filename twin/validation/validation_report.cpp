#include "twin/validation/validation_report.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace seedtwin::validation {

namespace {

std::string jsonString(const std::string& text) {
  std::string quoted = "\"";
  for (const char character : text) {
    if (character == '"' || character == '\\')
      quoted += '\\';
    if (character == '\n') {
      quoted += "\\n";
      continue;
    }
    quoted += character;
  }
  return quoted + "\"";
}

std::string jsonNumber(double value) {
  return std::isfinite(value) ? fmt::format("{:.6g}", value) : "null";
}

std::string jsonOptional(const std::optional<double>& value) {
  return value ? jsonNumber(*value) : "null";
}

std::string number(double value) {
  return fmt::format("{:.3g}", value);
}

std::string signedNumber(double value) {
  return fmt::format("{:+.3g}", value);
}

// "SD over n" for a mean, "SE of the difference" for a range.
std::string spreadKind(const PaperValue& value) {
  return value.twin.reduction == Reduction::Range ? "se_of_difference" : "sd";
}

std::string judgeText(const TrendJudge& judge) {
  switch (judge.kind) {
  case JudgeKind::Increasing:
    return "increasing (every step up)";
  case JudgeKind::Decreasing:
    return "decreasing (every step down)";
  case JudgeKind::OverallIncreasing:
    return "overall increasing (slope > 0, last > first)";
  case JudgeKind::DipAt:
    return fmt::format("dip at {:g}", judge.parameter);
  case JudgeKind::AtMost:
    return fmt::format("at most {:g}", judge.parameter);
  case JudgeKind::NearlyConstant:
    return fmt::format("nearly constant (range <= {:.0f} % of the mean)", 100.0 * judge.parameter);
  case JudgeKind::MinimumInside:
    return "smallest inside the range";
  case JudgeKind::Extremes:
    return fmt::format("largest {}, smallest {}", judge.largest.empty() ? "any" : judge.largest,
                       judge.smallest.empty() ? "any" : judge.smallest);
  }
  return "?";
}

std::string verdictWord(const TrendVerdict& verdict) {
  if (!verdict.evaluated)
    return "not run";
  return verdict.reproduced ? "yes" : "no";
}

std::string paperCell(const PaperValue& value) {
  return value.paper ? fmt::format("{:g}", *value.paper) : value.paper_text;
}

std::string twinCell(const ValueResult& row) {
  return row.twin.valid() ? number(row.twin.mean) : "not run";
}

std::string spreadCell(const ValueResult& row) {
  if (!row.twin.valid())
    return "";
  const std::string kind = row.value.twin.reduction == Reduction::Range ? "SE" : "SD";
  return fmt::format("{} {} (n = {}; 95 % +- {})", kind, number(row.twin.sd), row.twin.replicates,
                     number(row.twin.ci95));
}

std::string replicatesText(const ReportHeader& header) {
  return fmt::format(
      "piling {} heap(s) per variety of {} seeds, throwing {} drop(s) per condition, "
      "strip {} run(s) per condition (the paper: {}, {}, {})",
      header.piling_replicates, header.piling_seed_count, header.throwing_replicates,
      header.strip_replicates, header.paper_replicates.piling, header.paper_replicates.throwing,
      header.paper_replicates.strip);
}

struct Tally {
  int agree = 0, disagree = 0, no_paper = 0, not_run = 0;
  int reproduced = 0, not_reproduced = 0, trends_not_run = 0;
};

Tally tallyOf(const ValidationResult& result) {
  Tally tally;
  for (const ValueResult& row : result.values) {
    tally.agree += row.agreement == Agreement::Agrees ? 1 : 0;
    tally.disagree += row.agreement == Agreement::Disagrees ? 1 : 0;
    tally.no_paper += row.agreement == Agreement::NoPaperNumber ? 1 : 0;
    tally.not_run += row.agreement == Agreement::NotRun ? 1 : 0;
  }
  for (const TrendResult& row : result.trends) {
    tally.reproduced += row.verdict.evaluated && row.verdict.reproduced ? 1 : 0;
    tally.not_reproduced += row.verdict.evaluated && !row.verdict.reproduced ? 1 : 0;
    tally.trends_not_run += row.verdict.evaluated ? 0 : 1;
  }
  return tally;
}

} // namespace

std::string validationMarkdown(const ValidationResult& result, const ReportHeader& header) {
  std::string md = "# seedtwin against the paper's measurements\n\n";
  md +=
      fmt::format("Reference: {} (values from `{}`).\n\n", header.paper_source, header.paper_file);
  md += fmt::format("- Fidelity: **{}**{}{}\n", header.fidelity,
                    header.fidelity == "rigid"
                        ? " (tray.soil_model = rigid: the soil is a rigid plane with the seed-soil "
                          "coefficients of Table 9 and a JKR pull-off, no DEM bed)"
                        : " (the layouts as shipped: the EEPA soil bed under every seed)",
                    header.quick ? "; `--quick`" : "");
  md += "- Heaps rest on a rigid soil plane at every fidelity (twin/piling_experiment.h).\n";
  md += fmt::format("- Replicates: {}.\n", replicatesText(header));
  for (const std::string& skipped : header.skipped)
    md += fmt::format("- Not run: {}.\n", skipped);
  md += fmt::format("- Seed {}, {} thread(s), {}; wall time {:.1f} s.\n", header.seed,
                    header.threads, header.version, header.wall_seconds);
  md += fmt::format("- A value agrees when |twin - paper| is within the paper's own simulation's "
                    "difference from its test where the paper states one, else within {:.0f} % "
                    "of the paper's value. Spreads are over the twin's replicates.\n\n",
                    100.0 * header.agreement_relative);

  const Tally tally = tallyOf(result);
  md += "## Summary\n\n";
  md +=
      fmt::format("Of the paper's numbers, {} agree and {} disagree ({} not run); {} further "
                  "twin values have no printed number to compare with. Of {} stated trends the "
                  "twin reproduces {}, not {} ({} not run).\n\n",
                  tally.agree, tally.disagree, tally.not_run, tally.no_paper, result.trends.size(),
                  tally.reproduced, tally.not_reproduced, tally.trends_not_run);
  std::vector<const ValueResult*> disagreements;
  for (const ValueResult& row : result.values)
    if (row.agreement == Agreement::Disagrees)
      disagreements.push_back(&row);
  std::sort(disagreements.begin(), disagreements.end(), [](const auto* a, const auto* b) {
    return std::abs(a->difference->relative) > std::abs(b->difference->relative);
  });
  if (!disagreements.empty()) {
    md += "Where the twin disagrees, largest relative difference first:\n\n";
    for (const ValueResult* row : disagreements)
      md += fmt::format("- {}: twin {} {}, paper {:g} {}: off by {} {} ({:+.0f} %).\n",
                        row->value.what, number(row->twin.mean), row->value.unit, *row->value.paper,
                        row->value.unit, signedNumber(row->difference->absolute), row->value.unit,
                        100.0 * row->difference->relative);
    md += "\n";
  }

  md += "## Values\n\n";
  md += "| id | what | twin | spread | paper | difference | relative | tolerance | verdict | "
        "source |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ValueResult& row : result.values) {
    std::string paper = paperCell(row.value);
    if (row.value.paper_simulation_difference)
      paper +=
          fmt::format(" (paper's simulation off by {:g})", *row.value.paper_simulation_difference);
    md += fmt::format("| {} | {} | {}{} | {} | {}{} | {} | {} | {} | {} | {} |\n", row.value.id,
                      row.value.what, twinCell(row), row.twin.valid() ? " " + row.value.unit : "",
                      spreadCell(row), paper, row.value.paper ? " " + row.value.unit : "",
                      row.difference ? signedNumber(row.difference->absolute) : "",
                      row.difference ? fmt::format("{:+.1f} %", 100.0 * row.difference->relative)
                                     : "",
                      row.value.paper ? number(row.tolerance) : "", agreementName(row.agreement),
                      row.value.source);
  }

  md += "\n## Trends\n\n| id | statement | judge | reproduced | the twin's numbers | source "
        "|\n|---|---|---|---|---|---|\n";
  for (const TrendResult& row : result.trends)
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", row.trend.id, row.trend.statement,
                      judgeText(row.trend.judge), verdictWord(row.verdict), row.verdict.evidence,
                      row.trend.source);

  md += "\n## Runs\n\n| condition | replicates | not at rest | wall s | note "
        "|\n|---|---|---|---|---|\n";
  int not_settled = 0;
  for (const RunRecord& run : header.runs) {
    md += fmt::format("| {} | {} | {} | {:.1f} | {} |\n", run.condition, run.replicates,
                      run.not_settled, run.wall_seconds, run.note);
    not_settled += run.not_settled;
  }
  if (not_settled > 0)
    md += fmt::format("\n{} seed(s) or heap(s) had not come to rest within run.time_limit_s; "
                      "their values are those reached by then.\n",
                      not_settled);
  md += "\nConditions the paper leaves unstated (drop height and orientation of the "
        "inclination and orientation tests, the meaning of \"almost on one line\" and \"barely "
        "changes\") are chosen in the header of the reference file; docs/validation.md explains "
        "the comparison.\n";
  return md;
}

std::string validationJson(const ValidationResult& result, const ReportHeader& header) {
  const Tally tally = tallyOf(result);
  std::string json = "{\n";
  json += fmt::format("  \"paper\": {},\n  \"paper_values_file\": {},\n",
                      jsonString(header.paper_source), jsonString(header.paper_file));
  json += fmt::format("  \"fidelity\": {},\n  \"quick\": {},\n", jsonString(header.fidelity),
                      header.quick ? "true" : "false");
  json +=
      fmt::format("  \"replicates\": {{\"piling\": {}, \"throwing\": {}, \"strip\": {}}},\n",
                  header.piling_replicates, header.throwing_replicates, header.strip_replicates);
  json +=
      fmt::format("  \"paper_replicates\": {{\"piling\": {}, \"throwing\": {}, \"strip\": {}}},\n",
                  header.paper_replicates.piling, header.paper_replicates.throwing,
                  header.paper_replicates.strip);
  json += fmt::format("  \"piling_seed_count\": {},\n", jsonString(header.piling_seed_count));
  json += "  \"not_run\": [";
  for (size_t i = 0; i < header.skipped.size(); ++i)
    json += (i == 0 ? "" : ", ") + jsonString(header.skipped[i]);
  json += "],\n";
  json += fmt::format("  \"agreement_relative\": {},\n  \"seed\": {},\n  \"threads\": {},\n  "
                      "\"version\": {},\n  \"wall_seconds\": {},\n",
                      jsonNumber(header.agreement_relative), header.seed, header.threads,
                      jsonString(header.version), jsonNumber(header.wall_seconds));
  json += fmt::format("  \"summary\": {{\"agree\": {}, \"disagree\": {}, \"no_paper_number\": {}, "
                      "\"not_run\": {}, \"trends_reproduced\": {}, \"trends_not_reproduced\": {}, "
                      "\"trends_not_run\": {}}},\n",
                      tally.agree, tally.disagree, tally.no_paper, tally.not_run, tally.reproduced,
                      tally.not_reproduced, tally.trends_not_run);
  json += "  \"values\": [\n";
  for (size_t i = 0; i < result.values.size(); ++i) {
    const ValueResult& row = result.values[i];
    const bool run = row.twin.valid();
    json += fmt::format(
        "    {{\"id\": {}, \"what\": {}, \"unit\": {}, \"source\": {}, \"paper\": {}, "
        "\"paper_text\": {}, \"paper_simulation_difference\": {}, \"twin\": {}, \"spread\": {}, "
        "\"spread_kind\": {}, \"ci95\": {}, \"replicates\": {}, \"difference\": {}, "
        "\"relative_difference\": {}, \"tolerance\": {}, \"verdict\": {}}}{}\n",
        jsonString(row.value.id), jsonString(row.value.what), jsonString(row.value.unit),
        jsonString(row.value.source), jsonOptional(row.value.paper),
        jsonString(row.value.paper_text), jsonOptional(row.value.paper_simulation_difference),
        run ? jsonNumber(row.twin.mean) : "null", run ? jsonNumber(row.twin.sd) : "null",
        jsonString(spreadKind(row.value)), run ? jsonNumber(row.twin.ci95) : "null",
        row.twin.replicates, row.difference ? jsonNumber(row.difference->absolute) : "null",
        row.difference ? jsonNumber(row.difference->relative) : "null",
        row.value.paper ? jsonNumber(row.tolerance) : "null",
        jsonString(agreementName(row.agreement)), i + 1 < result.values.size() ? "," : "");
  }
  json += "  ],\n  \"trends\": [\n";
  for (size_t i = 0; i < result.trends.size(); ++i) {
    const TrendResult& row = result.trends[i];
    json +=
        fmt::format("    {{\"id\": {}, \"statement\": {}, \"source\": {}, \"judge\": {}, "
                    "\"reproduced\": {}, \"evidence\": {}, \"x\": {}, \"x_unit\": {}, "
                    "\"series\": [",
                    jsonString(row.trend.id), jsonString(row.trend.statement),
                    jsonString(row.trend.source), jsonString(judgeText(row.trend.judge)),
                    row.verdict.evaluated ? (row.verdict.reproduced ? "true" : "false") : "null",
                    jsonString(row.verdict.evidence), jsonString(row.trend.x_name),
                    jsonString(row.trend.x_unit));
    for (size_t s = 0; s < row.series.size(); ++s) {
      const SeriesResult& series = row.series[s];
      json += fmt::format("{}{{\"name\": {}, \"reproduced\": {}, \"points\": [", s == 0 ? "" : ", ",
                          jsonString(series.values.name),
                          series.verdict.evaluated ? (series.verdict.reproduced ? "true" : "false")
                                                   : "null");
      for (size_t p = 0; p < series.values.points.size(); ++p) {
        const Estimate& point = series.values.points[p];
        json += fmt::format(
            "{}{{\"label\": {}, \"x\": {}, \"twin\": {}, \"spread\": {}, \"replicates\": {}}}",
            p == 0 ? "" : ", ", jsonString(series.values.labels[p]), jsonNumber(series.values.x[p]),
            point.valid() ? jsonNumber(point.mean) : "null",
            point.valid() ? jsonNumber(point.sd) : "null", point.replicates);
      }
      json += "]}";
    }
    json += fmt::format("]}}{}\n", i + 1 < result.trends.size() ? "," : "");
  }
  json += "  ],\n  \"runs\": [\n";
  for (size_t i = 0; i < header.runs.size(); ++i) {
    const RunRecord& run = header.runs[i];
    json += fmt::format("    {{\"condition\": {}, \"replicates\": {}, \"not_settled\": {}, "
                        "\"wall_seconds\": {}, \"note\": {}}}{}\n",
                        jsonString(run.condition), run.replicates, run.not_settled,
                        jsonNumber(run.wall_seconds), jsonString(run.note),
                        i + 1 < header.runs.size() ? "," : "");
  }
  json += "  ]\n}\n";
  return json;
}

namespace {

// The paper's printed value at a series point: a value of the same measure and condition.
std::optional<double> paperValueAt(const SeriesPoint& point, const ValidationResult& result) {
  if (point.quantity.reduction != Reduction::Mean || point.quantity.conditions.size() != 1)
    return std::nullopt;
  for (const ValueResult& row : result.values)
    if (row.value.paper && row.value.twin.reduction == Reduction::Mean &&
        row.value.twin.measure == point.quantity.measure &&
        row.value.twin.conditions.front().key() == point.quantity.conditions.front().key())
      return row.value.paper;
  return std::nullopt;
}

} // namespace

std::vector<TrendChart> trendCharts(const ValidationResult& result) {
  std::vector<TrendChart> charts;
  for (const TrendResult& row : result.trends) {
    if (row.trend.x_name.empty() || !row.verdict.evaluated)
      continue;
    TrendChart chart;
    chart.file_stem = "trend-" + row.trend.id;
    chart.panel.title = row.trend.id;
    chart.panel.x_label = fmt::format("{} ({})", row.trend.x_name, row.trend.x_unit);
    const SeriesPoint& first = row.trend.series.front().points.front();
    chart.panel.y_label = fmt::format("{} ({})", measureName(first.quantity.measure),
                                      measureUnit(first.quantity.measure));
    // The twin's series first, then the paper's printed points of each (one series per
    // variety, so that lines join only a variety's own points).
    std::vector<plots::ChartSeries> printed_series;
    for (size_t s = 0; s < row.series.size(); ++s) {
      plots::ChartSeries series{"twin " + row.series[s].values.name, {}};
      plots::ChartSeries printed{"paper " + row.series[s].values.name, {}};
      for (size_t p = 0; p < row.series[s].values.points.size(); ++p) {
        const Estimate& estimate = row.series[s].values.points[p];
        series.points.push_back({row.series[s].values.x[p], estimate.mean, estimate.sd});
        if (const auto paper = paperValueAt(row.trend.series[s].points[p], result))
          printed.points.push_back({row.series[s].values.x[p], *paper, 0.0});
      }
      chart.panel.series.push_back(series);
      if (!printed.points.empty())
        printed_series.push_back(printed);
    }
    chart.panel.series.insert(chart.panel.series.end(), printed_series.begin(),
                              printed_series.end());
    charts.push_back(chart);
  }
  return charts;
}

} // namespace seedtwin::validation
