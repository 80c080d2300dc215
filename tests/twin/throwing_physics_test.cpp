// Claims (paper section 5.2, Figures 11-12, on the twin's throwing rig): seeds dropped onto
// the soil barely bounce, and they roll further on a plane inclined 15 degrees than on a
// flat one (the paper: SN42 rolls 5.09 mm at 0 deg and 43.16 mm at 15 deg), and come to rest.
// Label `long` (14 min). It fails today (2026-12-14): from 100 mm the seed rolled 0.75 mm on
// the flat plane but 508 mm on 15 degrees without coming to rest in 2 s. The cause, measured
// (docs/diagnosis.md, "The 15-degree roll on the DEM bed"): a seed either stays in its impact
// crater or climbs out and rolls on, because on the stiff bed (soil shear modulus 1e7 Pa)
// nothing holds it; a larger active region does not help, a softer soil does in some drops
// (2e6-3e6 Pa: 7 of 16 rest), and so did the JKR pull-off rule on every pair, but not on the
// seed-soil pair alone. The soil's stiffness is to be calibrated.

#include "twin/throwing_experiment.h"
#include "twin_fixture.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace seedtwin {
namespace {

ThrowingRun throwSN42(double inclination_deg) {
  const StripExperiment experiment = loadStripExperiment(
      "configs/throwing_test.yaml",
      {fmt::format("throwing.inclination_deg={}", inclination_deg), "throwing.replicates=1",
       "throwing.height_mm=100", "tray.window_tiles=2", "run.time_limit_s=2"});
  return runThrowingTest(experiment.layout.bound.settings, experiment.species(),
                         testing::testPatches(), {.threads = 2, .seed = 11, .progress = {}});
}

double meanRoll(const ThrowingRun& run) {
  double sum = 0.0;
  for (const ThrowRecord& record : run.throws)
    sum += record.roll;
  return sum / static_cast<double>(run.throws.size());
}

TEST(ThrowingTest, SeedsRollFurtherOnAnInclinedPlane) {
  const ThrowingRun flat = throwSN42(0.0);
  const ThrowingRun inclined = throwSN42(15.0);
  for (const ThrowingRun* run : {&flat, &inclined})
    for (const ThrowRecord& record : run->throws) {
      EXPECT_TRUE(record.settled);
      EXPECT_LT(record.bounce, 3e-3) << "the paper's largest bounce is 1.85 mm";
    }
  std::printf("SN42 from 100 mm: mean roll %.2f mm at 0 deg, %.2f mm at 15 deg (paper 5.09, "
              "43.16); %.0f + %.0f s wall\n",
              meanRoll(flat) * 1e3, meanRoll(inclined) * 1e3, flat.statistics.wall_seconds,
              inclined.statistics.wall_seconds);
  EXPECT_GT(meanRoll(inclined), 2.0 * meanRoll(flat));
}

} // namespace
} // namespace seedtwin
