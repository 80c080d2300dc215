// bench/soil_bed_hash: the state hash of each bench/soil_bed workload after a fixed number of
// steps, settled and shaken (every particle given a seeded random velocity, so neighbour
// rebuilds and contacts that open and close are exercised), at 1 and 2 threads. A change to
// the force loop or the integrator that claims "the same bits" must print the same lines
// before and after; the 1- and 2-thread hashes of a row must agree (determinism).
//   soil_bed_hash           the three workloads on 2 x 1 tiles (about 20 000 spheres)
//   soil_bed_hash --large   and the sphere workload on 5 x 4 tiles (201 280 spheres), where
//                           the pair loop's prefetches are on (above 100 000 spheres)

#include "soil_bed_workloads.h"

#include "soil/bed/bed_builder.h"

#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace seedtwin::soil {
namespace {

SoilBed settledTile(const std::string& model) {
  const Workload workload = makeWorkload(model);
  SoilBedOptions options = workload.options;
  options.threads = 1;
  CachedBed cached =
      loadOrBuildSettledBed(tilePath(model), workload.settings, tileRequest(workload), options);
  if (workload.run_time_step <= 0.0) {
    return std::move(cached.bed);
  }
  SoilBedSettings run_settings = workload.settings;
  run_settings.time_step = workload.run_time_step;
  return SoilBed::fromSnapshot(run_settings, cached.bed.domain(), cached.bed.options(),
                               cached.bed.snapshot());
}

// Every particle gets a velocity of up to `speed` (m/s) in each direction and a spin.
void shake(SoilBed& bed, double speed) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const ParticleState& particle : bed.particles()) {
    const Vec3 velocity(speed * uniform(random), speed * uniform(random), speed * uniform(random));
    const Vec3 spin(uniform(random), uniform(random), uniform(random));
    bed.setParticleVelocity(particle.id, velocity, 100.0 * spin);
  }
}

} // namespace
} // namespace seedtwin::soil

int main(int argc, char** argv) {
  using namespace seedtwin::soil;
  const bool large = argc == 2 && std::string(argv[1]) == "--large";
  if (argc > 2 || (argc == 2 && !large)) {
    std::fprintf(stderr, "usage: soil_bed_hash [--large]\n");
    return 2;
  }
  struct Row {
    std::string model;
    int copies_x = 2;
    int copies_y = 1;
  };
  std::vector<Row> rows = {{"eepa"}, {"hertz_mindlin"}, {"hertz_mindlin_spheres"}};
  if (large) {
    rows.push_back({"hertz_mindlin_spheres", 5, 4});
  }
  for (const Row& row : rows) {
    const std::string& model = row.model;
    const SoilBed tile = settledTile(model);
    for (const bool shaken : {false, true}) {
      std::uint64_t hashes[2] = {0, 0};
      std::size_t spheres = 0;
      for (int threads : {1, 2}) {
        SoilBed bed = tileBed(tile, row.copies_x, row.copies_y);
        spheres = bed.sphereCount();
        bed.setThreads(threads);
        if (shaken) {
          shake(bed, 0.05);
        }
        bed.steps(300);
        hashes[threads - 1] = bed.stateHash();
      }
      const std::string name =
          row.copies_x * row.copies_y > 2 ? model + "/" + std::to_string(spheres) : model;
      std::printf("%-22s %-8s 1 thread %016llx  2 threads %016llx%s\n", name.c_str(),
                  shaken ? "shaken" : "settled", static_cast<unsigned long long>(hashes[0]),
                  static_cast<unsigned long long>(hashes[1]),
                  hashes[0] == hashes[1] ? "" : "  THREAD COUNTS DIFFER");
    }
  }
  return 0;
}
