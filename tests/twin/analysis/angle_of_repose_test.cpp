// Claims: the heap-profile fit returns the slope angle of a heap built to a known angle
// (seed tops filling a wedge of 20 and 35 degrees, with seeds buried under the surface that
// must not bias it), ignores the crest and the toe (10-90 % of the peak height), fits only the
// outflow beyond the box's opening when told where it is (a plateau of seeds held in the box,
// as high as the heap, does not move the fit), and returns 0 with no fitted bins for an empty
// or flat heap or one with nothing beyond the opening.

#include "twin/analysis/angle_of_repose.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

namespace seedtwin::analysis {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Seed tops under and on the surface h(d) = H - d tan(angle) (clipped at 0), as a heap of
// seeds seen from the side: the highest top in every 1 mm column lies on the surface.
std::vector<HeapSurfacePoint> wedge(double angle, double peak_height, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> below(0.0, 1.0);
  std::vector<HeapSurfacePoint> tops;
  const double run_out = peak_height / std::tan(angle);
  for (double d = 0.0005; d < run_out; d += 0.001) {
    const double surface = peak_height - d * std::tan(angle);
    tops.push_back({d, surface});
    for (int buried = 0; buried < 5; ++buried)
      tops.push_back({d, surface * below(random)});
  }
  return tops;
}

TEST(AngleOfRepose, RecoversTheAngleOfAWedge) {
  for (const double angle_deg : {20.0, 35.0}) {
    HeapProfileSettings settings;
    settings.bin_width = 0.001;
    const AngleOfRepose fitted = angleOfRepose(wedge(angle_deg * kDegree, 0.03, 7), settings);
    // Bin centres sit half a bin from the column's surface point: the fit is exact up to the
    // binning of 1 mm against a 30 mm heap.
    EXPECT_NEAR(fitted.angle / kDegree, angle_deg, 0.2);
    EXPECT_NEAR(fitted.peak_height, 0.03, 1e-3);
    EXPECT_GT(fitted.bins_fitted, 20);
  }
}

TEST(AngleOfRepose, CrestAndToeDoNotBendTheFit) {
  // A 25 degree slope with a flat crest shelf at the peak height and a long flat toe of
  // scattered seeds 1 mm high: both lie outside 10-90 % of the peak.
  std::vector<HeapSurfacePoint> tops = wedge(25.0 * kDegree, 0.03, 3);
  for (double d = 0.0; d < 0.01; d += 0.001)
    tops.push_back({d, 0.03});
  const double toe_start = 0.03 / std::tan(25.0 * kDegree);
  for (double d = toe_start; d < toe_start + 0.05; d += 0.001)
    tops.push_back({d, 0.001});
  HeapProfileSettings settings;
  settings.bin_width = 0.001;
  EXPECT_NEAR(angleOfRepose(tops, settings).angle / kDegree, 25.0, 0.5);
}

// A box 40 mm long holds seeds in a jagged plateau (one seed layer up or down: 27-31 mm, as in
// the twin's heaps), and the outflow beyond the opening slopes down at 22 degrees from 26 mm.
// From the whole profile's peak the fit starts at the back wall and takes the plateau's lower
// bins (inside 10-90 % of 31 mm) with the slope; from the outflow's own peak it recovers 22.
TEST(AngleOfRepose, FitsTheOutflowBeyondTheOpening) {
  const double opening = 0.04;
  const double slope = std::tan(22.0 * kDegree);
  std::vector<HeapSurfacePoint> tops;
  for (double d = 0.0005; d < opening; d += 0.001)
    tops.push_back({d, d < 0.003 ? 0.031 : (static_cast<int>(d / 0.004) % 2 ? 0.030 : 0.027)});
  for (double d = opening + 0.0005; d < opening + 0.026 / slope; d += 0.001)
    tops.push_back({d, 0.026 - (d - opening) * slope});
  HeapSurfacePoint beyond_toe{opening + 0.026 / slope + 0.01, 0.0};
  tops.push_back(beyond_toe);
  HeapProfileSettings settings;
  settings.bin_width = 0.001;
  const AngleOfRepose whole = angleOfRepose(tops, settings);
  settings.outflow_start = opening;
  const AngleOfRepose outflow = angleOfRepose(tops, settings);
  EXPECT_NEAR(outflow.angle / kDegree, 22.0, 0.3);
  EXPECT_NEAR(outflow.peak_height, 0.026, 1e-3);
  EXPECT_GT(std::abs(whole.angle / kDegree - 22.0), 3.0)
      << "the whole-profile rule (the shipped one) must differ here, or the case shows nothing";
  EXPECT_GT(outflow.bins_fitted, 40);
}

TEST(AngleOfRepose, NoHeapNoAngle) {
  EXPECT_EQ(angleOfRepose({}).bins_fitted, 0);
  EXPECT_EQ(angleOfRepose({}).angle, 0.0);
  const AngleOfRepose flat = angleOfRepose({{0.001, 0.004}, {0.01, 0.004}, {0.02, 0.004}});
  EXPECT_EQ(flat.angle, 0.0) << "a single layer has no slope between 10 and 90 % of its height";
  HeapProfileSettings beyond;
  beyond.outflow_start = 0.05;
  const AngleOfRepose nothing_out =
      angleOfRepose({{0.001, 0.03}, {0.02, 0.02}, {0.04, 0.01}}, beyond);
  EXPECT_EQ(nothing_out.bins_fitted, 0) << "no seed beyond the opening: nothing flowed out";
  EXPECT_EQ(nothing_out.angle, 0.0);
}

} // namespace
} // namespace seedtwin::analysis
