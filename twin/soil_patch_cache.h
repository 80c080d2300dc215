#pragma once
// The settled periodic soil patch the tray is tiled with, built once and cached on disk
// (soil/bed/bed_file.h): a changed soil setting changes the file's parameter hash, so a stale
// cache is rebuilt, never reused.

#include "machines/soil_tray.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <spdlog/logger.h>

namespace seedtwin {

// Which settled patch: its depth and (square) side, m, and the seed of the random pour that
// placed its grains. Two pours of one soil are two arrangements of grains, and a seed's roll
// differs several fold between them (docs/soil.md, "The settled patch decides more than the
// active region"), so figures that should hold for the soil, not for one arrangement, are
// averaged over pour seeds (tray.patch_pour_seed).
// No defaults for depth and size: they come from the layout (tray.depth_mm,
// tray.patch_size_mm), so the tray's defaults are not kept twice.
struct SoilPatchSpec {
  double depth = 0.0;          // m
  double size = 0.0;           // m, side of the square periodic patch
  std::uint32_t pour_seed = 1; // tray.patch_pour_seed
};

// How the twin obtains a settled soil patch.
using PatchProvider =
    std::function<machines::SoilPatch(const soil::SoilBedSettings&, const SoilPatchSpec&)>;

// $XDG_CACHE_HOME/seedtwin, else $HOME/.cache/seedtwin, else ./.seedtwin-cache.
std::filesystem::path defaultCacheFolder();

// The cache file of a patch: its name carries the hash of every setting the settled bed
// depends on, so two soils that differ in any of them never share a file.
std::filesystem::path soilPatchFile(const std::filesystem::path& cache_folder,
                                    const soil::SoilBedSettings& soil, const SoilPatchSpec& spec);

// Loads the patch from cache_folder, or settles it on `threads` threads and saves it there.
machines::SoilPatch settledSoilPatch(const soil::SoilBedSettings& soil, const SoilPatchSpec& spec,
                                     const std::filesystem::path& cache_folder, int threads,
                                     spdlog::logger& logger);

// A provider over settledSoilPatch that keeps each distinct patch (by its cache file) in
// memory after its first use, so the runs of a sweep or a diagnosis load it once. Safe to
// call from several threads; a patch being built blocks the others. A null logger is silent.
PatchProvider cachedSoilPatches(std::filesystem::path cache_folder, int threads,
                                std::shared_ptr<spdlog::logger> logger);

} // namespace seedtwin
