// The soil tray's windows (machines/soil_tray.h): tiles of one settled pour, placed so the
// tray frame's z = 0 is that pour's nominal surface; and its random surface relief, whose RMS
// height is the amplitude asked for, and whose sum with an independent relief adds heights and
// adds RMS amplitudes in quadrature.

#include "machines/soil_tray.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace seedtwin::machines {
namespace {

// A hand-made "pour": a few spheres on a periodic patch, its surface at `surface_height`.
SoilPatch handMadePour(double size, double surface_height, int spheres) {
  const soil::SoilBedSettings soil;
  soil::BedDomain domain;
  domain.length = size;
  domain.width = size;
  domain.periodic_x = true;
  domain.periodic_y = true;
  soil::SoilBed bed(soil, domain, soil::SoilBedOptions{});
  const double radius = 0.5 * soil.particle_diameter;
  for (int i = 0; i < spheres; ++i)
    bed.addSphereOfRadius(
        Eigen::Vector3d((0.5 + i) * size / spheres, 0.5 * size, surface_height - radius), radius,
        Eigen::Vector3d::Zero(), false);
  SoilPatch patch;
  patch.snapshot = bed.snapshot();
  patch.length = size;
  patch.width = size;
  patch.surface_height = surface_height;
  return patch;
}

TEST(SoilTray, AWindowTilesThePourItIsAskedForWithThatPoursSurfaceAtTrayZero) {
  const double size = 4e-3;
  std::vector<SoilPatch> pours{handMadePour(size, 2.0e-3, 2), handMadePour(size, 2.6e-3, 3)};
  const SoilTray tray(soil::SoilBedSettings{}, pours, Eigen::Vector3d(0, 0, -9.81),
                      RandomSurface{});
  ASSERT_EQ(tray.pourCount(), 2u);
  const int tiles = 3;
  for (std::size_t pour = 0; pour < 2; ++pour) {
    const SoilWindow window =
        tray.makeWindow(Eigen::Vector2d(0.1, -0.05), tiles, soil::SoilBedOptions{}, pour);
    const std::size_t per_tile = pours[pour].snapshot.particles.size();
    EXPECT_EQ(window.bed->particleCount(), tiles * tiles * per_tile) << "pour " << pour;
    // Bed z minus the offset is tray z: the pour's top grains touch z = 0 from below.
    EXPECT_DOUBLE_EQ(window.offset.z(), pours[pour].surface_height);
    for (const soil::ParticleState& grain : window.bed->particles())
      EXPECT_NEAR(grain.position.z() - window.offset.z() + 0.5e-3, 0.0, 1e-15);
  }
}

TEST(SoilTray, RefusesPoursOfDifferentSizesAndAnUnknownPour) {
  const Eigen::Vector3d gravity(0, 0, -9.81);
  EXPECT_THROW(SoilTray(soil::SoilBedSettings{}, {}, gravity, RandomSurface{}),
               std::invalid_argument);
  EXPECT_THROW(SoilTray(soil::SoilBedSettings{},
                        {handMadePour(4e-3, 2e-3, 2), handMadePour(5e-3, 2e-3, 2)}, gravity,
                        RandomSurface{}),
               std::invalid_argument);
  const SoilTray tray(soil::SoilBedSettings{}, {handMadePour(4e-3, 2e-3, 2)}, gravity,
                      RandomSurface{});
  EXPECT_THROW(tray.makeWindow(Eigen::Vector2d::Zero(), 2, soil::SoilBedOptions{}, 1),
               std::out_of_range);
}

// RMS height over a square of side `side` (m), sampled every 0.5 mm.
double rmsHeight(const RandomSurface& surface, double side) {
  double sum_of_squares = 0.0;
  int samples = 0;
  for (double x = 0.0; x < side; x += 0.5e-3)
    for (double y = 0.0; y < side; y += 0.5e-3) {
      sum_of_squares += std::pow(surface.height(x, y), 2);
      ++samples;
    }
  return std::sqrt(sum_of_squares / samples);
}

TEST(RandomSurface, ItsRmsHeightIsTheAmplitudeAndIndependentReliefsAddInQuadrature) {
  const RandomSurface tilled(1.0e-3, 5.0e-3, 7);
  const RandomSurface effect(0.5e-3, 20.0e-3, 8);
  // 0.5 m x 0.5 m holds 100 correlation lengths of the finer relief along each side.
  EXPECT_NEAR(rmsHeight(tilled, 0.5), 1.0e-3, 0.05e-3);
  RandomSurface both = tilled;
  both.add(effect);
  EXPECT_NEAR(both.amplitude(), std::sqrt(1.25) * 1e-3, 1e-15);
  EXPECT_NEAR(rmsHeight(both, 0.5), std::sqrt(1.25) * 1e-3, 0.08e-3);
  for (double x : {0.0, 0.0123, 0.31})
    EXPECT_NEAR(both.height(x, 0.7 * x), tilled.height(x, 0.7 * x) + effect.height(x, 0.7 * x),
                1e-18);
  // Added to a flat surface, a relief is itself, to the bit.
  RandomSurface flat;
  flat.add(tilled);
  EXPECT_EQ(flat.amplitude(), tilled.amplitude());
  EXPECT_EQ(flat.height(0.0123, 0.0456), tilled.height(0.0123, 0.0456));
  EXPECT_EQ(RandomSurface().height(0.1, 0.2), 0.0);
}

} // namespace
} // namespace seedtwin::machines
