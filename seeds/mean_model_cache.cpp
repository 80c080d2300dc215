#include "seeds/mean_model_cache.h"

#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

namespace seedtwin::seeds {

namespace {

// Everything meanSeedModel() reads: the mean axes, the density and the shape model.
using ModelKey = std::tuple<double, double, double, double, SeedShapeModel>;

} // namespace

SeedModel cachedMeanSeedModel(const Variety& variety, SeedShapeModel shape) {
  static std::mutex mutex;
  static std::map<ModelKey, SeedModel> models;
  const SeedAxes axes = meanAxes(variety);
  // A NaN would break the map's ordering; such a variety is built (and rejected) uncached.
  if (!std::isfinite(axes.length + axes.width + axes.thickness + variety.density))
    return meanSeedModel(variety, shape);
  const ModelKey key{axes.length, axes.width, axes.thickness, variety.density, shape};
  const std::lock_guard<std::mutex> lock(mutex);
  auto found = models.find(key);
  if (found == models.end())
    found = models.emplace(key, meanSeedModel(variety, shape)).first;
  return found->second;
}

} // namespace seedtwin::seeds
