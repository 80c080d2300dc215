# Benchmarks (Google Benchmark): speed and memory figures are printed here, never asserted
# by tests.

# Settled soil beds are poured once and cached here (minutes on the first run).
add_executable(soil_bed soil_bed.cpp)
target_link_libraries(soil_bed PRIVATE seedtwin::soil benchmark::benchmark seedtwin_warnings)
target_compile_definitions(soil_bed PRIVATE
  SEEDTWIN_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench/beds")

# Writes the benchmark's settled sphere bed as a LIGGGHTS data file (bench/compare_liggghts).
add_executable(soil_bed_export soil_bed_export.cpp)
target_link_libraries(soil_bed_export PRIVATE seedtwin::soil seedtwin_warnings)
target_compile_definitions(soil_bed_export PRIVATE
  SEEDTWIN_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench/beds")

# The sweep benchmark starts seedtwin and mpirun as a user would, so it is a script
# (bench/sweep.sh; figures in docs/sweeps.md).
set(bench_sweep_mpirun none)
if(SEEDTWIN_WITH_MPI AND MPIEXEC_EXECUTABLE)
  set(bench_sweep_mpirun ${MPIEXEC_EXECUTABLE})
endif()
add_custom_target(bench_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:seedtwin> ${bench_sweep_mpirun}
  DEPENDS seedtwin USES_TERMINAL VERBATIM)

# The diagnosis's confusion study: identification rate per effect of the catalog (minutes per
# effect on 2 cores; figures in docs/diagnosis.md).
add_executable(diagnose_confusion diagnose_confusion.cpp)
target_link_libraries(diagnose_confusion PRIVATE seedtwin::twin CLI11::CLI11 seedtwin_warnings)

# The strip twin's cost on the DEM soil: the default run against its targets, and time per
# seed against tray area and seed count (bench/twin_cost.sh; figures in the README).
add_custom_target(bench_twin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/twin_cost.sh $<TARGET_FILE:seedtwin>
  DEPENDS seedtwin USES_TERMINAL VERBATIM)

# State hashes of the soil_bed workloads, settled and shaken, at 1 and 2 threads: the check
# that a change to the force loop keeps the results bit for bit.
add_executable(soil_bed_hash soil_bed_hash.cpp)
target_link_libraries(soil_bed_hash PRIVATE seedtwin::soil seedtwin_warnings)
target_compile_definitions(soil_bed_hash PRIVATE
  SEEDTWIN_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench/beds")

# The active region against a fully dynamic window over an ensemble of throws (tens of
# minutes per arm; figures in docs/soil.md, "Active window").
add_executable(active_region_ensemble active_region_ensemble.cpp)
target_link_libraries(active_region_ensemble PRIVATE seedtwin::twin CLI11::CLI11 seedtwin_warnings)
target_compile_definitions(active_region_ensemble PRIVATE
  SEEDTWIN_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench/beds")
