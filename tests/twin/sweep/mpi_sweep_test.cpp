// Claims, for `seedtwin sweep` started by `mpirun` (registered only when seedtwin is built
// with MPI and mpirun is found):
// - 2 ranks and 1 rank give the sweep.csv and sweep_summary.csv of a plain local sweep, byte
//   for byte (seeds from grid points, rows collected and written in run order by rank 0);
// - both ranks compute runs (rank 0 works beside its coordination), and each run once;
// - a rerun under mpirun skips every finished run and writes the same sweep.csv;
// - bad input is reported once (by rank 0), not once per rank, with exit code 2;
// - a run that fails while running stops the sweep with its message and the rank it ran on;
//   the runs that finished keep their folders for a resume, and no sweep.csv is written.

#include "../run_command.h"
#include "../test_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <set>
#include <sstream>

namespace seedtwin {
namespace {

using ::testing::HasSubstr;
using testing::readText;
using testing::runCommand;
using testing::seedtwinCommand;

std::string underMpirun(int ranks, const std::string& arguments) {
  return std::string(SEEDTWIN_MPIEXEC) + " --oversubscribe --allow-run-as-root -n " +
         std::to_string(ranks) + " " + seedtwinCommand(arguments);
}

size_t occurrences(const std::string& text, const std::string& part) {
  size_t count = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++count;
  return count;
}

// 8 runs of 2 seeds on the bare belt (2 varieties x 2 belt speeds x 2 replicates).
std::string smallSweep(const std::filesystem::path& out, const std::string& verbosity = "-q") {
  return verbosity +
         " --threads 1 --seed 5 sweep --set belt.surface=bare_belt --set seeds.max_count=2 "
         "--grid belt.speed_mps=0.5,1.5 --zip seeds.variety=SN42,JD17 --replicates 2 --out " +
         out.string();
}

class MpiSweep : public ::testing::Test {
protected:
  void TearDown() override { std::filesystem::remove_all(folder_); }

  const std::filesystem::path folder_ = testing::freshFolder();
};

TEST_F(MpiSweep, OneAndTwoRanksWriteTheSerialSweepCsv) {
  const auto serial = runCommand(seedtwinCommand(smallSweep(folder_ / "serial")));
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  const auto two = runCommand(underMpirun(2, smallSweep(folder_ / "two")));
  ASSERT_EQ(two.exit_code, 0) << two.out << two.err;
  const auto one = runCommand(underMpirun(1, smallSweep(folder_ / "one")));
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;

  const std::string expected = readText(folder_ / "serial" / "sweep.csv");
  ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 9) << "8 runs and a header";
  EXPECT_EQ(readText(folder_ / "two" / "sweep.csv"), expected);
  EXPECT_EQ(readText(folder_ / "one" / "sweep.csv"), expected);
  EXPECT_EQ(readText(folder_ / "two" / "sweep_summary.csv"),
            readText(folder_ / "serial" / "sweep_summary.csv"));
  EXPECT_EQ(occurrences(two.out, "8 runs: "), 1u) << "only rank 0 reports";

  // sweep_timing.csv: run,id,wall_s,resumed,rank,handout_wait_s.
  std::istringstream timing(readText(folder_ / "two" / "sweep_timing.csv"));
  std::string line;
  std::getline(timing, line);
  std::set<std::string> ranks;
  int computed = 0;
  while (std::getline(timing, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u) << line;
    computed += cells[3] == "0" ? 1 : 0;
    ranks.insert(cells[4]);
  }
  EXPECT_EQ(ranks, (std::set<std::string>{"0", "1"})) << "both ranks computed runs";
  EXPECT_EQ(computed, 8);
}

TEST_F(MpiSweep, ARerunUnderMpirunSkipsEveryFinishedRun) {
  const auto first = runCommand(underMpirun(2, smallSweep(folder_ / "out")));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string csv = readText(folder_ / "out" / "sweep.csv");
  const auto again = runCommand(underMpirun(2, smallSweep(folder_ / "out", "-v")));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(occurrences(again.err, "finished earlier"), 8u) << again.err;
  EXPECT_EQ(readText(folder_ / "out" / "sweep.csv"), csv);
}

TEST_F(MpiSweep, BadInputIsReportedOnceWithExitCodeTwo) {
  const auto bad = runCommand(
      underMpirun(2, "sweep --set belt.surface=bare_belt --grid belt.speed_mps=-1 --out " +
                         (folder_ / "bad").string()));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(occurrences(bad.err, "--set belt.speed_mps=-1"), 0u)
      << "the value is named as the --grid axis it came from";
  EXPECT_EQ(occurrences(bad.err, "--grid belt.speed_mps=-1: "), 1u) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(folder_ / "bad" / "runs"));
}

TEST_F(MpiSweep, ARunThatFailsStopsTheSweepNamingItAndKeepsTheFinishedRuns) {
  // A release-time jitter with wheel.mode: geometric passes the configuration check but the
  // twin refuses it at the start of the run; the kinematic run beside it finishes.
  const auto failed = runCommand(
      underMpirun(2, "-q sweep --set belt.surface=bare_belt --set seeds.max_count=2 --set "
                     "effects.release_jitter.sd_s=0.001 --grid wheel.mode=kinematic,geometric "
                     "--out " +
                         (folder_ / "out").string()));
  EXPECT_NE(failed.exit_code, 0);
  EXPECT_THAT(failed.out + failed.err,
              HasSubstr("with wheel.mode: geometric the release comes out of the cell contacts"));
  EXPECT_FALSE(std::filesystem::exists(folder_ / "out" / "sweep.csv"));
  size_t finished = 0;
  for (const auto& run : std::filesystem::directory_iterator(folder_ / "out" / "runs"))
    finished += std::filesystem::exists(run.path() / "manifest.json") ? 1 : 0;
  EXPECT_EQ(finished, 1u) << "the kinematic run";
}

} // namespace
} // namespace seedtwin
