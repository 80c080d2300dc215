// Claims: the program keeps its documented exit codes (0 success, 2 bad input, 1 internal
// error), prints config errors as file:line:column with a suggestion, and `check` prints a
// resolved configuration that names units.

#include "config/config_test_files.h"
#include "run_command.h"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <map>
#include <sstream>

namespace seedtwin {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::runCommand;
using testing::seedtwinCommand;

TEST(Cli, CheckOfAMisspeltKeyExitsTwoWithPositionAndSuggestion) {
  testing::ConfigFiles files;
  const std::string path =
      files.write("x.yaml", "version: 1\nseeds:\n  variety: SN42\nbelt:\n  belt_sped: 0.5\n");
  const auto result = runCommand(seedtwinCommand("check " + path));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(
      result.err,
      HasSubstr(path + ":5:3: unknown key 'belt_sped' in 'belt' (did you mean 'speed_mps'?)"));
  EXPECT_EQ(result.out, "") << "nothing is printed as a result on bad input";
}

TEST(Cli, CheckPrintsTheResolvedLayoutWithUnits) {
  const auto result = runCommand(
      seedtwinCommand("check " SEEDTWIN_SOURCE_DIR "/configs/strip_width_bench.yaml --explain"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("version: 1\n"));
  EXPECT_THAT(result.out, HasSubstr("  speed_mps: 0.5  # m/s; from "));
  EXPECT_THAT(result.out, HasSubstr("  radius_mm: 33.4  # mm; from "));
  EXPECT_THAT(result.out, HasSubstr("paper_bench.yaml:"));
}

TEST(Cli, RunWithoutALayoutUsesTheBuiltInBenchFromAnyFolder) {
  // One seed on the bare belt: the built-in layout without any soil to settle, so it is quick.
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "seedtwin-cli-run-test";
  std::filesystem::remove_all(out);
  const auto result = runCommand(
      "cd / && " + seedtwinCommand("-q run --set belt.speed_mps=1.5 --set seeds.max_count=1 "
                                   "--set belt.surface=bare_belt --out " +
                                   out.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("1 seeds (1 at rest)"));
  std::ifstream summary(out / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("\"variety\": \"SN42\""));
  EXPECT_THAT(text.str(), HasSubstr("\"relative_throwing_speed_mps\": 1.56995"));
  EXPECT_TRUE(std::filesystem::exists(out / "seeds.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "scatter.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "scatter.svg"));
  std::filesystem::remove_all(out);
}

TEST(Cli, ThrowingTestGridChecksEveryPointBeforeDroppingAnything) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "seedtwin-cli-throw-test";
  std::filesystem::remove_all(out);
  // The shipped throwing layout runs from any folder; the second height is out of range.
  const auto result =
      runCommand("cd / && " + seedtwinCommand("-q run configs/throwing_test.yaml --grid "
                                              "throwing.height_mm=100,-5 --out " +
                                              out.string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("throwing.height_mm"));
  EXPECT_FALSE(std::filesystem::exists(out)) << "no partial throws.csv";
}

TEST(Cli, ThrowingTestGridOverAnotherKeyKeepsItsPointsApartInThrowsCsv) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "seedtwin-cli-throw-grid-key";
  std::filesystem::remove_all(out);
  // On the rigid soil, the seed-soil rolling friction is a rolling resistance: a seed dropped
  // onto 15 degrees rolls further with the smaller one.
  const auto result = runCommand(seedtwinCommand(
      "-q run configs/throwing_test.yaml --set tray.soil_model=rigid --set throwing.replicates=2 "
      "--set throwing.inclination_deg=15 --set run.time_limit_s=2 --grid "
      "tray.rigid.rolling_friction=0.05,0.6 --grid throwing.height_mm=100 --out " +
      out.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::ifstream csv(out / "throws.csv");
  std::string header;
  std::getline(csv, header);
  // The height has its own column; the rolling friction gets one named by its key.
  EXPECT_EQ(header, "variety,height_mm,inclination_deg,orientation,replicate,bounce_mm,roll_mm,"
                    "tray.rigid.rolling_friction");
  std::map<std::string, std::vector<double>> rolls;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u) << line;
    EXPECT_EQ(cells[1], "100");
    rolls[cells[7]].push_back(std::stod(cells[6]));
  }
  ASSERT_EQ(rolls.size(), 2u);
  ASSERT_EQ(rolls["0.05"].size(), 2u);
  ASSERT_EQ(rolls["0.6"].size(), 2u);
  for (int replicate = 0; replicate < 2; ++replicate)
    EXPECT_GT(rolls["0.05"][replicate], rolls["0.6"][replicate]) << "replicate " << replicate;
  std::filesystem::remove_all(out);
}

TEST(Cli, ThrowingTestNamesTheDropsThatDidNotComeToRest) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "seedtwin-cli-throw-unsettled";
  std::filesystem::remove_all(out);
  // On the rigid soil a seed dropped 150 mm lands at 0.18 s and rests about 0.1 s later.
  const std::string layout = "run configs/throwing_test.yaml --set tray.soil_model=rigid --set "
                             "throwing.replicates=3 --out " +
                             out.string();
  const auto cut_short = runCommand(seedtwinCommand(layout + " --set run.time_limit_s=0.2"));
  EXPECT_EQ(cut_short.exit_code, 0) << cut_short.err;
  EXPECT_THAT(cut_short.err, HasSubstr("3 seed(s) did not come to rest within run.time_limit_s "
                                       "= 0.2 s (replicate 0, 1, 2 in throws.csv)"));
  const auto long_enough = runCommand(seedtwinCommand(layout + " --set run.time_limit_s=1"));
  EXPECT_EQ(long_enough.exit_code, 0) << long_enough.err;
  EXPECT_THAT(long_enough.err, Not(HasSubstr("did not come to rest")));
  std::filesystem::remove_all(out);
}

TEST(Cli, ThrowingGridValueOutOfRangeIsNamedAsWrittenAndNothingRuns) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "seedtwin-cli-throw-bad-grid";
  std::filesystem::remove_all(out);
  const auto result = runCommand(seedtwinCommand(
      "run configs/throwing_test.yaml --grid throwing.height_mm=100,-5 --out " + out.string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--grid throwing.height_mm=100,-5: 'throwing.height_mm' is -5 "
                                    "but must be [1, 2000]"));
  EXPECT_THAT(result.err, Not(HasSubstr("--set throwing.height_mm")));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, StripRunWithoutAnySeedOnTheTraySaysWhy) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "seedtwin-cli-no-seed";
  std::filesystem::remove_all(out);
  const auto result = runCommand(seedtwinCommand(
      "-q run --set tray.soil_model=rigid --set run.time_limit_s=0.01 --out " + out.string()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.err, HasSubstr("no seed was released onto the tray"));
  EXPECT_THAT(result.err, HasSubstr("run.time_limit_s = 0.01 s"));
  std::filesystem::remove_all(out);
}

