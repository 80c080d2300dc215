// Claims about a poured and settled bed (soil/bed/bed_builder.h), on the non-cohesive
// benchmark workload whose packing other DEM codes report (monodisperse 1 mm spheres, E 5e6 Pa,
// nu 0.3, rho 2600, e 0.5, mu_s 0.5; solid fraction about 0.57 and about 4.9 contacts per
// particle): the settled bed has a solid fraction of 0.55-0.64 and 4-7 contacts per particle
// in its interior, it is at rest (kinetic energy below the threshold), and building it is
// deterministic: the same state hash twice, and with 1 and 2 threads.
// Small patches of the Table-1 EEPA soil (8 x 8 x 8 mm as the twin's 8 mm tray patch, and
// 6 x 6 x 4 mm) pour and settle with no health error, come to rest, fill the requested depth
// and have the loose solid fraction of the cohesive soil (docs/soil.md: 0.45-0.50).
// Pouring the Table-1 soil with its adhesion off and switching it on after the settle
// (BedBuildRequest::adhesion_while_pouring = false) gives a denser bed than pouring it with
// adhesion (a cohesive pour freezes into an open structure), and the switched-on bed is at
// rest with the adhesion of its consolidation: its contacts hold an adhesive branch.
// Slow (label `slow`): each build pours and settles about 1500 spheres.

#include "soil/bed/bed_builder.h"
#include "test_seed.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

