#pragma once
// The paper's piling test (section 2.3) on the twin: seeds poured into the loading box
// (machines/loading_box.h) flow out when the insert plate is lifted and form a heap on the
// soil; its angle of repose (twin/analysis/angle_of_repose.h) is the calibration target.
//
// Fidelity: the heap rests on the twin's rigid soil (twin/rigid_soil.h), the surface of its
// rigid fidelity: the seed-soil sliding friction (Table 9, the factor the paper calibrates
// with this test), the restitution and rolling friction of tray.rigid (fitted to the paper's
// bounce) and the seed-soil adhesion as a pull-off force while a seed touches it. Seed-seed
// and seed-wall contacts go through Bullet. The EEPA bed is not used under the heap: a heap
// of a few hundred seeds would need a soil window per seed. Table 9's rolling friction
// (0.011) is an EEPA micro-parameter for 1 mm grains, whose craters and adhesion hold a seed;
// on a plane it let the seeds that left the box roll away and no heap formed
// (docs/validation.md). Vary tray.rigid.rolling_friction to vary the base's rolling
// resistance.
// Units SI.

#include "machines/loading_box.h"
#include "machines/rigid_world.h"
#include "seeds/seed_lot_settings.h"
#include "seeds/variety.h"
#include "twin/analysis/angle_of_repose.h"
#include "twin/strip_twin.h"

#include <cstdint>
#include <string>
#include <vector>

namespace seedtwin {

struct PileRecord {
  int replicate = 0;
  double angle = 0.0;       // rad, angle of repose
  int bins_fitted = 0;      // profile bins in the slope fit
  double peak_height = 0.0; // m
  // The same rule on the bins beyond the box's opening only (the paper's wording, section
  // 3.1: "the part of the soybean that flowed out of the loading box"), for comparison: at
  // a few hundred seeds that part is two or three seed layers high and its one-seed toe
  // flattens the line (docs/validation.md).
  double outflow_angle = 0.0; // rad
  int outflow_bins_fitted = 0;
  int seeds_out = 0;    // seeds that left the box
  bool settled = false; // every seed came to rest before run.time_limit_s
  double wall_seconds = 0.0;
  long long steps = 0;
  // The surface profile the angle was fitted to: highest seed top per bin along the outflow
  // from the box's back wall (twin/analysis/angle_of_repose.h).
  std::vector<analysis::HeapSurfacePoint> profile = {};
};

struct PilingRun {
  std::vector<PileRecord> piles;
};

// Everything one heap reads from the layout and the species; runPile reads nothing else, so
// comparing two of them tells whether a layout key reaches the heap (`seedtwin calibrate`
// refuses a factor whose low and high value give the same inputs: its response is flat).
struct PilingInputs {
  machines::LoadingBoxSettings box;
  seeds::Variety variety;
  seeds::SeedShapeModel shape = seeds::SeedShapeModel::Clump13;
  double min_volume_fraction = 0.0;            // of the mean seed volume, 1
  machines::ContactPairCoefficients seed_seed; // Bullet's, from Table 1 (twin/strip_twin.h)
  machines::ContactPairCoefficients seed_soil; // the rigid soil under the heap
  double seed_soil_surface_energy = 0.0;       // J/m^2, for the pull-off force
  double soil_particle_diameter = 0.0;         // m, for the pull-off force
  double time_step = 0.0;                      // s (run.flight_step_s)
  double time_limit = 0.0;                     // s
  double rest_speed = 0.0;                     // m/s
  double rest_duration = 0.0;                  // s
  bool operator==(const PilingInputs&) const = default;
};

PilingInputs pilingInputs(const Layout& layout, const SeedSpecies& species);

// One heap; the seeds' sizes, orientations and pour jitter drawn from `seed`.
PileRecord runPile(const PilingInputs& inputs, std::uint64_t seed, int replicate);

// layout.piling.replicates heaps, replicate r seeded from (options.seed, r).
PilingRun runPilingTest(const Layout& layout, const SeedSpecies& species,
                        const TwinRunOptions& options);

// For a key the heap does not read (PilingInputs), the key it reads instead, if there is one
// (the heap rests on the rigid soil: seed_soil.rolling_friction -> tray.rigid.rolling_friction);
// empty otherwise. Only a hint for the message of a refused factor.
std::string pilingKeyHint(const std::string& key);

std::string pilesCsvHeader();
std::string pilesCsvRows(const std::string& variety, const PilingRun& run);
// heap_profiles.csv: variety, replicate, distance_mm, height_mm (one row per profile bin).
std::string heapProfilesCsvHeader();
std::string heapProfilesCsvRows(const std::string& variety, const PilingRun& run);

} // namespace seedtwin