TEST(Cli, StripRunRejectsAGridAndPointsToSweep) {
  const auto result = runCommand(seedtwinCommand("-q run --grid belt.speed_mps=0.5,1"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("seedtwin sweep"));
}

TEST(Cli, CalibrateChecksEveryDesignRunBeforeBuildingAHeap) {
  const std::string factors = " --target 19.79 --factor seed_soil.sliding_friction=0.01:0.7 "
                              "--factor seed_soil.rolling_friction=0.01:0.5";
  // Not a piling layout.
  auto result =
      runCommand(seedtwinCommand("-q calibrate configs/strip_width_bench.yaml" + factors));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("piling_test"));
  // A misspelt factor key is named with a suggestion, before any heap is built.
  result = runCommand(seedtwinCommand(
      "-q calibrate configs/piling_test.yaml --target 19.79 --factor "
      "seed_soil.sliding_friction=0.01:0.7 --factor seed_soil.rolling_frictio=0.01:0.5"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("did you mean 'rolling_friction'?"));
  // A factor range the other way round.
  result = runCommand(seedtwinCommand(
      "-q calibrate configs/piling_test.yaml --target 19.79 --factor "
      "seed_soil.sliding_friction=0.7:0.01 --factor seed_soil.rolling_friction=0.01:0.5"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("LOW < HIGH"));
  // A key the heap does not read (it rests on the rigid soil): a flat response, refused.
  result = runCommand(seedtwinCommand(
      "-q calibrate configs/piling_test.yaml --target 19.79 --factor "
      "seed_soil.sliding_friction=0.01:0.7 --factor seed_soil.rolling_friction=0.01:0.5"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("tray.rigid.rolling_friction"));
  // Any key the heap does not read is refused, not only those with a known replacement: the
  // strip bench's belt speed.
  result = runCommand(
      seedtwinCommand("-q calibrate configs/piling_test.yaml --target 19.79 --factor "
                      "seed_soil.sliding_friction=0.01:0.7 --factor belt.speed_mps=0.5:1.5"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err,
              HasSubstr("--factor belt.speed_mps: the piling test does not read this key: the "
                        "heap's inputs are the same at 0.5 and 1.5"));
}

TEST(Cli, BadArgumentsExitTwo) {
  EXPECT_EQ(runCommand(seedtwinCommand("check")).exit_code, 2);
  EXPECT_EQ(runCommand(seedtwinCommand("frobnicate")).exit_code, 2);
  EXPECT_EQ(runCommand(seedtwinCommand("--threads 0 run")).exit_code, 2);
  EXPECT_EQ(runCommand(seedtwinCommand("check /nonexistent.yaml")).exit_code, 2);
}

TEST(Cli, HelpDocumentsExitCodesAndVersionNamesTheBuild) {
  const auto help = runCommand(seedtwinCommand("--help"));
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("2 bad input"));
  const auto version = runCommand(seedtwinCommand("--version"));
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_THAT(version.out, ::testing::MatchesRegex("seedtwin [0-9]+\\.[0-9]+\\.[0-9]+ \\(git "
                                                   "[0-9a-z-]+, [A-Za-z]+ build\\)\n"));
}

} // namespace
} // namespace seedtwin
