// The active region's error measured over an ensemble of throws (issue: "the strip-width
// twin", cost paragraph; docs/soil.md, "Active window"). A single oblique throw on 1 mm
// grains is chaotic (a speed changed by one part in a billion moves its rest point by 0.4 mm),
// so the comparison of the active-region bed with a fully dynamic window is made on the
// distributions of roll and rest offset over throws that land on different grains.
//
//   active_region_ensemble --arm active|full|wide --throws N [--first K] [--out FILE.csv]
//                          [--radius D] [--set KEY=VALUE ...] [--label NAME] [--on-default-patch]
//
// Throw k: SN42 released 150 mm above the tray with 0.3 m/s along travel, landing flat, its
// release point shifted by (0.37 k, 0.23 k) mm so that each throw meets another arrangement of
// grains; the same k lands on the same grains in every arm (twin/throw_ensemble.h). Arm `active`:
// the layout's default active region (3 seed diameters since 24 Dec 2026, 2 from 19 Dec; the rows
// of bench/results/active_region_ensemble_2026-12-18.csv were made at the earlier 1.5, which is
// `--arm wide --radius 1.5` now); arm `full`: every grain of the 2 x 2-tile window integrated; arm
// `wide`: an active region of --radius seed diameters. At 3 diameters the region covers the
// whole 2 x 2 window, so `active` and `full` are one bed there: compare them with
// `--set tray.window_tiles=4` (the twin's window). One thread per run; run the arms as
// separate processes. One CSV row per throw, written when it ends. Every arm runs on the one
// cached settled patch the tray is tiled with, so the ensemble resolves an effect on that
// patch; the arrangement of another pour moves the rolls several fold (docs/soil.md, "The
// settled patch decides more than the active region").
// Throws are independent: run them as separate processes, one per core, e.g.
//   seq 16 111 | xargs -P 2 -I{} sh -c 'for arm in active full; do
//     build/bench/active_region_ensemble --arm $arm --first {} --throws 1
//       --out /tmp/ens/$arm.{}.csv; done'   (the command on one line)
// and pool the files with bench/ensemble_stats (paired differences, 95 % intervals).

#include "twin/soil_patch_cache.h"
#include "twin/strip_experiment.h"
#include "twin/throw_ensemble.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace seedtwin;

StripRunResult throwOnce(const std::string& arm, double wide_radius,
                         const std::vector<std::string>& extra_overrides, int throw_index,
                         bool on_default_patch) {
  std::vector<std::string> overrides;
  if (arm == "full") {
    overrides.emplace_back(kFullyDynamicBedOverride);
  } else if (arm == "wide") {
    overrides.emplace_back("soil.active_radius_seed_diameters=" + std::to_string(wide_radius));
  }
  overrides.insert(overrides.end(), extra_overrides.begin(), extra_overrides.end());
  static const PatchProvider patches =
      cachedSoilPatches(std::filesystem::path(SEEDTWIN_BENCH_CACHE_DIR), 1, nullptr);
  if (!on_default_patch) {
    return runEnsembleThrow(overrides, throw_index, patches, 1);
  }
  // The patch poured with the built-in bench's soil, whatever the arm's soil settings: an arm
  // that changes how the soil is stepped (soil.rayleigh_fraction) then throws onto the same
  // grains as the other arms, and its throws pair with theirs.
  static const soil::SoilBedSettings default_soil =
      loadStripExperiment("", {}).layout.bound.settings.soil;
  const PatchProvider default_patches = [](const soil::SoilBedSettings&,
                                           const SoilPatchSpec& spec) {
    return patches(default_soil, spec);
  };
  return runEnsembleThrow(overrides, throw_index, default_patches, 1);
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"Active region against a fully dynamic window over an ensemble of throws"};
  std::string arm = "active";
  int throws = 16;
  int first = 0;
  std::string out;
  // 1.5 seed diameters by default (the default before 19 Dec 2026): at 3 the region already
  // covers the whole 2 x 2-tile window (4 612 grains, as in the arm `full`).
  double wide_radius = 1.5;
  app.add_option("--arm", arm, "active, full or wide")
      ->check(CLI::IsMember({"active", "full", "wide"}));
  app.add_option("--radius", wide_radius, "active radius of the arm `wide`, seed diameters")
      ->check(CLI::PositiveNumber);
  std::vector<std::string> extra_overrides;
  std::string label;
  app.add_option("--set", extra_overrides,
                 "KEY=VALUE layout override on top of the arm's (repeatable), e.g. "
                 "effects.seed_shape.model=sphere");
  app.add_option("--label", label, "the CSV's arm column (default: the arm)");
  bool on_default_patch = false;
  app.add_flag("--on-default-patch", on_default_patch,
               "pour the patch with the built-in bench's soil whatever --set changes, so that "
               "an arm with other soil step settings lands on the same grains");
  app.add_option("--throws", throws, "number of throws")->check(CLI::PositiveNumber);
  app.add_option("--first", first, "index of the first throw")->check(CLI::NonNegativeNumber);
  app.add_option("--out", out, "CSV file (default: standard output)");
  CLI11_PARSE(app, argc, argv);

  std::FILE* file = out.empty() ? stdout : std::fopen(out.c_str(), "w");
  if (file == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 2;
  }
  std::fprintf(file, "arm,throw,settled,impact_x_mm,impact_y_mm,rest_dx_mm,rest_dy_mm,roll_mm,"
                     "bounce_mm,active_particles_max,wall_s\n");
  std::fflush(file);
  for (int k = first; k < first + throws; ++k) {
    const StripRunResult result = throwOnce(arm, wide_radius, extra_overrides, k, on_default_patch);
    const SeedOutcome& seed = result.seeds.at(0);
    std::fprintf(file, "%s,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%zu,%.1f\n",
                 label.empty() ? arm.c_str() : label.c_str(), k, seed.settled ? 1 : 0,
                 seed.impact_point.x() * 1e3, seed.impact_point.y() * 1e3,
                 (seed.final_position.x() - seed.impact_point.x()) * 1e3,
                 (seed.final_position.y() - seed.impact_point.y()) * 1e3, seed.roll * 1e3,
                 seed.bounce * 1e3, result.statistics.active_particles_max,
                 result.statistics.wall_seconds);
    std::fflush(file);
  }
  if (file != stdout) {
    std::fclose(file);
  }
  return 0;
}
