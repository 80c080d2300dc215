// Claims (issue "strip-width twin", effects: a test per effect checks the direction physics
// predicts), label long (200 DEM throws on 2 threads: about 2 hours):
// - seed_shape on the DEM soil: the equal-volume sphere (`effects.seed_shape.model=sphere`)
//   rolls further than the 13-sphere clump, because the clump's bumps catch on 1 mm grains
//   that a smooth sphere rolls over. On a rigid plane the sign is not a claim (there the shape
//   only changes the rolling lever; tests/twin/strip_twin_soil_effects_test.cpp).
// A single throw on grains is chaotic, so the claim is made over the 16 paired throws of the
// active-region ensemble (twin/throw_ensemble.h, bench/active_region_ensemble): the mean of
// the paired roll differences is positive by more than its one-sided 95 % confidence bound
// (Student t, 15 degrees of freedom: 1.753 standard errors). Measured: +2.64 +- 1.07 mm
// (t = 2.5, 11 of 16 further) by the bench on 19 Dec 2026 on the patch poured before the soil
// bed's pair blocks; +0.58 +- 0.19 mm (t = 3.1, 14 of 16 further; mean clump roll 1.36 mm) by
// this test on 21 Dec on the patch poured since (docs/soil.md: the patch moves the rolls).
// On 23-24 Dec, with type-C soil rolling and the strip bench's step of 0.3, 16 throws FAILED:
// +0.31 +- 0.21 mm (t = 1.46); over throws 0-59, +0.34 +- 0.19 mm (t = 1.76), the same
// direction but an effect too small for 16 throws to show.
// Redesigned on 24 Dec 2026, 01:50, before any of its throws was run (pre-registered):
// throws 60-159, none of them seen, 100 pairs, one-sided 95 % (t > 1.660, 99 degrees of
// freedom). The size comes from throws 0-59 (paired spread 1.47 mm): 100 pairs resolve
// +0.34 mm with about 75 % power, so a failure here is possible and would be reported.
// Measured on those throws by bench/active_region_ensemble (one thread, same throws; rows in
// bench/results/ensemble_2026-12-24.csv): +0.79 +- 0.22 mm (t = 3.6, 63 of 100 further).

#include "paired_differences.h"
#include "twin/doe/distributions.h"
#include "twin/throw_ensemble.h"
#include "twin_fixture.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <vector>

namespace seedtwin {
namespace {

TEST(SeedShapeOnTheDemSoil, TheEqualVolumeSphereRollsFurtherThanTheClumpOverPairedThrows) {
  constexpr int kFirstThrow = 60; // throws 0-59 were seen before the test was sized
  constexpr int kThrows = 100;
  const double one_sided_t95 = doe::tQuantile(0.95, kThrows - 1); // 1.660
  std::vector<double> roll_differences;                           // sphere minus clump, m
  for (int k = kFirstThrow; k < kFirstThrow + kThrows; ++k) {
    // The built-in bench's seed is the 13-sphere clump.
    const SeedOutcome clump = runEnsembleThrow({}, k, testing::testPatches(), 2).seeds.at(0);
    const SeedOutcome sphere =
        runEnsembleThrow({"effects.seed_shape.model=sphere"}, k, testing::testPatches(), 2)
            .seeds.at(0);
    EXPECT_TRUE(clump.settled && sphere.settled) << "throw " << k;
    roll_differences.push_back(sphere.roll - clump.roll);
    std::printf("throw %d: roll clump %.2f mm, sphere %.2f mm\n", k, clump.roll * 1e3,
                sphere.roll * 1e3);
  }
  const testing::PairedDifferences paired = testing::pairedDifferences(roll_differences);
  std::printf("sphere minus clump: %+.2f +- %.2f mm (t = %.2f)\n", paired.mean * 1e3,
              paired.standard_error * 1e3, paired.mean / paired.standard_error);
  EXPECT_GT(paired.mean, one_sided_t95 * paired.standard_error);
}

} // namespace
} // namespace seedtwin
