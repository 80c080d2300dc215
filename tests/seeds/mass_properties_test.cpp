// Claims: the column integrator of seeds/mass_properties.h gives the analytic volume, centre
// of mass and inertia of a sphere; counts the overlap of two spheres once (the analytic
// two-sphere union, whose volume and axial moment are the two spheres' minus one lens);
// converges to the analytic ellipsoid as the grid is refined; finds the principal frame of a
// tilted body; and scales as mass ~ s^3, inertia ~ s^5.

#include "seeds/mass_properties.h"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace seedtwin::seeds {
namespace {

constexpr double kDensity = 1200.0; // kg/m^3, a soybean's

double sphereVolume(double radius) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

double relativeError(double value, double reference) {
  return std::abs(value / reference - 1.0);
}

TEST(MassProperties, OfOneSphereAreTheAnalyticOnes) {
  const double radius = 3.0e-3;
  const Eigen::Vector3d centre(1.0e-3, -2.0e-3, 0.5e-3);
  const MassProperties properties = massProperties({{centre}, {radius}}, kDensity);
  const double mass = kDensity * sphereVolume(radius);
  EXPECT_LT(relativeError(properties.volume, sphereVolume(radius)), 2e-4);
  EXPECT_LT(relativeError(properties.mass, mass), 2e-4);
  EXPECT_LT((properties.centre_of_mass - centre).norm(), 1e-9);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_LT(relativeError(properties.principal_moments[axis], 0.4 * mass * radius * radius),
              5e-4);
  EXPECT_LT(std::abs(properties.inertia(0, 1)), 1e-6 * properties.inertia(0, 0));
}

// Two spheres of radius r whose centres are d < 2r apart along x overlap in a lens of two
// spherical caps of height h = r - d/2: V_lens = pi (4r + d)(2r - d)^2 / 12. About the x axis
// a cap of sphere radius r has I = rho pi/2 int_{r-h}^{r} (r^2 - z^2)^2 dz.
TEST(MassProperties, CountTheOverlapOfTwoSpheresOnce) {
  const double radius = 3.0e-3;
  const double separation = 2.0e-3;
  const SphereBody body{{{-0.5 * separation, 0.0, 0.0}, {0.5 * separation, 0.0, 0.0}},
                        {radius, radius}};
  const MassProperties properties = massProperties(body, kDensity);

  const double lens_volume = std::numbers::pi * (4.0 * radius + separation) *
                             std::pow(2.0 * radius - separation, 2) / 12.0;
  const double union_volume = 2.0 * sphereVolume(radius) - lens_volume;
  EXPECT_LT(relativeError(properties.volume, union_volume), 3e-4);
  EXPECT_GT(std::abs(properties.volume / (2.0 * sphereVolume(radius)) - 1.0), 0.1)
      << "the overlap must not be counted twice";

  auto primitive = [radius](double z) {
    const double r2 = radius * radius;
    return r2 * r2 * z - 2.0 * r2 * z * z * z / 3.0 + std::pow(z, 5) / 5.0;
  };
  const double cap_height = radius - 0.5 * separation;
  const double cap_axial_moment =
      kDensity * std::numbers::pi / 2.0 * (primitive(radius) - primitive(radius - cap_height));
  const double sphere_axial_moment = 0.4 * kDensity * sphereVolume(radius) * radius * radius;
  const double union_axial_moment = 2.0 * sphere_axial_moment - 2.0 * cap_axial_moment;
  EXPECT_LT(relativeError(properties.inertia(0, 0), union_axial_moment), 5e-4);
  EXPECT_LT(properties.centre_of_mass.norm(), 1e-9);
}

// The midpoint rule sees the chord length, which has square-root edges at the silhouette, so
// the error should fall at least as n^(-3/2) (not monotonically: the grid's phase against the
// silhouette wobbles). Claim: it stays inside twice the n^(-3/2) envelope from 32 columns.
TEST(MassProperties, ConvergeToTheAnalyticEllipsoid) {
  const SeedAxes axes{8.7e-3, 6.9e-3, 5.74e-3};
  const MassProperties exact = ellipsoidMassProperties(axes, kDensity);
  auto largestError = [&](int columns) {
    const MassProperties numeric = integrateMassProperties(ellipsoidSolid(axes), kDensity, columns);
    double error = relativeError(numeric.volume, exact.volume);
    for (int axis = 0; axis < 3; ++axis)
      error = std::max(
          error, relativeError(numeric.principal_moments[axis], exact.principal_moments[axis]));
    std::cout << columns << " columns per axis: largest relative error " << error << "\n";
    return error;
  };
  const double coarse_error = largestError(32);
  EXPECT_LT(coarse_error, 0.01);
  for (int columns : {64, 128, 256, 512, 1024})
    EXPECT_LT(largestError(columns), 2.0 * coarse_error * std::pow(32.0 / columns, 1.5))
        << "slower than n^(-3/2) at " << columns << " columns";
  EXPECT_LT(largestError(kDefaultColumnsPerAxis), 3e-4);
}

TEST(MassProperties, FindThePrincipalFrameOfATiltedBody) {
  // A dumbbell along u: the smallest principal moment is about u.
  const Eigen::Vector3d u = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
  const SphereBody body{{-2.0e-3 * u, 2.0e-3 * u}, {2.0e-3, 2.0e-3}};
  const MassProperties properties = massProperties(body, kDensity);
  EXPECT_GT(std::abs(properties.principal_axes.col(0).dot(u)), 1.0 - 1e-6);
  EXPECT_NEAR(properties.principal_axes.determinant(), 1.0, 1e-12);
  EXPECT_LE(properties.principal_moments[0], properties.principal_moments[1]);
  EXPECT_LE(properties.principal_moments[1], properties.principal_moments[2]);
  // The tensor in the principal frame is diagonal with the principal moments.
  const Eigen::Matrix3d in_principal_frame =
      properties.principal_axes.transpose() * properties.inertia * properties.principal_axes;
  EXPECT_LT(
      (in_principal_frame - Eigen::Matrix3d(properties.principal_moments.asDiagonal())).norm(),
      1e-9 * properties.principal_moments.norm());
}

TEST(MassProperties, RotateWithTheBody) {
  const SphereBody body{{{2.0e-3, 0.0, 0.0}, {-1.0e-3, 1.0e-3, 0.0}, {0.0, 0.0, 1.5e-3}},
                        {2.0e-3, 2.5e-3, 1.5e-3}};
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  SphereBody rotated = body;
  for (Eigen::Vector3d& centre : rotated.centres)
    centre = rotation * centre;
  const MassProperties original = massProperties(body, kDensity);
  const MassProperties turned = massProperties(rotated, kDensity);
  EXPECT_LT(relativeError(turned.mass, original.mass), 5e-4);
  EXPECT_LT((turned.centre_of_mass - rotation * original.centre_of_mass).norm(), 5e-7);
  EXPECT_LT((turned.inertia - rotation * original.inertia * rotation.transpose()).norm(),
            1e-3 * original.inertia.norm());
}

TEST(MassProperties, ScaleAsMassCubedAndInertiaFifthPower) {
  const SphereBody body{{{1.0e-3, 0.0, 0.0}, {-1.0e-3, 0.5e-3, 0.2e-3}}, {2.0e-3, 1.8e-3}};
  const double factor = 1.3;
  const MassProperties predicted = scaled(massProperties(body, kDensity), factor);
  const MassProperties integrated = massProperties(scaled(body, factor), kDensity);
  EXPECT_LT(relativeError(predicted.mass, integrated.mass), 1e-12);
  EXPECT_LT((predicted.inertia - integrated.inertia).norm(), 1e-12 * integrated.inertia.norm());
  EXPECT_LT((predicted.centre_of_mass - integrated.centre_of_mass).norm(), 1e-15);
}

TEST(MassProperties, SymmetricDifferenceCountsWhatOnlyOneSolidHolds) {
  const SphereBody small{{Eigen::Vector3d::Zero()}, {2.0e-3}};
  const SphereBody large{{Eigen::Vector3d::Zero()}, {3.0e-3}};
  const SphereBody apart{{Eigen::Vector3d(10.0e-3, 0.0, 0.0)}, {2.0e-3}};
  EXPECT_EQ(symmetricDifferenceVolume(sphereUnionSolid(small), sphereUnionSolid(small)), 0.0);
  EXPECT_LT(
      relativeError(symmetricDifferenceVolume(sphereUnionSolid(small), sphereUnionSolid(large)),
                    sphereVolume(3.0e-3) - sphereVolume(2.0e-3)),
      2e-3);
  EXPECT_LT(
      relativeError(symmetricDifferenceVolume(sphereUnionSolid(small), sphereUnionSolid(apart)),
                    2.0 * sphereVolume(2.0e-3)),
      5e-3);
}

} // namespace
} // namespace seedtwin::seeds