namespace seedtwin::soil {
namespace {

SoilBedSettings sphereWorkload() {
  SoilBedSettings settings;
  settings.clump_fraction = 0.0;
  settings.material.shear_modulus = 5e6 / (2.0 * 1.3);
  settings.material.poisson_ratio = 0.3;
  settings.material.density = 2600.0;
  return settings;
}

SoilBedOptions hertzMindlin(int threads) {
  SoilBedOptions options;
  options.model = SoilContactModel::HertzMindlin;
  options.hertz_mindlin.restitution = 0.5;
  options.hertz_mindlin.sliding_friction = 0.5;
  options.hertz_mindlin.rolling_friction = 0.0;
  options.threads = threads;
  options.min_work_per_thread = 64; // both threads work on this small bed
  return options;
}

BedBuildRequest request(std::uint64_t seed) {
  BedBuildRequest built;
  built.domain.length = 12e-3;
  built.domain.width = 12e-3;
  built.depth = 7e-3;
  built.seed = seed;
  return built;
}

TEST(BedBuilder, SettledBedHasTheExpectedPackingAndIsDeterministic) {
  const std::uint64_t seed = testing::testSeed(2024);
  const SoilBedSettings settings = sphereWorkload();
  BedBuildReport report;
  const SoilBed bed = buildSettledBed(settings, request(seed), hertzMindlin(1), &report);
  ASSERT_GT(bed.particleCount(), 1000u);
  EXPECT_GT(report.removed, 0u) << "the bed was trimmed to its depth";
  EXPECT_LT(bed.translationalKineticEnergy() / bed.particleCount(), settings.settle_kinetic_energy);
  // Interior: two diameters away from the floor and below the trimmed surface.
  const double solid = bed.solidFraction(Vec3(0, 0, 2e-3), Vec3(12e-3, 12e-3, 5e-3), 0.04e-3);
  const double contacts = bed.contactsPerParticle();
  std::cout << "solid fraction " << solid << ", contacts per particle " << contacts << ", "
            << bed.particleCount() << " particles, " << report.steps << " steps\n";
  EXPECT_GE(solid, 0.55);
  EXPECT_LE(solid, 0.64);
  EXPECT_GE(contacts, 4.0);
  EXPECT_LE(contacts, 7.0);

  const SoilBed again = buildSettledBed(settings, request(seed), hertzMindlin(1));
  EXPECT_EQ(again.stateHash(), bed.stateHash());
  const SoilBed two_threads = buildSettledBed(settings, request(seed), hertzMindlin(2));
  EXPECT_EQ(two_threads.stateHash(), bed.stateHash());
}

// The twin's patch request (twin/soil_patch_cache.cpp): periodic, seed 1, no push.
BedBuildRequest twinPatchRequest(double size, double depth) {
  BedBuildRequest built;
  built.domain.length = size;
  built.domain.width = size;
  built.depth = depth;
  built.seed = 1;
  built.pour_speed = 0.0;
  return built;
}

struct SmallPatch {
  double size = 0.0;  // m, length and width
  double depth = 0.0; // m
};

class SmallPatchTest : public ::testing::TestWithParam<SmallPatch> {};

TEST_P(SmallPatchTest, SettlesWithNoHealthErrorAndFillsTheDepthLoosely) {
  const SmallPatch patch = GetParam();
  const SoilBedSettings settings; // Table 1 EEPA soil, G = 1e7 Pa
  const BedBuildRequest built = twinPatchRequest(patch.size, patch.depth);
  BedBuildReport report;
  std::optional<SoilBed> bed;
  ASSERT_NO_THROW(bed.emplace(buildSettledBed(settings, built, SoilBedOptions{}, &report)));
  EXPECT_LT(report.kinetic_energy_per_particle, settings.settle_kinetic_energy);
  EXPECT_GT(report.removed, 0u) << "the pour overfilled the depth and was trimmed";
  // Trimmed at the depth (centres), full up to about a diameter below it.
  const double top = bed->heightQuantile(0.98);
  EXPECT_LE(top, patch.depth + 0.5 * settings.particle_diameter);
  EXPECT_GT(top, patch.depth - 1.5 * settings.particle_diameter);
  // Interior: a diameter above the floor to 1.5 diameters below the surface.
  const double solid = bed->solidFraction(
      Vec3(0, 0, 1e-3), Vec3(patch.size, patch.size, patch.depth - 1.5e-3), 0.1e-3);
  std::printf("patch %.0f x %.0f x %.0f mm: %zu particles, solid fraction %.3f, %lld steps\n",
              patch.size * 1e3, patch.size * 1e3, patch.depth * 1e3, bed->particleCount(), solid,
              report.steps);
  EXPECT_GT(solid, 0.40);
  EXPECT_LT(solid, 0.60);
}

TEST(BedBuilder, PouringWithoutAdhesionThenSwitchingItOnGivesADenserBedAtRest) {
  // Table 1 EEPA soil, gamma 1 J/m^2, with the paper's type-A rolling: the soil the
  // fractions of docs/soil.md ("Settled beds") were measured on. The twin's type-C soil pours
  // denser with adhesion on (0.506 here), which leaves the option less to add (0.534).
  SoilBedSettings settings;
  settings.soil_soil.rolling_model = RollingResistanceModel::ConstantTorque;
  BedBuildRequest built = twinPatchRequest(6e-3, 4e-3);
  const auto interiorSolidFraction = [&](const SoilBed& bed) {
    return bed.solidFraction(Vec3(0, 0, 1e-3), Vec3(6e-3, 6e-3, 2.5e-3), 0.05e-3);
  };
  BedBuildReport cohesive_report;
  const SoilBed cohesive = buildSettledBed(settings, built, SoilBedOptions{}, &cohesive_report);
  built.adhesion_while_pouring = false;
  BedBuildReport deferred_report;
  const SoilBed deferred = buildSettledBed(settings, built, SoilBedOptions{}, &deferred_report);
  const double cohesive_solid = interiorSolidFraction(cohesive);
  const double deferred_solid = interiorSolidFraction(deferred);
  std::printf("6 x 6 x 4 mm patch, interior solid fraction: poured with adhesion %.3f (%.2f "
              "contacts per particle), adhesion switched on after the pour %.3f (%.2f)\n",
              cohesive_solid, cohesive.contactsPerParticle(), deferred_solid,
              deferred.contactsPerParticle());
  EXPECT_GT(deferred_solid, cohesive_solid + 0.03);
  EXPECT_LT(deferred_report.kinetic_energy_per_particle, settings.settle_kinetic_energy);
  // The bed continues under the full law: the same settings, and contacts that stick.
  EXPECT_EQ(deferred.settings().soil_soil.surface_energy, settings.soil_soil.surface_energy);
  int adhesive = 0;
  for (const SoilBed::Snapshot::PairHistory& entry : deferred.snapshot().pair_histories) {
    adhesive += entry.history.adhesive_branch && entry.history.adhesive_stiffness > 0.0 ? 1 : 0;
  }
  EXPECT_GT(adhesive, 0) << "no contact carries an adhesive branch after the switch";
  // Deferring adhesion is part of the bed's identity: a cache of one is never the other.
  BedBuildRequest cohesive_request = built;
  cohesive_request.adhesion_while_pouring = true;
  EXPECT_NE(bedParameterHash(settings, built, SoilBedOptions{}),
            bedParameterHash(settings, cohesive_request, SoilBedOptions{}));
}

INSTANTIATE_TEST_SUITE_P(BedBuilder, SmallPatchTest,
                         ::testing::Values(SmallPatch{8e-3, 8e-3}, SmallPatch{6e-3, 4e-3}));

} // namespace
} // namespace seedtwin::soil
