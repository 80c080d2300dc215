// Claim: the soil bed's settings reject values outside their physical range with a message
// naming the key and the allowed range, and the paper's defaults are valid.

#include "soil/bed/soil_bed_settings.h"

#include <gtest/gtest.h>

namespace seedtwin::soil {
namespace {

std::string rejection(const SoilBedSettings& settings) {
  try {
    settings.validate();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(SoilBedSettings, DefaultsAreValid) {
  EXPECT_EQ(rejection(SoilBedSettings{}), "");
}

TEST(SoilBedSettings, OutOfRangeValuesNameTheKeyAndTheRange) {
  SoilBedSettings settings;
  settings.clump_fraction = 1.5;
  EXPECT_NE(rejection(settings).find("soil.clump_fraction = 1.5"), std::string::npos);
  EXPECT_NE(rejection(settings).find("[0, 1]"), std::string::npos);
  settings = SoilBedSettings{};
  settings.material.poisson_ratio = 0.5;
  EXPECT_NE(rejection(settings).find("material.poisson_ratio"), std::string::npos);
  settings = SoilBedSettings{};
  settings.soil_soil.plasticity_ratio = 1.0; // the contact law's own check
  EXPECT_NE(rejection(settings), "");
}

// 0 switches the active region off (the whole window is integrated), as the layout key's
// documentation says; only a negative radius is an error.
TEST(SoilBedSettings, ActiveRadiusZeroIntegratesEverythingNegativeIsRejected) {
  SoilBedSettings settings;
  settings.active_radius_seed_diameters = 0.0;
  EXPECT_EQ(rejection(settings), "");
  settings.active_radius_seed_diameters = -1.0;
  EXPECT_NE(rejection(settings).find("active_radius_seed_diameters = -1"), std::string::npos);
  EXPECT_NE(rejection(settings).find(">= 0"), std::string::npos);
}

} // namespace
} // namespace seedtwin::soil
