// Claims (issue "strip-width twin", acceptance; paper section 5.4, Figures 17-18), label long
// (per variety 6 DEM runs of 4 seeds and 6 bare-belt runs: at the 3-diameter active region on
// 2 cores, SN42 68.6 min, JD17 46.5 min, ZD39 41.8 min, 235-986 s per DEM run; ZD39 took
// 27.7 min at 2 diameters), for each variety, median of 3 replicates of 4 seeds on one row of
// the built-in bench on the DEM soil tray:
// - the strip is wider (relative width) and more scattered (lateral SD) on the soil tray than
//   on the bare belt, where seeds lie almost on a line;
// - on the soil tray it is wider and more scattered at 1.57 m/s relative throwing speed
//   (belt 1.5 m/s) than at 0.57 m/s (belt 0.5 m/s).
// The test prints every replicate, so a failure shows by how much.

#include "twin/strip_report.h"
#include "twin_fixture.h"

#include <algorithm>
#include <array>
#include <gtest/gtest.h>
#include <string>

namespace seedtwin {
namespace {

struct StripMedians {
  double relative_width = 0.0;     // m
  double standard_deviation = 0.0; // m
};

// Every run lands the same number of seeds. The relative width is the range of the lateral
// positions, and the range of n draws grows with n (expected 1.13 sigma for n = 2, 2.06 sigma
// for n = 4, normal draws): on the paper's 500 mm tray a run at 1.5 m/s holds only 2 seeds
// (8 seeds/s for 1/3 s) against 4 at 0.5 m/s (capped from 8), which handicapped the fast width
// by 1.8x and failed ZD39 on type-C soil (docs/soil.md). A 1000 mm tray at 1.5 m/s
// holds 4 as well; the cost of a run grows with seeds, not with tray area.
constexpr int kSeedsPerRun = 4;

std::string trayLengthMillimetres(const std::string& belt_speed) {
  return belt_speed == "1.5" ? "1000" : "500";
}

double median(std::array<double, 3> values) {
  std::sort(values.begin(), values.end());
  return values[1];
}

StripMedians medianStrip(const std::string& variety, const std::string& belt_speed,
                         const std::string& surface) {
  std::array<double, 3> widths{};
  std::array<double, 3> deviations{};
  for (int replicate = 0; replicate < 3; ++replicate) {
    const StripExperiment experiment = testing::benchExperiment(
        {"seeds.variety=" + variety, "belt.speed_mps=" + belt_speed, "belt.surface=" + surface,
         "seeds.max_count=" + std::to_string(kSeedsPerRun), "wheel.rows_y_mm=[0]",
         "tray.length_mm=" + trayLengthMillimetres(belt_speed)});
    const Layout& layout = experiment.layout.bound.settings;
    const StripRunResult result = runStripTwin(
        layout, experiment.species(), testing::testPatches(),
        {.threads = 2, .seed = 100 + static_cast<std::uint64_t>(replicate), .progress = {}});
    const StripSummary strip = summariseStrip(layout, result);
    EXPECT_EQ(strip.seeds, kSeedsPerRun) << variety << " " << belt_speed << " " << surface;
    EXPECT_EQ(strip.settled, strip.seeds) << variety << " " << belt_speed << " " << surface;
    widths[replicate] = strip.lateral.relative_width;
    deviations[replicate] = strip.lateral.standard_deviation;
    std::printf("%s belt %s m/s %s replicate %d: %d seeds, relative width %.2f mm, lateral SD "
                "%.2f mm, %.0f s wall\n",
                variety.c_str(), belt_speed.c_str(), surface.c_str(), replicate, strip.seeds,
                widths[replicate] * 1e3, deviations[replicate] * 1e3,
                result.statistics.wall_seconds);
  }
  return {median(widths), median(deviations)};
}

class StripWidthTrend : public ::testing::TestWithParam<std::string> {};

TEST_P(StripWidthTrend, SoilWidensTheStripAndMoreSoAtTheFastestSpeed) {
  const std::string variety = GetParam();
  const StripMedians bare_slow = medianStrip(variety, "0.5", "bare_belt");
  const StripMedians bare_fast = medianStrip(variety, "1.5", "bare_belt");
  const StripMedians soil_slow = medianStrip(variety, "0.5", "tray_on_belt");
  const StripMedians soil_fast = medianStrip(variety, "1.5", "tray_on_belt");
  std::printf("%s medians (width, SD) mm: bare 0.57 (%.2f, %.2f), bare 1.57 (%.2f, %.2f), soil "
              "0.57 (%.2f, %.2f), soil 1.57 (%.2f, %.2f)\n",
              variety.c_str(), bare_slow.relative_width * 1e3, bare_slow.standard_deviation * 1e3,
              bare_fast.relative_width * 1e3, bare_fast.standard_deviation * 1e3,
              soil_slow.relative_width * 1e3, soil_slow.standard_deviation * 1e3,
              soil_fast.relative_width * 1e3, soil_fast.standard_deviation * 1e3);
  EXPECT_GT(soil_slow.relative_width, bare_slow.relative_width);
  EXPECT_GT(soil_slow.standard_deviation, bare_slow.standard_deviation);
  EXPECT_GT(soil_fast.relative_width, bare_fast.relative_width);
  EXPECT_GT(soil_fast.standard_deviation, bare_fast.standard_deviation);
  EXPECT_GT(soil_fast.relative_width, soil_slow.relative_width) << "the paper's trend";
  EXPECT_GT(soil_fast.standard_deviation, soil_slow.standard_deviation);
}

INSTANTIATE_TEST_SUITE_P(PaperVarieties, StripWidthTrend, ::testing::Values("SN42", "JD17", "ZD39"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

} // namespace
} // namespace seedtwin
