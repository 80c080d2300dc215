// Claims: PilingInputs holds what a heap reads (twin/piling_experiment.h), so a layout key
// reaches the heap exactly when it changes them: the seed-soil sliding friction and surface
// energy, the rigid soil's restitution and rolling friction, the box and the seed lot do;
// Table 9's seed-soil restitution, rolling friction and pull-off rule (the EEPA bed's), the DEM
// soil's contact and the strip bench's belt and wheel do not.
// `seedtwin calibrate` refuses a factor of the second kind (tests/twin/cli_test.cpp).

#include "twin/piling_experiment.h"
#include "twin/strip_experiment.h"

#include <gtest/gtest.h>

namespace seedtwin {
namespace {

PilingInputs inputsWith(const std::string& override_text) {
  const StripExperiment experiment =
      loadStripExperiment("configs/piling_test.yaml", {override_text});
  return pilingInputs(experiment.layout.bound.settings, experiment.species());
}

bool reachesTheHeap(const std::string& key, const std::string& low, const std::string& high) {
  return !(inputsWith(key + "=" + low) == inputsWith(key + "=" + high));
}

struct KeyCase {
  const char* key;
  const char* low;
  const char* high;
  bool reaches;
};

TEST(PilingInputs, ChangeExactlyWithTheKeysTheHeapReads) {
  const KeyCase cases[] = {
      {"seed_soil.sliding_friction", "0.1", "0.7", true},
      {"tray.rigid.rolling_friction", "0.05", "0.4", true},
      {"tray.rigid.restitution", "0.05", "0.5", true},
      {"piling.seed_count", "100", "200", true},
      {"seeds.min_volume_fraction", "0.3", "0.6", true},
      {"soil.particle_diameter_mm", "1", "2", true},       // the grain of the pull-off force
      {"seed_soil.surface_energy_jpm2", "0.1", "1", true}, // the rigid soil's pull-off force
      {"seed_soil.restitution", "0.1", "0.8", false},
      {"seed_soil.pull_off_rule", "contact_patch", "effective_radius", false},
      {"seed_soil.rolling_friction", "0.01", "0.5", false},
      {"soil.soil_soil.plasticity_ratio", "0.3", "0.8", false},
      {"belt.speed_mps", "0.5", "1.5", false},
      {"wheel.speed_rpm", "10", "30", false},
  };
  for (const KeyCase& test_case : cases)
    EXPECT_EQ(reachesTheHeap(test_case.key, test_case.low, test_case.high), test_case.reaches)
        << test_case.key;
}

} // namespace
} // namespace seedtwin
