#include "twin/soil_patch_cache.h"

#include "soil/bed/bed_builder.h"

#include <algorithm>
#include <cstdlib>
#include <fmt/format.h>
#include <map>
#include <mutex>
#include <spdlog/sinks/null_sink.h>

namespace seedtwin {

std::filesystem::path defaultCacheFolder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
    return std::filesystem::path(xdg) / "seedtwin";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".cache" / "seedtwin";
  return ".seedtwin-cache";
}

namespace {

soil::BedBuildRequest patchRequest(const SoilPatchSpec& spec) {
  soil::BedBuildRequest request;
  request.domain.length = spec.size;
  request.domain.width = spec.size;
  request.domain.periodic_x = true;
  request.domain.periodic_y = true;
  request.depth = spec.depth;
  // The pour seed is the layout's (tray.patch_pour_seed), not the run's: a run's random seed
  // changes the seeds it drops and where they land, never the soil, so the cache is shared
  // between runs and a replicate over run seeds stays on one arrangement of grains.
  request.seed = spec.pour_seed;
  // Grains dropped from the top of the pouring lattice already hit at ~0.8 m/s; a push on top
  // of that drives soft-soil overlaps past the bed's health limit.
  request.pour_speed = 0.0;
  return request;
}

} // namespace

std::filesystem::path soilPatchFile(const std::filesystem::path& cache_folder,
                                    const soil::SoilBedSettings& soil, const SoilPatchSpec& spec) {
  // The hash does not depend on the thread count: a settled bed is the same bit for bit on
  // any number of threads (soil/bed/soil_bed.h).
  return cache_folder /
         fmt::format("soil_patch_{:016x}.bed",
                     soil::bedParameterHash(soil, patchRequest(spec), soil::SoilBedOptions{}));
}

machines::SoilPatch settledSoilPatch(const soil::SoilBedSettings& soil, const SoilPatchSpec& spec,
                                     const std::filesystem::path& cache_folder, int threads,
                                     spdlog::logger& logger) {
  const soil::BedBuildRequest request = patchRequest(spec);
  soil::SoilBedOptions options;
  options.threads = threads;
  std::filesystem::create_directories(cache_folder);
  const std::filesystem::path file = soilPatchFile(cache_folder, soil, spec);
  logger.info("soil patch {:.0f} x {:.0f} x {:.1f} mm, pour seed {}: {}", spec.size * 1e3,
              spec.size * 1e3, spec.depth * 1e3, spec.pour_seed, file.string());
  soil::CachedBed cached = soil::loadOrBuildSettledBed(
      file, soil, request, options, [&logger](double time, double kinetic_energy) {
        logger.trace("settling the soil patch: t = {:.3f} s, kinetic energy {:.2e} J/particle",
                     time, kinetic_energy);
      });
  logger.info("soil patch: {} ({} particles)", cached.reason, cached.bed.particleCount());
  machines::SoilPatch patch;
  patch.snapshot = cached.bed.snapshot();
  patch.length = spec.size;
  patch.width = spec.size;
  // The nominal surface: the 98 % height of the particle centres plus a radius (the top of
  // the highest layer that covers the surface; the rest are loose grains on top).
  std::vector<double> heights;
  for (const auto& particle : patch.snapshot.particles)
    heights.push_back(particle.state.position.z());
  const size_t rank = static_cast<size_t>(0.98 * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(rank),
                   heights.end());
  patch.surface_height = heights[rank] + 0.5 * soil.particle_diameter;
  return patch;
}

PatchProvider cachedSoilPatches(std::filesystem::path cache_folder, int threads,
                                std::shared_ptr<spdlog::logger> logger) {
  if (!logger)
    logger = std::make_shared<spdlog::logger>("soil-patch",
                                              std::make_shared<spdlog::sinks::null_sink_mt>());
  auto mutex = std::make_shared<std::mutex>();
  auto patches = std::make_shared<std::map<std::filesystem::path, machines::SoilPatch>>();
  return [=](const soil::SoilBedSettings& soil, const SoilPatchSpec& spec) {
    const std::lock_guard lock(*mutex);
    const std::filesystem::path file = soilPatchFile(cache_folder, soil, spec);
    auto found = patches->find(file);
    if (found == patches->end())
      found = patches->emplace(file, settledSoilPatch(soil, spec, cache_folder, threads, *logger))
                  .first;
    return found->second;
  };
}

} // namespace seedtwin
