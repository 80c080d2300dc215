// Claims: measured strip, throwing and piling data are read from CSV in the paper's units
// (mm, m/s, degrees) and converted to SI, in whatever column order; the kind is told from the
// header. Bad data (a missing file or column, an unknown column, a cell that is no number, is
// not finite or lies outside its physical range, a ragged row, an unknown orientation, half
// an impact point) stops with every problem of the file, each naming file, line and column.
// Suspicious data is kept and warned about with exactly the rows concerned: a repeated seed
// id, a position off the tray, a value more than 5 scaled MADs from its condition's median.
// The shipped files of configs/measured hold the paper's printed means (19.79 deg, 43.16 mm)
// and parse cleanly, and so do the twin's own throws.csv and piles.csv.

#include "twin/diagnose/measured_data.h"
#include "twin/piling_experiment.h"
#include "twin/throwing_experiment.h"

#include <cmath>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <numbers>

namespace seedtwin::diagnose {
namespace {

using ::testing::HasSubstr;

constexpr double kDegree = std::numbers::pi / 180.0;

const std::string kStrip = "# two seeds\n"
                           "variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm,impact_x_mm,"
                           "impact_y_mm\n"
                           "SN42, 0.5, 1, 0, 32.9, -1.8, 29.7, 1.2\n"
                           "\n"
                           "SN42,1.0,2,7,466.1,0.1,461.5,-0.5\n";

const std::string kThrowing = "variety,height_mm,inclination_deg,orientation,replicate,bounce_mm,"
                              "roll_mm\n"
                              "SN42,100,15,vertical,0,,43.16\n"
                              "ZD39,150,0,lateral,3,1.85,8.5\n";

const std::string kPiling = "variety,replicate,angle_deg\n"
                            "SN42,0,19.79\n";

std::string errorOf(const std::string& text) {
  try {
    parseMeasuredData(text, "m.csv");
  } catch (const MeasuredDataError& error) {
    return error.what();
  }
  return "no error";
}

// kThrowing's first data row (line 2) with one cell replaced.
std::string throwRowWith(const std::string& column, const std::string& cell) {
  const std::vector<std::string> columns = {"variety",     "height_mm", "inclination_deg",
                                            "orientation", "replicate", "bounce_mm",
                                            "roll_mm"};
  std::vector<std::string> cells = {"SN42", "100", "15", "vertical", "0", "1.1", "43.16"};
  std::string header;
  std::string row;
  for (size_t i = 0; i < columns.size(); ++i) {
    header += fmt::format("{}{}", i ? "," : "", columns[i]);
    row += fmt::format("{}{}", i ? "," : "", columns[i] == column ? cell : cells[i]);
  }
  return header + "\n" + row + "\n";
}

TEST(MeasuredData, StripRowsAreReadInMetresWithTheirLines) {
  const MeasuredData data = parseMeasuredData(kStrip, "strip.csv");
  EXPECT_EQ(data.kind, MeasuredKind::Strip);
  EXPECT_EQ(kindName(data.kind), "strip");
  ASSERT_EQ(data.strip.size(), 2u);
  const StripMeasurement& first = data.strip[0];
  EXPECT_EQ(first.variety, "SN42");
  EXPECT_DOUBLE_EQ(first.belt_speed, 0.5);
  EXPECT_EQ(first.replicate, 1);
  EXPECT_EQ(first.seed_id, 0);
  EXPECT_DOUBLE_EQ(first.position.x(), 0.0329);
  EXPECT_DOUBLE_EQ(first.position.y(), -0.0018);
  ASSERT_TRUE(first.impact.has_value());
  EXPECT_DOUBLE_EQ(first.impact->x(), 0.0297);
  EXPECT_EQ(first.line, 3);
  EXPECT_EQ(data.strip[1].line, 5);
  EXPECT_EQ(data.strip[1].seed_id, 7);
  EXPECT_TRUE(data.hasImpacts());
  EXPECT_TRUE(data.warnings.empty());
}

TEST(MeasuredData, ImpactPointsAreOptional) {
  const MeasuredData without = parseMeasuredData(
      "variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm\nSN42,0.5,1,0,10,1\n", "s.csv");
  EXPECT_FALSE(without.strip[0].impact.has_value());
  EXPECT_FALSE(without.hasImpacts());
  // A row may leave both impact cells empty (the camera missed that impact).
  const MeasuredData partly =
      parseMeasuredData("variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm,impact_x_mm,"
                        "impact_y_mm\nSN42,0.5,1,0,10,1,,\nSN42,0.5,1,1,20,1,18,0\n",
                        "s.csv");
  EXPECT_FALSE(partly.strip[0].impact.has_value());
  EXPECT_TRUE(partly.strip[1].impact.has_value());
  EXPECT_FALSE(partly.hasImpacts());
}

TEST(MeasuredData, ThrowingRowsAreReadInMetresAndRadians) {
  const MeasuredData data = parseMeasuredData(kThrowing, "throws.csv");
  EXPECT_EQ(data.kind, MeasuredKind::Throwing);
  ASSERT_EQ(data.throws.size(), 2u);
  const ThrowMeasurement& inclined = data.throws[0];
  EXPECT_DOUBLE_EQ(inclined.height, 0.1);
  EXPECT_DOUBLE_EQ(inclined.inclination, 15.0 * kDegree);
  EXPECT_EQ(inclined.orientation, "vertical");
  EXPECT_DOUBLE_EQ(inclined.roll, 0.04316);
  EXPECT_TRUE(std::isnan(inclined.bounce)) << "an empty cell is a value not measured";
  EXPECT_EQ(data.throws[1].replicate, 3);
  EXPECT_DOUBLE_EQ(data.throws[1].bounce, 0.00185);
  EXPECT_EQ(data.throws[1].line, 3);
}

TEST(MeasuredData, PilingRowsAreReadInRadians) {
  const MeasuredData data = parseMeasuredData(kPiling, "piles.csv");
  EXPECT_EQ(data.kind, MeasuredKind::Piling);
  ASSERT_EQ(data.piles.size(), 1u);
  EXPECT_DOUBLE_EQ(data.piles[0].angle, 19.79 * kDegree);
  EXPECT_EQ(data.piles[0].line, 2);
}

TEST(MeasuredData, ColumnsMayComeInAnyOrder) {
  const MeasuredData shuffled = parseMeasuredData(
      "impact_y_mm,y_mm,seed_id,variety,x_mm,impact_x_mm,replicate,belt_speed_mps\n"
      "1.2,-1.8,0,SN42,32.9,29.7,1,0.5\n",
      "s.csv");
  const StripMeasurement& seed = shuffled.strip[0];
  const MeasuredData in_order = parseMeasuredData(kStrip, "strip.csv");
  const StripMeasurement& reference = in_order.strip[0];
  EXPECT_EQ(seed.variety, reference.variety);
  EXPECT_EQ(seed.belt_speed, reference.belt_speed);
  EXPECT_EQ(seed.replicate, reference.replicate);
  EXPECT_EQ(seed.position, reference.position);
  EXPECT_EQ(*seed.impact, *reference.impact);
  const MeasuredData throws = parseMeasuredData(
      "roll_mm,orientation,bounce_mm,replicate,inclination_deg,variety,height_mm\n"
      "8.5,lateral,1.85,3,0,ZD39,150\n",
      "t.csv");
  EXPECT_DOUBLE_EQ(throws.throws[0].roll, 0.0085);
  EXPECT_DOUBLE_EQ(throws.throws[0].height, 0.15);
  EXPECT_EQ(
      parseMeasuredData("angle_deg,variety,replicate\n20.5,JD17,2\n", "p.csv").piles[0].replicate,
      2);
}

TEST(MeasuredData, SpreadsheetByteOrderMarkIsNotPartOfTheFirstColumn) {
  const MeasuredData data = parseMeasuredData("\xEF\xBB\xBF" + kPiling, "piles.csv");
  EXPECT_EQ(data.piles[0].variety, "SN42");
}

TEST(MeasuredData, MissingFileIsNamed) {
  try {
    readMeasuredData("/nonexistent/seedtwin/measured.csv");
    FAIL() << "no error";
  } catch (const MeasuredDataError& error) {
    EXPECT_STREQ(error.what(),
                 "/nonexistent/seedtwin/measured.csv: no such file; check the path of the "
                 "measured data");
  }
}

TEST(MeasuredData, EmptyFileAndHeaderOnlyHaveNoRows) {
  EXPECT_EQ(errorOf("# only a comment\n"),
            "m.csv: no rows: the file is empty; it needs a header line and one row per "
            "measurement");
  EXPECT_EQ(errorOf("# comment\nvariety,replicate,angle_deg\n"),
            "m.csv:2: no rows: the file has only a header; it needs a header line and one row "
            "per measurement");
}

TEST(MeasuredData, HeaderOfNoKindSaysWhatEachKindNeeds) {
  EXPECT_EQ(errorOf("variety,replicate,colour\nSN42,1,red\n"),
            "m.csv:1: the header (variety, replicate, colour) matches no kind of measured data; "
            "a strip file needs variety, belt_speed_mps, replicate, seed_id, x_mm, y_mm "
            "(optional: impact_x_mm, impact_y_mm); a throwing file needs variety, height_mm, "
            "inclination_deg, orientation, replicate, bounce_mm, roll_mm; a piling file needs "
            "variety, replicate, angle_deg");
}

TEST(MeasuredData, MissingAndUnknownColumnsAreNamed) {
  EXPECT_EQ(errorOf("variety,belt_speed_mps,replicate,seed_id,x_mm\nSN42,0.5,1,0,10\n"),
            "m.csv:1:y_mm: missing column; a strip file needs: variety, belt_speed_mps, "
            "replicate, seed_id, x_mm, y_mm");
  EXPECT_EQ(errorOf("variety,replicate,angle_deg,operator\nSN42,0,20,ann\n"),
            "m.csv:1:operator: unknown column for a piling file; the allowed columns are: "
            "variety, replicate, angle_deg");
  EXPECT_THAT(errorOf("variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm,impact_x\n"
                      "SN42,0.5,1,0,10,1,9\n"),
              HasSubstr("m.csv:1:impact_x: unknown column for a strip file (did you mean "
                        "'impact_x_mm'?); the allowed columns are: variety, belt_speed_mps, "
                        "replicate, seed_id, x_mm, y_mm, impact_x_mm, impact_y_mm"));
}

TEST(MeasuredData, HalfAnImpactPointIsAnError) {
  EXPECT_EQ(errorOf("variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm,impact_y_mm\n"
                    "SN42,0.5,1,0,10,1,9\n"),
            "m.csv:1:impact_y_mm: impact_y_mm without impact_x_mm; give both impact columns or "
            "neither");
  EXPECT_EQ(errorOf("variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm,impact_x_mm,impact_y_mm\n"
                    "SN42,0.5,1,0,10,1,9,\n"),
            "m.csv:2:impact_y_mm: empty while the other impact coordinate is given; give both "
            "coordinates of the impact point or leave both empty");
}

// One bad cell in an otherwise good throwing row (line 2), and the message it must give.
struct BadCell {
  std::string column;
  std::string cell;
  std::string message;
};

TEST(MeasuredData, BadCellsNameLineColumnWhatIsWrongAndWhatToDo) {
  const std::vector<BadCell> cases = {
      {"roll_mm", "43,2",
       "m.csv:2: 8 cells where the header (line 1) has 7 columns; give every row one cell per "
       "column"},
      {"roll_mm", "43.2mm",
       "m.csv:2:roll_mm: '43.2mm' is not a number; write a decimal number such as 2.5 (in mm, "
       "without the unit)"},
      {"height_mm", "nan",
       "m.csv:2:height_mm: 'nan' is not a finite number; give the measured value"},
      {"bounce_mm", "inf",
       "m.csv:2:bounce_mm: 'inf' is not a finite number; give the measured value, or leave the "
       "cell empty"},
      {"variety", "", "m.csv:2:variety: empty cell; give the variety's name, e.g. SN42"},
      {"height_mm", "-100",
       "m.csv:2:height_mm: -100 mm is out of range (allowed: >= 0 mm); the drop height is "
       "measured up from the soil surface"},
      {"inclination_deg", "90",
       "m.csv:2:inclination_deg: 90 deg is out of range (allowed: [0, 90) deg); the soil "
       "plane's inclination is measured from the horizontal"},
      {"inclination_deg", "-5",
       "m.csv:2:inclination_deg: -5 deg is out of range (allowed: [0, 90) deg); the soil "
       "plane's inclination is measured from the horizontal"},
      {"bounce_mm", "-0.2",
       "m.csv:2:bounce_mm: -0.2 mm is out of range (allowed: >= 0 mm); bounce is the highest "
       "rise after the first bounce; leave the cell empty if not measured"},
      {"roll_mm", "-1",
       "m.csv:2:roll_mm: -1 mm is out of range (allowed: >= 0 mm); roll is the largest distance "
       "from the point of impact; leave the cell empty if not measured"},
      {"replicate", "1.5",
       "m.csv:2:replicate: '1.5' is not a whole number >= 0; number them 0, 1, 2, ..."},
      {"orientation", "vertikal",
       "m.csv:2:orientation: 'vertikal' is not allowed (did you mean 'vertical'?); use one of "
       "horizontal, lateral, vertical, random (the axis of the seed that meets the soil, paper "
       "Figure 13)"},
  };
  for (const BadCell& bad : cases)
    EXPECT_EQ(errorOf(throwRowWith(bad.column, bad.cell)), bad.message)
        << bad.column << " = '" << bad.cell << "'";
}

TEST(MeasuredData, BadStripAndPilingCellsAreNamedToo) {
  EXPECT_EQ(errorOf("variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm\nSN42,-0.5,1,0,10,1\n"),
            "m.csv:2:belt_speed_mps: -0.5 m/s is out of range (allowed: >= 0 m/s); give the "
            "belt's speed along travel as a magnitude");
  EXPECT_EQ(errorOf("variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm\nSN42,0.5,1,-1,10,1\n"),
            "m.csv:2:seed_id: '-1' is not a whole number >= 0; number them 0, 1, 2, ...");
  for (const char* angle : {"0", "90"})
    EXPECT_EQ(errorOf(fmt::format("variety,replicate,angle_deg\nSN42,0,{}\n", angle)),
              fmt::format("m.csv:2:angle_deg: {} deg is out of range (allowed: (0, 90) deg); "
                          "the angle of repose is measured from the horizontal",
                          angle));
}

TEST(MeasuredData, EveryErrorOfTheFileIsReportedTogether) {
  const std::string text = "variety,replicate,angle_deg\n"
                           "SN42,0,19.8\n"
                           "SN42,x,19.8\n"
                           "SN42,1,95\n"
                           "SN42,2\n"
                           ",3,20\n";
  try {
    parseMeasuredData(text, "m.csv");
    FAIL() << "no error";
  } catch (const MeasuredDataError& error) {
    std::vector<std::string> where;
    for (const MeasuredDataIssue& issue : error.issues())
      where.push_back(fmt::format("{}:{}", issue.line, issue.column));
    EXPECT_EQ(where, (std::vector<std::string>{"3:replicate", "4:angle_deg", "5:", "6:variety"}));
    EXPECT_THAT(error.what(), HasSubstr("m.csv:3:replicate: 'x' is not a whole number"));
    EXPECT_THAT(error.what(), HasSubstr("\nm.csv:6:variety: empty cell"));
  }
}

// A strip data set whose lateral offsets are spread 1-2 mm about the row line, 6 seeds per
// replicate, two replicates at one speed.
std::string cleanStrip() {
  std::string text = "variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm\n";
  const double offsets[] = {-1.2, 0.4, 1.5, -0.3, 0.9, -1.8};
  for (int replicate = 1; replicate <= 2; ++replicate)
    for (int seed = 0; seed < 6; ++seed)
      text += fmt::format("SN42,0.5,{},{},{},{}\n", replicate, seed, 40 + 60 * seed,
                          offsets[seed] * replicate);
  return text;
}

TEST(MeasuredData, CleanDataGivesNoWarnings) {
  const MeasuredData data =
      parseMeasuredData(cleanStrip(), "s.csv", {.tray_length = 0.5, .tray_width = 0.5});
  EXPECT_EQ(data.strip.size(), 12u);
  EXPECT_TRUE(data.warnings.empty()) << data.warnings.front().message;
}

TEST(MeasuredData, RepeatedSeedIdIsWarnedAboutWithBothLines) {
  // Lines 2-13 hold the clean set; seed 4 of replicate 2 (line 12) appears again on line 14,
  // and seed 4 of replicate 1 at another speed (line 15) is another seed.
  const std::string text = cleanStrip() + "SN42,0.5,2,4,300,0.2\n" + "SN42,1.0,1,4,300,0.2\n";
  const MeasuredData data = parseMeasuredData(text, "s.csv");
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_EQ(data.warnings[0].lines, (std::vector<int>{12, 14}));
  EXPECT_EQ(data.warnings[0].message,
            "seed 4 of SN42 at 0.5 m/s, replicate 2 appears on 2 rows (lines 12, 14); give each "
            "seed of a replicate its own id");
  EXPECT_EQ(data.strip.size(), 14u) << "nothing is dropped";
}

TEST(MeasuredData, PositionsOffTheTrayAreWarnedAboutWhenTheTrayIsKnown) {
  const std::string text = "variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm,impact_x_mm,"
                           "impact_y_mm\n"
                           "SN42,0.5,1,0,40,1,38,0\n"
                           "SN42,0.5,1,1,512,1,498,0\n"
                           "SN42,0.5,1,2,100,-260,99,-249\n"
                           "SN42,0.5,1,3,-3,0,-5,0\n";
  EXPECT_TRUE(parseMeasuredData(text, "s.csv").warnings.empty()) << "no limits, no check";
  const MeasuredData data =
      parseMeasuredData(text, "s.csv", {.tray_length = 0.5, .tray_width = 0.5});
  ASSERT_EQ(data.warnings.size(), 2u);
  EXPECT_EQ(data.warnings[0].lines, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(data.warnings[0].message,
            "3 final positions lie outside the tray (x from 0 to 500 mm, |y| up to 250 mm): "
            "(512.0, 1.0) mm on line 3, (100.0, -260.0) mm on line 4, (-3.0, 0.0) mm on line 5; "
            "check that x is measured along travel from the tray's leading edge and y across "
            "from the seed's row line, both in mm");
  EXPECT_EQ(data.warnings[1].lines, (std::vector<int>{5}));
  EXPECT_THAT(data.warnings[1].message, HasSubstr("1 impact points lie outside the tray"));
  EXPECT_EQ(data.strip.size(), 4u);
}

TEST(MeasuredData, PlantedLateralOutlierIsFoundInItsConditionOnly) {
  // Line 14: 25 mm off the row line where the others spread 1-2 mm (more than 5 scaled MADs);
  // line 15, the same 25 mm at 1.0 m/s, is alone in its condition and not judged.
  const std::string text = cleanStrip() + "SN42,0.5,3,0,40,25\n" + "SN42,1.0,1,0,40,25\n";
  const MeasuredData data = parseMeasuredData(text, "s.csv");
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_EQ(data.warnings[0].lines, (std::vector<int>{14}));
  EXPECT_THAT(data.warnings[0].message,
              HasSubstr("y_mm of SN42 at 0.5 m/s: 25.00 mm on line 14 ("));
  // At 20 scaled MADs the same value is within the bound.
  EXPECT_TRUE(parseMeasuredData(text, "s.csv", {.outlier_mads = 20.0}).warnings.empty());
}

TEST(MeasuredData, PlantedRollAndAngleOutliersAreFound) {
  std::string throws = "variety,height_mm,inclination_deg,orientation,replicate,bounce_mm,"
                       "roll_mm\n";
  const double rolls[] = {5.1, 4.6, 5.8, 4.9, 5.3, 60.0};
  for (int replicate = 0; replicate < 6; ++replicate)
    throws += fmt::format("SN42,100,0,vertical,{},1.1,{}\n", replicate, rolls[replicate]);
  const MeasuredData thrown = parseMeasuredData(throws, "t.csv");
  ASSERT_EQ(thrown.warnings.size(), 1u) << "bounce is 1.1 mm throughout (MAD 0), not judged";
  EXPECT_EQ(thrown.warnings[0].lines, (std::vector<int>{7}));
  EXPECT_THAT(thrown.warnings[0].message,
              HasSubstr("roll_mm of SN42 from 100 mm on 0 deg, vertical: 60.00 mm on line 7"));

  const std::string piles = "variety,replicate,angle_deg\n"
                            "JD17,0,20.3\nJD17,1,20.1\nJD17,2,35.0\nJD17,3,20.6\nJD17,4,19.9\n"
                            "ZD39,0,21.0\n";
  const MeasuredData heaps = parseMeasuredData(piles, "p.csv");
  ASSERT_EQ(heaps.warnings.size(), 1u);
  EXPECT_EQ(heaps.warnings[0].lines, (std::vector<int>{4}));
  EXPECT_THAT(heaps.warnings[0].message, HasSubstr("angle_deg of JD17: 35.00 deg on line 4"));
}

std::string shippedFile(const std::string& name) {
  return std::string(SEEDTWIN_SOURCE_DIR) + "/configs/measured/" + name;
}

TEST(MeasuredData, ShippedStripExampleParsesCleanly) {
  const MeasuredData data =
      readMeasuredData(shippedFile("strip_example.csv"), {.tray_length = 0.5, .tray_width = 0.5});
  EXPECT_EQ(data.kind, MeasuredKind::Strip);
  EXPECT_EQ(data.strip.size(), 36u) << "2 x 10 seeds at 0.5 m/s, 2 x 8 at 1.0 m/s";
  EXPECT_TRUE(data.hasImpacts());
  EXPECT_TRUE(data.warnings.empty()) << data.warnings.front().message;
  for (const StripMeasurement& seed : data.strip)
    EXPECT_LT(std::abs(seed.position.y()), 0.02)
        << "lateral offsets from the row line, line " << seed.line;
}

TEST(MeasuredData, ShippedPaperFilesHoldThePrintedMeans) {
  const MeasuredData throws = readMeasuredData(shippedFile("throwing_paper.csv"));
  EXPECT_EQ(throws.kind, MeasuredKind::Throwing);
  ASSERT_EQ(throws.throws.size(), 7u);
  const auto inclined_sn42 =
      std::find_if(throws.throws.begin(), throws.throws.end(), [](const ThrowMeasurement& row) {
        return row.variety == "SN42" && row.inclination > 0.0;
      });
  ASSERT_NE(inclined_sn42, throws.throws.end());
  EXPECT_NEAR(inclined_sn42->inclination, 15.0 * kDegree, 1e-15);
  EXPECT_DOUBLE_EQ(inclined_sn42->roll, 0.04316) << "paper 5.2: 43.16 mm at 15 deg";
  EXPECT_TRUE(throws.warnings.empty());

  const MeasuredData piles = readMeasuredData(shippedFile("piling_paper.csv"));
  ASSERT_EQ(piles.piles.size(), 3u);
  EXPECT_EQ(piles.piles[0].variety, "SN42");
  EXPECT_DOUBLE_EQ(piles.piles[0].angle, 19.79 * kDegree) << "paper 2.3: 19.79 deg";
  EXPECT_EQ(piles.piles[0].replicate, 0) << "replicate 0: the paper's mean";
}

TEST(MeasuredData, TheTwinsOwnThrowsAndPilesReadBack) {
  ThrowingRun run;
  run.throws.push_back({.replicate = 2,
                        .height = 0.15,
                        .inclination = 15.0 * kDegree,
                        .orientation = seeds::ImpactOrientation::Lateral,
                        .bounce = 0.0011,
                        .roll = 0.0431});
  const MeasuredData throws =
      parseMeasuredData(throwsCsvHeader() + throwsCsvRows("SN42", run), "throws.csv");
  ASSERT_EQ(throws.throws.size(), 1u);
  EXPECT_EQ(throws.throws[0].orientation, "lateral");
  EXPECT_NEAR(throws.throws[0].inclination, 15.0 * kDegree, 1e-12);
  EXPECT_NEAR(throws.throws[0].roll, 0.0431, 1e-9);

  PilingRun heaps;
  heaps.piles.push_back({.replicate = 1, .angle = 21.5 * kDegree});
  const MeasuredData piles =
      parseMeasuredData(pilesCsvHeader() + pilesCsvRows("ZD39", heaps), "piles.csv");
  ASSERT_EQ(piles.piles.size(), 1u);
  EXPECT_NEAR(piles.piles[0].angle, 21.5 * kDegree, 1e-6);
}

} // namespace
} // namespace seedtwin::diagnose
