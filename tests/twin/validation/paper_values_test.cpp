// Claims: the reference file compiled into seedtwin (configs/paper/paper_values.yaml) holds
// every number of the paper that `seedtwin validate` compares (the angles of repose, the
// bounces at 0 deg, the rolls at 0 and 15 deg, the orientation differences, ZD39's 1.85 mm,
// the 36.67 % deviating share, the paper's own simulation differences), each with a source in
// the paper, and the stated trends; the conditions they need are each listed once; a file
// with a misspelt key, a measure of the wrong experiment, a unit that does not match or a
// trend axis of the wrong length is refused at its line and column.

#include "twin/config/config_error.h"
#include "twin/validation/paper_values.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <map>

namespace seedtwin::validation {
namespace {

const PaperValue* valueWithId(const PaperValues& paper, const std::string& id) {
  for (const PaperValue& value : paper.values)
    if (value.id == id)
      return &value;
  return nullptr;
}

std::string errorOf(const std::string& text) {
  try {
    parsePaperValues(text, "paper.yaml");
  } catch (const config::ConfigError& error) {
    return error.issues().front().describe();
  }
  return "no error";
}

// As transcribed from the paper (its sections 2.3, 3.4, 5.1-5.4), independently of the file.
const std::map<std::string, double> kPaperNumbers = {
    {"angle_of_repose.SN42", 19.79},       {"angle_of_repose.JD17", 20.32},
    {"angle_of_repose.ZD39", 20.96},       {"bounce_at_0deg.SN42", 1.13},
    {"bounce_at_0deg.JD17", 0.76},         {"bounce_at_0deg.ZD39", 1.62},
    {"bounce_max.ZD39_at_150mm", 1.85},    {"roll_at_0deg.SN42", 5.09},
    {"roll_at_0deg.JD17", 6.25},           {"roll_at_0deg.ZD39", 8.55},
    {"roll_at_15deg.SN42", 43.16},         {"roll_at_15deg.JD17", 25.41},
    {"roll_at_15deg.ZD39", 36.2},          {"roll_orientation_range.SN42", 1.94},
    {"roll_orientation_range.JD17", 2.16}, {"bounce_vertical.ZD39", 1.62},
    {"bounce_vertical.JD17", 0.76},        {"deviating_share.SN42_soil_0.5mps", 36.67}};

TEST(PaperValues, BuiltInFileHoldsEveryComparedNumberWithItsSource) {
  const PaperValues paper = loadPaperValues("");
  EXPECT_EQ(paper.file, kPaperValuesFile);
  EXPECT_EQ(paper.replicates.piling, 3);
  EXPECT_EQ(paper.replicates.throwing, 5);
  EXPECT_EQ(paper.replicates.strip, 3);
  for (const auto& [id, number] : kPaperNumbers) {
    const PaperValue* value = valueWithId(paper, id);
    ASSERT_NE(value, nullptr) << id;
    ASSERT_TRUE(value->paper.has_value()) << id;
    EXPECT_DOUBLE_EQ(*value->paper, number) << id;
    EXPECT_NE(value->source.find("section"), std::string::npos) << id << ": " << value->source;
  }
  for (const PaperValue& value : paper.values)
    EXPECT_FALSE(value.source.empty()) << value.id;
  // The paper's own EDEM differences from its tests (sections 3.4, 5.1, 5.3).
  EXPECT_DOUBLE_EQ(*valueWithId(paper, "angle_of_repose.SN42")->paper_simulation_difference, 0.68);
  EXPECT_DOUBLE_EQ(*valueWithId(paper, "angle_of_repose.JD17")->paper_simulation_difference, 0.9);
  EXPECT_DOUBLE_EQ(*valueWithId(paper, "angle_of_repose.ZD39")->paper_simulation_difference, 0.05);
  EXPECT_DOUBLE_EQ(*valueWithId(paper, "roll_orientation_range.SN42")->paper_simulation_difference,
                   1.64);
  EXPECT_DOUBLE_EQ(*valueWithId(paper, "roll_height.JD17_at_100mm")->paper_simulation_difference,
                   4.23);
}

TEST(PaperValues, ValuesPointAtTheConditionsThePaperStates) {
  const PaperValues paper = loadPaperValues("");
  const PaperValue& roll = *valueWithId(paper, "roll_at_15deg.ZD39");
  ASSERT_EQ(roll.twin.conditions.size(), 1u);
  EXPECT_EQ(roll.twin.measure, Measure::Roll);
  EXPECT_EQ(roll.twin.conditions[0].variety, "ZD39");
  EXPECT_DOUBLE_EQ(roll.twin.conditions[0].inclination_deg, 15.0);
  const PaperValue& share = *valueWithId(paper, "deviating_share.SN42_soil_0.5mps");
  EXPECT_EQ(share.twin.conditions[0].experiment, Experiment::Strip);
  EXPECT_DOUBLE_EQ(share.twin.conditions[0].belt_speed_mps, 0.5);
  EXPECT_EQ(share.unit, "%");
  const PaperValue& range = *valueWithId(paper, "roll_orientation_range.SN42");
  EXPECT_EQ(range.twin.reduction, Reduction::Range);
  ASSERT_EQ(range.twin.conditions.size(), 3u);
  EXPECT_EQ(range.twin.conditions[1].orientation, "lateral");
}

TEST(PaperValues, TrendsCoverTheStripWidthAndThrowingStatements) {
  const PaperValues paper = loadPaperValues("");
  std::map<std::string, const PaperTrend*> trends;
  for (const PaperTrend& trend : paper.trends)
    trends[trend.id] = &trend;
  for (const char* id :
       {"strip_width_grows.SN42", "strip_width_grows.ZD39", "strip_width_grows_overall.JD17",
        "strip_width_dip.JD17", "bare_belt_line", "roll_grows_with_height.SN42",
        "roll_flat_with_height", "roll_grows_with_inclination", "bounce_shrinks_with_inclination"})
    ASSERT_TRUE(trends.contains(id)) << id;
  // The relative throwing speeds 0.57-1.57 m/s are the belt speeds 0.5-1.5 m/s plus 0.07.
  const TrendSeries& width = trends["strip_width_grows.SN42"]->series.front();
  ASSERT_EQ(width.points.size(), 5u);
  for (const SeriesPoint& point : width.points)
    EXPECT_NEAR(point.x, point.quantity.conditions.front().belt_speed_mps + 0.07, 1e-12);
  // One series per variety named in the trend.
  EXPECT_EQ(trends["roll_grows_with_inclination"]->series.size(), 3u);
  EXPECT_EQ(trends["strip_width_dip.JD17"]->judge.kind, JudgeKind::DipAt);
  EXPECT_DOUBLE_EQ(trends["strip_width_dip.JD17"]->judge.parameter, 1.32);
}

TEST(PaperValues, EachConditionIsRequiredOnce) {
  const std::vector<Condition> conditions = requiredConditions(loadPaperValues(""));
  std::map<Experiment, int> per_experiment;
  std::vector<std::string> keys;
  for (const Condition& condition : conditions) {
    keys.push_back(condition.key());
    ++per_experiment[condition.experiment];
  }
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
  // Per variety: 3 heights at 0 deg, 3 more inclinations, 2 more orientations.
  EXPECT_EQ(per_experiment[Experiment::Throwing], 3 * 8);
  EXPECT_EQ(per_experiment[Experiment::Piling], 3);
  // Per variety 5 belt speeds on the soil and the bare belt at 0.5 m/s.
  EXPECT_EQ(per_experiment[Experiment::Strip], 3 * 6);
}

const std::string kHead = "version: 1\nsource: test\n";

TEST(PaperValues, BadFilesAreRefusedAtTheirLineAndColumn) {
  EXPECT_EQ(errorOf(kHead + "valeus: []\n"),
            "paper.yaml:3:1: unknown key 'valeus' in the file (did you mean 'values'?)");
  const std::string value = "values:\n  - id: a\n    what: a\n    paper: 1\n    unit: mm\n"
                            "    source: s\n";
  EXPECT_EQ(
      errorOf(kHead + value + "    twin: {experiment: piling, variety: SN42, measure: roll}\n"),
      "paper.yaml:9:56: 'roll' is not a measure of the piling experiment (piling: angle; "
      "throwing: bounce, roll; strip: relative_width, lateral_sd, deviating_share)");
  EXPECT_EQ(errorOf(kHead + value +
                    "    twin: {experiment: strip, variety: SN42, surface: soil, belt_speed_mps: "
                    "0.5, measure: deviating_share}\n"),
            "paper.yaml:7:11: 'unit: mm' does not match the twin's deviating share in %");
  EXPECT_EQ(
      errorOf(kHead + value + "    twin: {experiment: piling, variety: SN24, measure: angle}\n"),
      "paper.yaml:9:41: unknown variety 'SN24' (one of SN42, JD17, ZD39)");
  const std::string angle = "values:\n  - id: a\n    what: a\n    paper: 1\n    unit: deg\n"
                            "    source: s\n";
  EXPECT_EQ(errorOf(kHead + angle +
                    "    twin: {experiment: piling, variety: SN42, measure: angle}\n"
                    "trends:\n  - id: t\n    statement: s\n    source: s\n    judge: increasing\n"
                    "    x: {name: h, unit: mm, values: [1, 2]}\n"
                    "    twin: {experiment: throwing, variety: SN42, height_mm: [100, 150, 200], "
                    "inclination_deg: 0, orientation: vertical, measure: roll}\n"),
            "paper.yaml:15:8: 'x.values' has 2 entries but the series has 3 points");
}

} // namespace
} // namespace seedtwin::validation
