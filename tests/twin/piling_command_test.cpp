// Claims: `seedtwin run configs/piling_test.yaml` writes, with piles.csv, the surface profile
// each angle was fitted to (heap_profiles.csv, and its chart as PNG and SVG): bins of one
// width from the box's back wall, heights above the soil no taller than the box, and the
// profile read back and fitted by the rule twin/analysis/angle_of_repose.h states (from the
// peak outwards, the bins between 10 % and 90 % of the peak height, least squares) gives the
// angle piles.csv reports. A 40-seed heap in a 30 mm box (about 35 CPU s): label slow.

#include "run_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace seedtwin {
namespace {

using testing::runCommand;
using testing::seedtwinCommand;

struct ProfileBin {
  double distance_mm = 0.0;
  double height_mm = 0.0;
};

std::vector<std::vector<std::string>> csvRows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    std::string cell;
    while (std::getline(cells_in, cell, ','))
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The documented fit, written out again from its description.
double fittedAngleDeg(const std::vector<ProfileBin>& profile) {
  size_t peak = 0;
  for (size_t bin = 0; bin < profile.size(); ++bin)
    if (profile[bin].height_mm > profile[peak].height_mm)
      peak = bin;
  const double peak_height = profile[peak].height_mm;
  double count = 0, sum_d = 0, sum_h = 0, sum_dd = 0, sum_dh = 0;
  for (size_t bin = peak; bin < profile.size(); ++bin) {
    const ProfileBin& point = profile[bin];
    if (point.height_mm < 0.1 * peak_height || point.height_mm > 0.9 * peak_height)
      continue;
    count += 1;
    sum_d += point.distance_mm;
    sum_h += point.height_mm;
    sum_dd += point.distance_mm * point.distance_mm;
    sum_dh += point.distance_mm * point.height_mm;
  }
  if (count < 2)
    return 0.0;
  const double slope = (count * sum_dh - sum_d * sum_h) / (count * sum_dd - sum_d * sum_d);
  return std::atan(-slope) * 180.0 / std::numbers::pi;
}

TEST(PilingCommand, HeapProfilesHoldTheProfileTheAngleWasFittedTo) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ("seedtwin-piling-test-" + std::to_string(getpid())) / "heap";
  std::filesystem::remove_all(out);
  const double box_height_mm = 150.0;
  const auto result = runCommand(seedtwinCommand(
      "-q --threads 2 run " SEEDTWIN_SOURCE_DIR "/configs/piling_test.yaml --set "
      "piling.seed_count=40 --set piling.length_mm=30 --set piling.width_mm=30 --set "
      "piling.replicates=1 --set piling.height_mm=150 --out " +
      out.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"heap_profiles.png", "heap_profiles.svg"})
    EXPECT_GT(std::filesystem::file_size(out / file), 1000u) << file;

  const auto piles = csvRows(out / "piles.csv");
  ASSERT_EQ(piles.size(), 2u);
  ASSERT_EQ(piles[1].size(), 3u);
  const double reported_angle_deg = std::stod(piles[1][2]);

  const auto rows = csvRows(out / "heap_profiles.csv");
  ASSERT_GE(rows.size(), 4u) << "a heap of 40 seeds spans several 7 mm bins";
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"variety", "replicate", "distance_mm", "height_mm"}));
  std::vector<ProfileBin> profile;
  for (size_t row = 1; row < rows.size(); ++row) {
    ASSERT_EQ(rows[row].size(), 4u) << "row " << row;
    EXPECT_EQ(rows[row][0], "SN42");
    EXPECT_EQ(rows[row][1], "0");
    profile.push_back({std::stod(rows[row][2]), std::stod(rows[row][3])});
  }
  // Bin centres at (k + 1/2) w from the back wall.
  const double bin_width_mm = 2.0 * profile[0].distance_mm;
  for (size_t bin = 0; bin < profile.size(); ++bin) {
    EXPECT_NEAR(profile[bin].distance_mm, (static_cast<double>(bin) + 0.5) * bin_width_mm, 2e-3)
        << "bin " << bin;
    EXPECT_GE(profile[bin].height_mm, 0.0) << "bin " << bin;
    EXPECT_LE(profile[bin].height_mm, box_height_mm) << "bin " << bin;
  }
  // The CSV rounds to 1 um; the angle to 1e-3 deg.
  EXPECT_GT(reported_angle_deg, 0.0) << "40 seeds in a 30 mm box make a heap";
  EXPECT_NEAR(fittedAngleDeg(profile), reported_angle_deg, 0.02);
  std::filesystem::remove_all(out.parent_path());
}

} // namespace
} // namespace seedtwin
