#pragma once
// The paper's seed-throwing test (section 4.1) on the twin: the throwing rig's replicates
// (machines/throwing_rig.h) dropped onto the soil tray at rest, each seed's bounce and roll
// recorded by the same event code as the strip experiment (twin/strip_twin.h). Units SI.

#include "twin/strip_twin.h"

#include <random>
#include <string>
#include <vector>

namespace seedtwin {

// One dropped seed as the paper's Figures 9-15 report it.
struct ThrowRecord {
  int replicate = 0;
  double height = 0.0;      // m, drop of the lowest point
  double inclination = 0.0; // rad
  seeds::ImpactOrientation orientation = seeds::ImpactOrientation::Horizontal;
  double bounce = 0.0; // m, highest rise of the centre of mass after the first impact
  double roll = 0.0;   // m, largest distance from the impact point, in the soil plane
  bool settled = false;
};

struct ThrowingRun {
  std::vector<ThrowRecord> throws;
  StripRunStatistics statistics;
};

// The layout the twin runs for the throwing test: the rig has no belt (the tray is at rest)
// and its plane is the tray inclined along travel.
Layout throwingLayout(const Layout& layout);

// The rig's replicates: seeds sampled from the variety's lot, turned so that the chosen axis
// meets the soil, released at rest from the nozzle at their drop heights.
std::vector<PlannedSeed> planThrows(const Layout& layout, const SeedSpecies& species,
                                    std::mt19937_64& random);

// planThrows then runTwin, from one random stream seeded by options.seed.
ThrowingRun runThrowingTest(const Layout& layout, const SeedSpecies& species,
                            const PatchProvider& patch_provider, const TwinRunOptions& options);

// throws.csv: the header, and the rows of one run (mm and degrees, as the paper prints them).
// A grid over layout keys that are not among the paper's columns (say
// soil.material.shear_modulus_pa) adds one column per such key after roll_mm, named by the key
// and holding the point's value as given, so the rows of different points stay apart.
std::string throwsCsvHeader(const std::vector<std::string>& point_keys = {});
std::string throwsCsvRows(const std::string& variety, const ThrowingRun& run,
                          const std::vector<std::string>& point_values = {});

// The keys of a throwing grid that throws.csv's own columns do not already show.
std::vector<std::string> throwsCsvPointKeys(const std::vector<std::string>& grid_keys);

std::string orientationName(seeds::ImpactOrientation orientation);

} // namespace seedtwin
