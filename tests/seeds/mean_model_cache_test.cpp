// Claims about the mean-model cache (seeds/mean_model_cache.h): it returns exactly the model
// meanSeedModel() builds, for every shape; a variety that differs in its axes or its density
// gets its own model (the mass follows the density); and threads asking at once all get the
// same model.

#include "seeds/mean_model_cache.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace seedtwin::seeds {
namespace {

// SN42 as configs/seeds/SN42.yaml gives it (the paper's Table 2 means, 1200 kg/m^3).
Variety sn42() {
  Variety variety;
  variety.name = "SN42";
  variety.length = 7.40e-3;
  variety.width = 7.05e-3;
  variety.thickness = 6.62e-3;
  variety.density = 1200.0;
  return variety;
}

void expectSameModel(const SeedModel& expected, const SeedModel& actual) {
  EXPECT_EQ(expected.shape, actual.shape);
  EXPECT_EQ(expected.spheres.centres, actual.spheres.centres);
  EXPECT_EQ(expected.spheres.radii, actual.spheres.radii);
  EXPECT_EQ(expected.mass.volume, actual.mass.volume);
  EXPECT_EQ(expected.mass.mass, actual.mass.mass);
  EXPECT_EQ(expected.mass.centre_of_mass, actual.mass.centre_of_mass);
  EXPECT_EQ(expected.mass.inertia, actual.mass.inertia);
  EXPECT_EQ(expected.mass.principal_moments, actual.mass.principal_moments);
  EXPECT_EQ(expected.mass.principal_axes, actual.mass.principal_axes);
}

TEST(MeanModelCache, ReturnsTheBuiltModelBitForBitForEveryShape) {
  for (SeedShapeModel shape :
       {SeedShapeModel::Clump13, SeedShapeModel::Sphere, SeedShapeModel::Smooth}) {
    const SeedModel built = meanSeedModel(sn42(), shape);
    expectSameModel(built, cachedMeanSeedModel(sn42(), shape)); // first call: builds
    expectSameModel(built, cachedMeanSeedModel(sn42(), shape)); // second call: cached
  }
}

TEST(MeanModelCache, ADifferentDensityOrSizeGetsItsOwnModel) {
  const SeedModel base = cachedMeanSeedModel(sn42(), SeedShapeModel::Clump13);
  Variety denser = sn42();
  denser.density = 1.5 * sn42().density;
  const SeedModel heavy = cachedMeanSeedModel(denser, SeedShapeModel::Clump13);
  EXPECT_EQ(heavy.mass.volume, base.mass.volume);
  EXPECT_NEAR(heavy.mass.mass / base.mass.mass, 1.5, 1e-12);
  Variety longer = sn42();
  longer.length = 8.70e-3;
  const SeedModel long_model = cachedMeanSeedModel(longer, SeedShapeModel::Clump13);
  EXPECT_DOUBLE_EQ(long_model.axes.length, 8.70e-3);
  EXPECT_GT(long_model.mass.volume, base.mass.volume);
  expectSameModel(meanSeedModel(longer, SeedShapeModel::Clump13), long_model);
}

TEST(MeanModelCache, ThreadsAskingAtOnceGetTheSameModel) {
  Variety variety = sn42();
  variety.width = 6.95e-3; // a key no other test has built
  const SeedModel built = meanSeedModel(variety, SeedShapeModel::Clump13);
  std::vector<SeedModel> models(4);
  std::vector<std::thread> threads;
  for (SeedModel& model : models)
    threads.emplace_back(
        [&model, &variety] { model = cachedMeanSeedModel(variety, SeedShapeModel::Clump13); });
  for (std::thread& thread : threads)
    thread.join();
  for (const SeedModel& model : models)
    expectSameModel(built, model);
}

} // namespace
} // namespace seedtwin::seeds
