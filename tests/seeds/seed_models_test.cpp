// Claims: the tangent-sphere rule of seeds/seed_models.h builds a 13-sphere clump whose union
// has the ellipsoid's volume (within 3 %), extents L, W, T (within 1 %, so the sphericity of
// the extents is the ellipsoid's within 0.2 points), principal moments (within 5 %), centre
// of mass and principal axes, for seed shapes spanning the paper's three varieties and beyond;
// every sphere touches the ellipsoid at its contact point; without the common radius factor
// (k = 1) the clump would fall short of the volume; the rule is scale-free; the equal-volume
// sphere has the volume; and the smooth clump fits the ellipsoid better than the 13-sphere
// clump and converges to it as its layout is refined.

#include "seeds/seed_models.h"

#include <cmath>
#include <gtest/gtest.h>

namespace seedtwin::seeds {
namespace {

constexpr double kSeedDensity = 1200.0; // kg/m^3

struct ShapeCase {
  const char* label;
  SeedAxes axes;
};

// Sphericity 0.948, 0.868, 0.806: the mean seeds of configs/seeds/SN42, JD17, ZD39.yaml
// (tests/twin/config/variety_config_test.cpp checks the files themselves); 0.70: a flatter,
// longer seed than any of them, to show the rule does not depend on being near a sphere.
const ShapeCase kShapes[] = {
    {"SN42", {7.40e-3, 7.05e-3, 6.62e-3}},
    {"JD17", {8.10e-3, 7.10e-3, 6.05e-3}},
    {"ZD39", {8.70e-3, 6.90e-3, 5.74e-3}},
    {"flat", {10.0e-3, 7.0e-3, 4.9e-3}},
};

// Names the test case in test listings instead of dumping its bytes.
void PrintTo(const ShapeCase& shape, std::ostream* out) {
  *out << shape.label;
}

SeedModel modelOf(const SeedAxes& axes, const SphereBody& spheres) {
  return {SeedShapeModel::Clump13, axes, spheres, massProperties(spheres, kSeedDensity)};
}

class SeedModelsForShape : public ::testing::TestWithParam<ShapeCase> {};

TEST_P(SeedModelsForShape, Clump13MatchesTheEllipsoidsVolumeExtentsAndInertia) {
  const SeedAxes& axes = GetParam().axes;
  const SeedModel model = modelOf(axes, clump13Spheres(axes));
  ASSERT_EQ(model.spheres.size(), 13u);
  const ModelErrors errors = compareWithEllipsoid(model);
  std::cout << GetParam().label << ": volume error " << errors.volume_error << ", extents error "
            << errors.extents_error << ", inertia error " << errors.inertia_error
            << ", shape misfit " << errors.shape_misfit << "\n";
  EXPECT_LT(std::abs(errors.volume_error), 0.03);
  EXPECT_LT(errors.extents_error, 0.01);
  EXPECT_LT(errors.inertia_error, 0.05);
  EXPECT_NEAR(100.0 * errors.sphericity, 100.0 * sphericity(axes), 0.2);
  EXPECT_LT(model.mass.centre_of_mass.norm(), 1e-4 * axes.thickness);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_GT(model.mass.principal_axes(axis, axis), 1.0 - 1e-6)
        << "the principal axes are the body axes, smallest moment about L";
}

TEST_P(SeedModelsForShape, EverySphereTouchesTheEllipsoidAtItsContactPoint) {
  const SeedAxes& axes = GetParam().axes;
  const std::vector<Eigen::Vector3d> points = clump13ContactPoints(axes);
  const SphereBody spheres = clump13Spheres(axes);
  ASSERT_EQ(points.size(), spheres.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR((points[i] - spheres.centres[i]).norm(), spheres.radii[i], 1e-12);
    EXPECT_LE(spheres.radii[i], 0.5 * axes.thickness + 1e-15);
  }
  EXPECT_NEAR(spheres.radii[0], 0.5 * axes.thickness, 1e-15) << "the pole sphere is central";
  EXPECT_LT(spheres.centres[0].norm(), 1e-15);
}

TEST_P(SeedModelsForShape, InscribedSpheresAloneFallShortOfTheVolume) {
  const SeedAxes& axes = GetParam().axes;
  const std::vector<Eigen::Vector3d> points = clump13ContactPoints(axes);
  const double inscribed_volume = massProperties(tangentSpheres(axes, points, 1.0), 1.0).volume;
  EXPECT_LT(inscribed_volume, ellipsoidVolume(axes));
  EXPECT_GT(solveRadiusFactor(axes, points), 1.0);
}

TEST_P(SeedModelsForShape, EquivalentSphereHasTheVolume) {
  const SeedAxes& axes = GetParam().axes;
  const SphereBody sphere = seedSpheres(SeedShapeModel::Sphere, axes);
  ASSERT_EQ(sphere.size(), 1u);
  EXPECT_NEAR(4.0 / 3.0 * std::numbers::pi * std::pow(sphere.radii[0], 3) / ellipsoidVolume(axes),
              1.0, 1e-12);
}

TEST_P(SeedModelsForShape, SmoothClumpFitsBetterThanClump13WithinTheSameTolerances) {
  const SeedAxes& axes = GetParam().axes;
  const SeedModel smooth = modelOf(axes, seedSpheres(SeedShapeModel::Smooth, axes));
  const SeedModel clump = modelOf(axes, seedSpheres(SeedShapeModel::Clump13, axes));
  EXPECT_GT(smooth.spheres.size(), 13u);
  const ModelErrors smooth_errors = compareWithEllipsoid(smooth);
  const ModelErrors clump_errors = compareWithEllipsoid(clump);
  EXPECT_LT(std::abs(smooth_errors.volume_error), 0.03);
  EXPECT_LT(smooth_errors.extents_error, 0.01);
  EXPECT_LT(smooth_errors.inertia_error, 0.05);
  EXPECT_LT(smooth_errors.shape_misfit, clump_errors.shape_misfit);
}

INSTANTIATE_TEST_SUITE_P(SoybeanShapes, SeedModelsForShape, ::testing::ValuesIn(kShapes),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(SeedModels, SmoothClumpConvergesToTheEllipsoid) {
  const SeedAxes axes = kShapes[2].axes;
  double previous_misfit = 1.0;
  for (const SmoothClumpLayout layout :
       {SmoothClumpLayout{24, 1}, SmoothClumpLayout{24, 2}, SmoothClumpLayout{48, 3}}) {
    const SeedModel model = modelOf(axes, smoothClumpSpheres(axes, layout));
    const ModelErrors errors = compareWithEllipsoid(model);
    std::cout << model.spheres.size() << " spheres: shape misfit " << errors.shape_misfit
              << ", inertia error " << errors.inertia_error << "\n";
    EXPECT_LT(errors.shape_misfit, 0.7 * previous_misfit);
    previous_misfit = errors.shape_misfit;
  }
  EXPECT_LT(previous_misfit, 0.01);
}

TEST(SeedModels, RuleIsScaleFree) {
  const SeedAxes axes = kShapes[1].axes;
  const double factor = 1.17;
  const SphereBody of_scaled_axes = clump13Spheres(scaledAxes(axes, factor));
  const SphereBody scaled_clump = scaled(clump13Spheres(axes), factor);
  ASSERT_EQ(of_scaled_axes.size(), scaled_clump.size());
  for (std::size_t i = 0; i < scaled_clump.size(); ++i) {
    EXPECT_NEAR(of_scaled_axes.radii[i], scaled_clump.radii[i], 1e-4 * scaled_clump.radii[i]);
    EXPECT_LT((of_scaled_axes.centres[i] - scaled_clump.centres[i]).norm(), 1e-4 * axes.thickness);
  }
}

} // namespace
} // namespace seedtwin::seeds
