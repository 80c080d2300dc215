// The settled-patch cache (twin/soil_patch_cache.h): one file per soil that shapes the bed,
// and a provider that settles each patch once per process.

#include "twin/soil_patch_cache.h"

#include "twin_fixture.h"

#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>
#include <vector>

namespace seedtwin {
namespace {

std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("seedtwin-patch-cache-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(folder);
  return folder;
}

// A patch of the spec's size without grains, for tests that only look at what a run asks for.
machines::SoilPatch emptyPatch(const SoilPatchSpec& spec) {
  machines::SoilPatch patch;
  patch.length = spec.size;
  patch.width = spec.size;
  patch.surface_height = spec.depth;
  return patch;
}

// A sweep over any soil setting the settled bed depends on must not reuse one patch for all
// values (the sweep's own cache key once held only five of them, so a sweep over soil
// friction or density ran every point on the first point's soil).
TEST(SoilPatchCache, EverySettingThatShapesTheBedNamesItsOwnFile) {
  const std::filesystem::path folder = "cache";
  const soil::SoilBedSettings base;
  const SoilPatchSpec spec{8e-3, 0.04, 1};
  const std::filesystem::path file = soilPatchFile(folder, base, spec);
  EXPECT_EQ(file, soilPatchFile(folder, base, spec));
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
    EXPECT_NE(soilPatchFile(folder, changed, spec), file);
  EXPECT_NE(soilPatchFile(folder, base, SoilPatchSpec{6e-3, 0.04, 1}), file);
  EXPECT_NE(soilPatchFile(folder, base, SoilPatchSpec{8e-3, 0.03, 1}), file);
  EXPECT_NE(soilPatchFile(folder, base, SoilPatchSpec{8e-3, 0.04, 2}), file);
}

TEST(SoilPatchCache, AProviderSettlesEachPatchOnceAndKeepsItInMemory) {
  const std::filesystem::path folder = freshFolder("provider");
  const PatchProvider patches = cachedSoilPatches(folder, 2, nullptr);
  const soil::SoilBedSettings soil;
  const double depth = 2.5e-3;
  const double size = 5e-3;
  const SoilPatchSpec spec{depth, size, 1};
  const machines::SoilPatch first = patches(soil, spec);
  const std::filesystem::path file = soilPatchFile(folder, soil, spec);
  ASSERT_TRUE(std::filesystem::exists(file));
  ASSERT_FALSE(first.snapshot.particles.empty());
  EXPECT_DOUBLE_EQ(first.length, size);
  EXPECT_GT(first.surface_height, 0.5 * depth);
  EXPECT_LT(first.surface_height, depth + soil.particle_diameter);

  // Without its file the same patch still comes back, from memory, bit for bit.
  std::filesystem::remove(file);
  const machines::SoilPatch again = patches(soil, spec);
  EXPECT_FALSE(std::filesystem::exists(file));
  ASSERT_EQ(again.snapshot.particles.size(), first.snapshot.particles.size());
  for (std::size_t i = 0; i < first.snapshot.particles.size(); ++i)
    EXPECT_EQ(again.snapshot.particles[i].state.position,
              first.snapshot.particles[i].state.position);

  // Another soil is another patch, settled and saved under its own name.
  soil::SoilBedSettings other = soil;
  other.soil_soil.sliding_friction *= 1.1;
  patches(other, spec);
  EXPECT_TRUE(std::filesystem::exists(soilPatchFile(folder, other, spec)));

  // Another pour seed is another arrangement of the same soil: a surface at the requested
  // depth within a grain, but grains in other places.
  const SoilPatchSpec second_pour{depth, size, 2};
  const machines::SoilPatch poured_again = patches(soil, second_pour);
  EXPECT_TRUE(std::filesystem::exists(soilPatchFile(folder, soil, second_pour)));
  ASSERT_FALSE(poured_again.snapshot.particles.empty());
  EXPECT_NEAR(poured_again.surface_height, first.surface_height, soil.particle_diameter);
  EXPECT_NE(poured_again.snapshot.particles.front().state.position,
            first.snapshot.particles.front().state.position);
  std::printf("pour 1: %zu grains, surface %.3f mm; pour 2: %zu grains, surface %.3f mm\n",
              first.snapshot.particles.size(), first.surface_height * 1e3,
              poured_again.snapshot.particles.size(), poured_again.surface_height * 1e3);
  std::filesystem::remove_all(folder.parent_path());
}

// A run asks for patch_pours pours from patch_pour_seed on, each of the tray's depth and the
// layout's patch size (seed i then lands on pour i mod patch_pours, machines/soil_tray.h).
TEST(SoilPatchCache, ARunAsksForEachPourOfItsLayoutOnce) {
  std::vector<SoilPatchSpec> asked;
  const PatchProvider recording = [&asked](const soil::SoilBedSettings&,
                                           const SoilPatchSpec& spec) {
    asked.push_back(spec);
    return emptyPatch(spec);
  };
  const StripExperiment experiment = testing::benchExperiment(
      {"tray.patch_pour_seed=7", "tray.patch_pours=3", "tray.patch_size_mm=12"});
  runTwin(experiment.layout.bound.settings, experiment.species(), {}, recording,
          {.threads = 1, .seed = 1, .progress = {}});
  ASSERT_EQ(asked.size(), 3u);
  for (std::size_t pour = 0; pour < asked.size(); ++pour) {
    EXPECT_EQ(asked[pour].pour_seed, 7u + pour);
    EXPECT_DOUBLE_EQ(asked[pour].depth, 8e-3);
    EXPECT_DOUBLE_EQ(asked[pour].size, 12e-3);
  }
}

// The patch is poured at tray.patch_pour_rayleigh_fraction, not at the run's step: a run at
// another soil.rayleigh_fraction (the strip bench's 0.3) lands on the same grains as one at
// the bed's default, and a fixed run step (soil.time_step_s) is not the pour's either.
TEST(SoilPatchCache, TheRunsStepDoesNotChangeThePatchItIsPouredAt) {
  std::vector<soil::SoilBedSettings> asked;
  const PatchProvider recording = [&asked](const soil::SoilBedSettings& soil,
                                           const SoilPatchSpec& spec) {
    asked.push_back(soil);
    return emptyPatch(spec);
  };
  const auto pourSoil = [&](const std::vector<std::string>& overrides) {
    asked.clear();
    const StripExperiment experiment = testing::benchExperiment(overrides);
    runTwin(experiment.layout.bound.settings, experiment.species(), {}, recording,
            {.threads = 1, .seed = 1, .progress = {}});
    EXPECT_EQ(asked.size(), 1u);
    return asked.at(0);
  };
  const std::filesystem::path folder = "cache";
  const SoilPatchSpec spec{8e-3, 0.016, 1};
  const soil::SoilBedSettings bench = pourSoil({});
  EXPECT_DOUBLE_EQ(bench.rayleigh_fraction, 0.2);
  EXPECT_EQ(bench.time_step, 0.0);
  for (const char* run_step :
       {"soil.rayleigh_fraction=0.2", "soil.rayleigh_fraction=0.25", "soil.time_step_s=3e-6"})
    EXPECT_EQ(soilPatchFile(folder, pourSoil({run_step}), spec), soilPatchFile(folder, bench, spec))
        << run_step;
  const soil::SoilBedSettings other_pour = pourSoil({"tray.patch_pour_rayleigh_fraction=0.15"});
  EXPECT_DOUBLE_EQ(other_pour.rayleigh_fraction, 0.15);
  EXPECT_NE(soilPatchFile(folder, other_pour, spec), soilPatchFile(folder, bench, spec));
}

} // namespace
} // namespace seedtwin
