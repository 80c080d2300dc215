// Claims: a sweep gives the same sweep.csv with 1 and 2 jobs (each run's seed comes from its
// grid point, not from the thread that runs it); a rerun skips finished runs and reads their
// rows back exactly; a run whose manifest is lost, whose row.csv is not the one its manifest
// names (a half-written or mixed folder) or whose configuration changed is computed again;
// sweep.csv leaves out the wall time, which differs from machine to machine; the summary's
// 95 % interval is t(0.975, n-1) SD / sqrt(n).

#include "tests/twin/test_files.h"
#include "twin/sweep/local_sweep.h"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace seedtwin::sweep {
namespace {

using testing::freshFolder;
using testing::readText;

// Two seeds on the bare belt: about 0.05 s a run.
SweepOptions bareBeltSweep(const std::filesystem::path& out, int jobs) {
  SweepOptions options;
  options.overrides = {"belt.surface=bare_belt", "seeds.max_count=2"};
  options.out = out;
  options.jobs = jobs;
  return options;
}

class LocalSweep : public ::testing::Test {
protected:
  void TearDown() override { std::filesystem::remove_all(out_); }

  const std::filesystem::path out_ = freshFolder();
  const Grid grid_{{singleAxis(parseGridAxis("belt.speed_mps=0.5,1.5"))}};
  const std::vector<SweepRun> runs_ = expandGrid(grid_, 2, 7);
};

TEST_F(LocalSweep, SameResultWithOneAndTwoJobsAndWhenResumed) {
  const std::vector<SweepRow> serial_rows = runLocalSweep(bareBeltSweep(out_ / "one", 1), runs_);
  const std::string serial = sweepCsv(grid_.keys(), serial_rows);
  const std::vector<SweepRow> parallel_rows = runLocalSweep(bareBeltSweep(out_ / "two", 2), runs_);
  EXPECT_EQ(sweepCsv(grid_.keys(), parallel_rows), serial);
  EXPECT_EQ(sweepSummaryCsv(grid_.keys(), parallel_rows),
            sweepSummaryCsv(grid_.keys(), serial_rows));
  EXPECT_EQ(serial.find("wall_s"), std::string::npos) << "machine-dependent, in sweep_timing.csv";

  const std::vector<SweepRow> resumed_rows = runLocalSweep(bareBeltSweep(out_ / "one", 1), runs_);
  for (size_t i = 0; i < resumed_rows.size(); ++i) {
    EXPECT_TRUE(resumed_rows[i].resumed) << resumed_rows[i].run.id;
    EXPECT_EQ(resumed_rows[i].fields, serial_rows[i].fields) << "read back to the last bit";
  }
}

TEST_F(LocalSweep, RecomputesALostManifestAMismatchedRowAndAChangedConfiguration) {
  const std::vector<SweepRow> first = runLocalSweep(bareBeltSweep(out_, 1), runs_);

  // As if killed between renaming row.csv and manifest.json.
  std::filesystem::remove(out_ / "runs" / runs_[1].id / "manifest.json");
  // As if row.csv came from another attempt than the manifest beside it.
  const auto tampered = out_ / "runs" / runs_[2].id / "row.csv";
  std::string row = readText(tampered);
  row.pop_back();
  row += "1\n"; // one more digit in the last field
  std::ofstream(tampered) << row;

  const std::vector<SweepRow> repaired = runLocalSweep(bareBeltSweep(out_, 1), runs_);
  EXPECT_TRUE(repaired[0].resumed);
  EXPECT_FALSE(repaired[1].resumed);
  EXPECT_FALSE(repaired[2].resumed);
  EXPECT_TRUE(repaired[3].resumed);
  EXPECT_EQ(sweepCsv(grid_.keys(), repaired), sweepCsv(grid_.keys(), first));

  // Three seeds instead of two: every run's configuration hash changes.
  SweepOptions changed = bareBeltSweep(out_, 1);
  changed.overrides.back() = "seeds.max_count=3";
  for (const SweepRow& rerun : runLocalSweep(changed, runs_)) {
    EXPECT_FALSE(rerun.resumed) << rerun.run.id;
    EXPECT_EQ(rerun.fields.front(), (std::pair<std::string, double>{"seeds", 3.0}));
  }
}

TEST(SweepSummary, IntervalIsStudentTTimesStandardError) {
  // Three replicates with widths 1, 2, 6 mm: mean 3, SD sqrt(7), CI t(0.975, 2) SD / sqrt(3).
  std::vector<SweepRow> rows(3);
  const double widths[] = {1.0, 2.0, 6.0};
  for (int i = 0; i < 3; ++i) {
    rows[i].run.index = i;
    rows[i].run.point = {{"belt.speed_mps", "0.5"}};
    rows[i].run.replicate = i;
    rows[i].variety = "SN42";
    rows[i].fields = {{"relative_width_mm", widths[i]}, {"wall_s", 10.0 * i}};
  }
  const std::string summary = sweepSummaryCsv({"belt.speed_mps"}, rows);
  const double sd = std::sqrt(7.0);
  EXPECT_EQ(summary, fmt::format("belt.speed_mps,variety,replicates,relative_width_mm_mean,"
                                 "relative_width_mm_sd,relative_width_mm_ci95\n"
                                 "0.5,SN42,3,3,{:.6g},{:.6g}\n",
                                 sd, 4.303 * sd / std::sqrt(3.0)));
  EXPECT_NEAR(studentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(studentT975(60), 2.000, 2e-3);
}

} // namespace
} // namespace seedtwin::sweep
