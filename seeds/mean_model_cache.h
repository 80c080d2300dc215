#pragma once
// The mean seed model of a variety, built once per process for each (mean axes, density,
// shape). Building it solves the clump's radius factor by bisection (about 20 volume
// integrations, seeds/seed_models.h), which is a tenth of a rigid-soil strip run; a diagnosis
// or a sweep runs the same variety thousands of times. Thread-safe. The model returned is
// the one meanSeedModel() builds, bit for bit (tests/seeds/mean_model_cache_test.cpp). The
// cache keeps one model (1 to 89 spheres) per distinct key for the life of the process: a
// handful per run, since the key comes from the layout, not from sampled seeds.

#include "seeds/seed_models.h"

namespace seedtwin::seeds {

SeedModel cachedMeanSeedModel(const Variety& variety, SeedShapeModel shape);

} // namespace seedtwin::seeds
