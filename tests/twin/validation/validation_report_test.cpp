// Claims: validation.md names every number of the reference file (each paper value as
// printed, with its source), the fidelity and replicate counts in its header, says where the
// twin disagrees and by how much (absolute and relative), and gives each trend's verdict with
// its numbers; validation.json has, for every paper number, the twin's value, its spread, the
// paper's value and the difference, and null (not a made-up number) for what was not run;
// the trend charts carry the paper's printed points where a series passes through them.

#include "twin/validation/validation_report.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace seedtwin::validation {
namespace {

// Every condition measured with replicates {v - 1, v + 1}, v a fixed function of its key,
// so that values are known without the twin: v = 10 everywhere except the heaps (0 deg).
Measurements handMadeMeasurements(const PaperValues& paper, bool with_piling) {
  Measurements measurements;
  for (const Condition& condition : requiredConditions(paper)) {
    if (condition.experiment == Experiment::Piling && !with_piling)
      continue;
    ConditionMeasurements& measured = measurements[condition.key()];
    const double v = condition.experiment == Experiment::Piling ? 0.0 : 10.0;
    for (Measure measure : {Measure::Angle, Measure::Bounce, Measure::Roll, Measure::RelativeWidth,
                            Measure::LateralSd, Measure::DeviatingShare})
      measured.replicates[measure] = {v - 1.0, v + 1.0};
  }
  return measurements;
}

ReportHeader header() {
  ReportHeader header;
  header.fidelity = "rigid";
  header.quick = true;
  header.piling_replicates = 2;
  header.throwing_replicates = 2;
  header.strip_replicates = 2;
  header.piling_seed_count = "20";
  header.paper_file = kPaperValuesFile;
  header.paper_source = "Yan et al. 2022";
  header.agreement_relative = 0.25;
  header.version = "seedtwin test";
  header.wall_seconds = 12.5;
  header.runs.push_back({"piling SN42", 2, 0, 7.25, "heaps: 0 seeds out"});
  return header;
}

TEST(ValidationReport, MarkdownNamesEveryPaperNumberTheSettingsAndTheDisagreements) {
  const PaperValues paper = loadPaperValues("");
  const ValidationResult result = compareWithPaper(paper, handMadeMeasurements(paper, true));
  const std::string md = validationMarkdown(result, header());
  for (const PaperValue& value : paper.values) {
    EXPECT_NE(md.find("| " + value.id + " |"), std::string::npos) << value.id;
    EXPECT_NE(md.find(value.source), std::string::npos) << value.id;
    if (value.paper) {
      EXPECT_NE(md.find(fmt::format("{:g}", *value.paper)), std::string::npos) << value.id;
    }
  }
  for (const PaperTrend& trend : paper.trends)
    EXPECT_NE(md.find("| " + trend.id + " |"), std::string::npos) << trend.id;
  EXPECT_NE(md.find("Fidelity: **rigid**"), std::string::npos);
  EXPECT_NE(md.find("piling 2 heap(s) per variety of 20 seeds, throwing 2 drop(s)"),
            std::string::npos);
  EXPECT_NE(md.find("(the paper: 3, 5, 3)"), std::string::npos);
  EXPECT_NE(md.find("wall time 12.5 s"), std::string::npos);
  // Roll at 15 deg, SN42: twin 10, paper 43.16: off by -33.16 mm, -76.8 %.
  EXPECT_NE(md.find("roll on the 15 deg soil plane, SN42: twin 10 mm, paper 43.16 mm: off by "
                    "-33.2 mm (-77 %)"),
            std::string::npos)
      << md;
  // The heap's 0 deg against 19.79 deg: -100 %.
  EXPECT_NE(md.find("| angle_of_repose.SN42 | angle of repose, SN42 | 0 deg |"), std::string::npos);
  EXPECT_NE(md.find("-100.0 %"), std::string::npos);
  // Every throwing series is flat at 10 mm: "increasing" is not reproduced.
  EXPECT_NE(md.find("| roll_grows_with_inclination | "), std::string::npos);
  EXPECT_NE(md.find("| increasing (every step up) | no |"), std::string::npos);
}

TEST(ValidationReport, JsonHasTwinSpreadPaperAndDifferenceForEveryPaperNumber) {
  const PaperValues paper = loadPaperValues("");
  const ValidationResult result = compareWithPaper(paper, handMadeMeasurements(paper, false));
  const YAML::Node json = YAML::Load(validationJson(result, header())); // JSON is YAML
  EXPECT_EQ(json["fidelity"].as<std::string>(), "rigid");
  EXPECT_TRUE(json["quick"].as<bool>());
  EXPECT_EQ(json["replicates"]["throwing"].as<int>(), 2);
  EXPECT_EQ(json["paper_replicates"]["throwing"].as<int>(), 5);
  ASSERT_EQ(json["values"].size(), paper.values.size());
  for (size_t i = 0; i < paper.values.size(); ++i) {
    const YAML::Node value = json["values"][i];
    EXPECT_EQ(value["id"].as<std::string>(), paper.values[i].id);
    if (!paper.values[i].paper)
      continue;
    EXPECT_DOUBLE_EQ(value["paper"].as<double>(), *paper.values[i].paper) << paper.values[i].id;
    if (paper.values[i].twin.conditions.front().experiment == Experiment::Piling) {
      // Not run: null twin value and difference, verdict "not run".
      EXPECT_TRUE(value["twin"].IsNull());
      EXPECT_TRUE(value["difference"].IsNull());
      EXPECT_EQ(value["verdict"].as<std::string>(), "not run");
      continue;
    }
    const double twin = paper.values[i].twin.reduction == Reduction::Range ? 0.0 : 10.0;
    EXPECT_DOUBLE_EQ(value["twin"].as<double>(), twin) << paper.values[i].id;
    EXPECT_GE(value["spread"].as<double>(), 0.0);
    EXPECT_NEAR(value["difference"].as<double>(), twin - *paper.values[i].paper, 1e-5);
    EXPECT_NEAR(value["relative_difference"].as<double>(),
                (twin - *paper.values[i].paper) / *paper.values[i].paper, 1e-5);
    EXPECT_EQ(value["replicates"].as<int>(), 2);
  }
  // Spread over {9, 11}: SD sqrt(2).
  EXPECT_NEAR(json["values"][3]["spread"].as<double>(), std::sqrt(2.0), 1e-5);
  ASSERT_EQ(json["trends"].size(), paper.trends.size());
  EXPECT_TRUE(json["trends"][0]["series"][0]["points"][0]["twin"].IsScalar());
  EXPECT_EQ(json["runs"][0]["condition"].as<std::string>(), "piling SN42");
}

TEST(ValidationReport, TrendChartsCarryThePaperPointsOnTheirSeries) {
  const PaperValues paper = loadPaperValues("");
  const ValidationResult result = compareWithPaper(paper, handMadeMeasurements(paper, true));
  const std::vector<TrendChart> charts = trendCharts(result);
  const auto inclination = std::find_if(charts.begin(), charts.end(), [](const TrendChart& chart) {
    return chart.file_stem == "trend-roll_grows_with_inclination";
  });
  ASSERT_NE(inclination, charts.end());
  // Three varieties, then the paper's rolls at 0 and 15 deg of each.
  ASSERT_EQ(inclination->panel.series.size(), 6u);
  const plots::ChartSeries& printed = inclination->panel.series[3];
  EXPECT_EQ(printed.label, "paper SN42");
  ASSERT_EQ(printed.points.size(), 2u);
  EXPECT_DOUBLE_EQ(printed.points[0].x, 0.0);
  EXPECT_DOUBLE_EQ(printed.points[0].y, 5.09);
  EXPECT_DOUBLE_EQ(printed.points[1].x, 15.0);
  EXPECT_DOUBLE_EQ(printed.points[1].y, 43.16);
  EXPECT_EQ(inclination->panel.series[5].label, "paper ZD39");
  EXPECT_DOUBLE_EQ(inclination->panel.series[5].points[1].y, 36.2);
}

} // namespace
} // namespace seedtwin::validation
