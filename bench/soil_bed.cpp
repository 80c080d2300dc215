// bench/soil_bed: steps an already settled, dense soil bed and prints particle-steps per
// second, contacts per particle and the time split into neighbour search, contact forces and
// integration (issue 3, section 4). Benchmarks are named soil_bed/<model>/<particles>/<threads>:
//   eepa                   Table 1 soil, EEPA, half spheres and half 3-sphere clumps (each
//                          sphere of a clump counts as a particle)
//   hertz_mindlin          the same soil bed with Hertz-Mindlin (Table 1 e, mu_s, mu_r)
//   hertz_mindlin_spheres  the workload other DEM codes are compared on: monodisperse 1 mm
//                          spheres, rho 2600, E 5e6 Pa, nu 0.3, e 0.5, mu_s 0.5, no rolling
//                          friction, no cohesion, dt 1e-6 s, periodic in x and y over a
//                          frictional Hertz floor
// Each bed is a settled periodic tile of about 10 000 spheres (poured and settled once, cached
// under SEEDTWIN_BENCH_CACHE_DIR) repeated 1 x 1, 5 x 1 and 5 x 4 times (soil/bed tileBed).
// Counters: particle_steps_per_s (wall clock), particle_steps_per_cpu_s, contacts_per_particle,
// neighbour_s_per_step, forces_s_per_step, integration_s_per_step, rebuilds.
//
// soil_bed/window_active/<spheres>: the twin's per-seed soil window (twin/strip_twin.cpp,
// openWindow): a settled 16 x 16 x 8 mm Table-1 patch (the twin's patch request) tiled 4 x 4,
// one seed-like external body (three 2 mm spheres in a row, 7 mm long) resting on the surface
// and rolling along x at 0.2 m/s, active region 3.5 mm (half a seed diameter). Counters:
// steps_per_s, active_particles (bodies integrated at the last step), rebuilds and the time
// split per step. A fixed 200 iterations (see registerBenchmarks).

#include "soil_bed_workloads.h"

#include "soil/bed/bed_builder.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>

