#pragma once
// The settled periodic soil patch the tray is tiled with, built once and cached on disk
// (soil/bed/bed_file.h): a changed soil setting changes the file's parameter hash, so a stale
// cache is rebuilt, never reused.

#include "machines/soil_tray.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <spdlog/logger.h>

namespace seedtwin {

// How the twin obtains a settled soil patch of a given depth and (square) size, m.
using PatchProvider = std::function<machines::SoilPatch(const soil::SoilBedSettings&, double depth,
                                                        double patch_size)>;

// $XDG_CACHE_HOME/seedtwin, else $HOME/.cache/seedtwin, else ./.seedtwin-cache.
std::filesystem::path defaultCacheFolder();

// The cache file of a patch: its name carries the hash of every setting the settled bed
// depends on, so two soils that differ in any of them never share a file.
std::filesystem::path soilPatchFile(const std::filesystem::path& cache_folder,
                                    const soil::SoilBedSettings& soil, double depth,
                                    double patch_size);

// Loads the patch from cache_folder, or settles it on `threads` threads and saves it there.
machines::SoilPatch settledSoilPatch(const soil::SoilBedSettings& soil, double depth,
                                     double patch_size, const std::filesystem::path& cache_folder,
                                     int threads, spdlog::logger& logger);

// A provider over settledSoilPatch that keeps each distinct patch (by its cache file) in
// memory after its first use, so the runs of a sweep or a diagnosis load it once. Safe to
// call from several threads; a patch being built blocks the others. A null logger is silent.
PatchProvider cachedSoilPatches(std::filesystem::path cache_folder, int threads,
                                std::shared_ptr<spdlog::logger> logger);

} // namespace seedtwin
