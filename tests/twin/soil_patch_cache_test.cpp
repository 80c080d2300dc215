// The settled-patch cache (twin/soil_patch_cache.h): one file per soil that shapes the bed,
// and a provider that settles each patch once per process.

#include "twin/soil_patch_cache.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

namespace seedtwin {
namespace {

std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("seedtwin-patch-cache-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(folder);
  return folder;
}

// A sweep over any soil setting the settled bed depends on must not reuse one patch for all
// values (the sweep's own cache key once held only five of them, so a sweep over soil
// friction or density ran every point on the first point's soil).
TEST(SoilPatchCache, EverySettingThatShapesTheBedNamesItsOwnFile) {
  const std::filesystem::path folder = "cache";
  const soil::SoilBedSettings base;
  const std::filesystem::path file = soilPatchFile(folder, base, 8e-3, 0.04);
  EXPECT_EQ(file, soilPatchFile(folder, base, 8e-3, 0.04));
  EXPECT_EQ(file.parent_path(), folder);

  soil::SoilBedSettings friction = base;
  friction.soil_soil.sliding_friction *= 1.1;
  soil::SoilBedSettings density = base;
  density.material.density *= 1.1;
  soil::SoilBedSettings adhesion = base;
  adhesion.soil_soil.surface_energy *= 1.1;
  soil::SoilBedSettings rolling = base;
  rolling.soil_soil.rolling_friction *= 1.1;
  for (const soil::SoilBedSettings& changed : {friction, density, adhesion, rolling})
    EXPECT_NE(soilPatchFile(folder, changed, 8e-3, 0.04), file);
  EXPECT_NE(soilPatchFile(folder, base, 6e-3, 0.04), file);
  EXPECT_NE(soilPatchFile(folder, base, 8e-3, 0.03), file);
}

TEST(SoilPatchCache, AProviderSettlesEachPatchOnceAndKeepsItInMemory) {
  const std::filesystem::path folder = freshFolder("provider");
  const PatchProvider patches = cachedSoilPatches(folder, 2, nullptr);
  const soil::SoilBedSettings soil;
  const double depth = 2.5e-3;
  const double size = 5e-3;
  const machines::SoilPatch first = patches(soil, depth, size);
  const std::filesystem::path file = soilPatchFile(folder, soil, depth, size);
  ASSERT_TRUE(std::filesystem::exists(file));
  ASSERT_FALSE(first.snapshot.particles.empty());
  EXPECT_DOUBLE_EQ(first.length, size);
  EXPECT_GT(first.surface_height, 0.5 * depth);
  EXPECT_LT(first.surface_height, depth + soil.particle_diameter);

  // Without its file the same patch still comes back, from memory, bit for bit.
  std::filesystem::remove(file);
  const machines::SoilPatch again = patches(soil, depth, size);
  EXPECT_FALSE(std::filesystem::exists(file));
  ASSERT_EQ(again.snapshot.particles.size(), first.snapshot.particles.size());
  for (std::size_t i = 0; i < first.snapshot.particles.size(); ++i)
    EXPECT_EQ(again.snapshot.particles[i].state.position,
              first.snapshot.particles[i].state.position);

  // Another soil is another patch, settled and saved under its own name.
  soil::SoilBedSettings other = soil;
  other.soil_soil.sliding_friction *= 1.1;
  patches(other, depth, size);
  EXPECT_TRUE(std::filesystem::exists(soilPatchFile(folder, other, depth, size)));
  std::filesystem::remove_all(folder.parent_path());
}

} // namespace
} // namespace seedtwin