namespace seedtwin::soil {
namespace {

// The settled tile of a workload, from the cache or built (minutes for the first run).
const SoilBed& settledTile(const std::string& model) {
  static std::map<std::string, std::unique_ptr<SoilBed>> tiles;
  auto& tile = tiles[model];
  if (!tile) {
    const Workload workload = makeWorkload(model);
    SoilBedOptions options = workload.options;
    options.threads = 1; // pouring is long; one thread wastes least on a busy machine
    const auto path = tilePath(model);
    CachedBed cached = loadOrBuildSettledBed(
        path, workload.settings, tileRequest(workload), options, [&](double time, double energy) {
          static int calls = 0;
          if (++calls % 50 == 0) {
            std::cerr << model << " tile: t = " << time << " s, kinetic energy per particle "
                      << energy << " J\n";
          }
        });
    std::cerr << model << " tile: " << cached.reason << "\n";
    if (workload.run_time_step > 0.0) {
      SoilBedSettings run_settings = workload.settings;
      run_settings.time_step = workload.run_time_step;
      tile = std::make_unique<SoilBed>(SoilBed::fromSnapshot(
          run_settings, cached.bed.domain(), cached.bed.options(), cached.bed.snapshot()));
    } else {
      tile = std::make_unique<SoilBed>(std::move(cached.bed));
    }
  }
  return *tile;
}

double processCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct TimedRun {
  long long steps = 0;
  double seconds = 0.0;     // wall clock of the stepping alone
  double cpu_seconds = 0.0; // all threads
};

// Wall-clock time of the stepping alone (the CPU time Google Benchmark measures by default
// would miss the second thread; UseRealTime would rename the benchmark).
TimedRun timedSteps(benchmark::State& state, SoilBed& bed, long long steps_per_iteration) {
  TimedRun run;
  const double cpu_start = processCpuSeconds();
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    bed.steps(steps_per_iteration);
    run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.steps += steps_per_iteration;
  }
  run.cpu_seconds = processCpuSeconds() - cpu_start;
  return run;
}

// Warms the bed up (the first neighbour build and the caches), times the benchmark's
// iterations of 50 steps each and sets the counters both benchmarks report: the time per step
// in neighbour search, contact forces and integration, and the neighbour rebuilds.
TimedRun timeWarmedUpSteps(benchmark::State& state, SoilBed& bed) {
  bed.steps(20);
  const BedTimings before = bed.timings();
  const TimedRun run = timedSteps(state, bed, 50);
  const BedTimings after = bed.timings();
  const double steps = static_cast<double>(run.steps);
  state.counters["neighbour_s_per_step"] =
      (after.neighbour_search - before.neighbour_search) / steps;
  state.counters["forces_s_per_step"] = (after.contact_forces - before.contact_forces) / steps;
  state.counters["integration_s_per_step"] = (after.integration - before.integration) / steps;
  state.counters["rebuilds"] = static_cast<double>(after.rebuilds - before.rebuilds);
  return run;
}

void stepSettledBed(benchmark::State& state, const std::string& model, int copies_x, int copies_y,
                    int threads) {
  SoilBed bed = tileBed(settledTile(model), copies_x, copies_y);
  bed.setThreads(threads);
  const TimedRun run = timeWarmedUpSteps(state, bed);
  const double particle_steps = static_cast<double>(bed.sphereCount()) * run.steps;
  state.counters["particles"] = static_cast<double>(bed.sphereCount());
  state.counters["particle_steps_per_s"] = particle_steps / run.seconds;
  // CPU time of all threads: on a machine shared with other jobs the wall-clock rate falls
  // with the load, this one much less (it is the wall-clock rate of an idle machine times the
  // number of threads, less the threads' waiting).
  state.counters["particle_steps_per_cpu_s"] = particle_steps / run.cpu_seconds;
  state.counters["contacts_per_particle"] = bed.contactsPerSphere();
}

// The twin's settled patch (twin/soil_patch_cache.cpp), cached like the tiles.
const SoilBed& settledWindowPatch() {
  static std::unique_ptr<SoilBed> patch;
  if (!patch) {
    BedBuildRequest request;
    request.domain.length = 16e-3;
    request.domain.width = 16e-3;
    request.depth = 8e-3;
    request.seed = 1;
    request.pour_speed = 0.0;
    SoilBedOptions options;
    options.threads = 1;
    CachedBed cached = loadOrBuildSettledBed(cacheDirectory() / "soil_bed_window_patch.bed",
                                             SoilBedSettings{}, request, options);
    std::cerr << "window patch: " << cached.reason << "\n";
    patch = std::make_unique<SoilBed>(std::move(cached.bed));
  }
  return *patch;
}

void stepActiveWindow(benchmark::State& state) {
  SoilBed bed = tileBed(settledWindowPatch(), 4, 4);
  // A soybean-like body (twin: SN42, about 7 mm): three 2 mm spheres on a line along x.
  ExternalBodyDescription seed;
  const double member_radius = 2e-3;
  for (double x : {-1.5e-3, 0.0, 1.5e-3}) {
    seed.spheres.push_back({Vec3(x, 0, 0), member_radius});
  }
  seed.mass = 0.2e-3;
  seed.shear_modulus = 1.04e6;
  seed.contact.surface_energy = 0.0;
  ExternalBodyState pose;
  const double surface = bed.heightQuantile(0.98) + bed.sphereRadius();
  pose.position =
      Vec3(0.5 * bed.domain().length, 0.5 * bed.domain().width, surface + member_radius);
  pose.velocity = Vec3(0.2, 0, 0);
  bed.addExternalBody(seed, pose);
  bed.setActiveRegion(3.5e-3);
  const TimedRun run = timeWarmedUpSteps(state, bed);
  state.counters["spheres"] = static_cast<double>(bed.sphereCount());
  state.counters["steps_per_s"] = static_cast<double>(run.steps) / run.seconds;
  // On a loaded machine the wall-clock rate falls with the load; the CPU-time one much less.
  state.counters["steps_per_cpu_s"] = static_cast<double>(run.steps) / run.cpu_seconds;
  state.counters["active_particles"] = static_cast<double>(bed.activeParticleCount());
}

void registerBenchmarks() {
  {
    const std::string name = "soil_bed/window_active/" +
                             std::to_string(tileBed(settledWindowPatch(), 4, 4).sphereCount());
    // A fixed run of 200 x 50 steps (44 ms, the body travels 9 mm): the body is driven at a
    // fixed height, and run on for longer (a larger --benchmark_min_time used to let it) it
    // ploughs into the grains ahead of it until the overlap check stops the bed (between
    // 10 000 and 15 000 steps).
    benchmark::RegisterBenchmark(name.c_str(), stepActiveWindow)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(200);
  }
  struct Size {
    int particles;
    int copies_x;
    int copies_y;
  };
  for (const std::string model : {"eepa", "hertz_mindlin", "hertz_mindlin_spheres"}) {
    for (const Size size : {Size{10000, 1, 1}, Size{50000, 5, 1}, Size{200000, 5, 4}}) {
      for (int threads : {1, 2}) {
        const std::string name = "soil_bed/" + model + "/" + std::to_string(size.particles) + "/" +
                                 std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
          stepSettledBed(state, model, size.copies_x, size.copies_y, threads);
        })->Unit(benchmark::kMillisecond);
      }
    }
  }
}

} // namespace
} // namespace seedtwin::soil

int main(int argc, char** argv) {
  seedtwin::soil::registerBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
