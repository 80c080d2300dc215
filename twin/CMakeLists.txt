# seedtwin::twin: YAML configuration, the time-stepped twin, the command line.
# The only module that includes yaml-cpp.

# Layouts compiled into the program, so `seedtwin run` works from any folder.
set(SEEDTWIN_BUILT_IN_CONFIGS
  configs/strip_width_bench.yaml
  configs/throwing_test.yaml
  configs/piling_test.yaml
  configs/diagnosis_strip.yaml
  configs/bench/paper_bench.yaml
  configs/seeds/JD17.yaml
  configs/seeds/SN42.yaml
  configs/seeds/ZD39.yaml
  configs/paper/paper_values.yaml
)
set(built_in_configs_cpp ${CMAKE_CURRENT_BINARY_DIR}/built_in_configs.cpp)
list(TRANSFORM SEEDTWIN_BUILT_IN_CONFIGS PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE built_in_config_paths)
add_custom_command(
  OUTPUT ${built_in_configs_cpp}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DFILES=${SEEDTWIN_BUILT_IN_CONFIGS}"
          -DOUTPUT=${built_in_configs_cpp} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedConfigs.cmake
  DEPENDS ${built_in_config_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedConfigs.cmake
  COMMENT "Embedding configs/ into seedtwin"
  VERBATIM)

# The git hash is read at every build; the file changes only when the hash does.
set(version_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
add_custom_target(seedtwin_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_info_cpp}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${PROJECT_SOURCE_DIR}/cmake/VersionInfo.cmake
  BYPRODUCTS ${version_info_cpp}
  VERBATIM)

# Seeds on the soil step their windows on OpenMP threads (strip_twin.cpp, stepWindows).
find_package(OpenMP REQUIRED)

add_library(seedtwin_twin STATIC
  analysis/angle_of_repose.cpp
  analysis/sowing_quality.cpp
  config/bind.h
  config/config_error.cpp
  config/config_files.cpp
  config/experiment_schema.cpp
  config/layered_config.cpp
  config/layout_schema.cpp
  config/load_layout.cpp
  config/schema.cpp
  config/schema_text.cpp
  config/suggest.cpp
  config/units.cpp
  config/variety_schema.cpp
  diagnose/diagnosis.cpp
  diagnose/diagnosis_report.cpp
  diagnose/diagnosis_problem.cpp
  diagnose/effect_catalog.cpp
  config/yaml_document.cpp
  diagnose/measured_data.cpp
  diagnose/synthetic_data.cpp
  doe/analysis.cpp
  doe/anova.cpp
  doe/calibration.cpp
  doe/design.cpp
  doe/distributions.cpp
  doe/optimise.cpp
  doe/regression.cpp
  doe/report.cpp
  doe/response_table.cpp
  doe/robustness.cpp
  io/output_set.cpp
  io/vtk_files.cpp
  plots/cairo_output.cpp
  plots/chart.cpp
  plots/doe_charts.cpp
  plots/scatter_map.cpp
  plots/seed_model_drawing.cpp
  progress.cpp
  variety_file.cpp
  piling_experiment.cpp
  cell_wheel_ride.cpp
  seed_body.cpp
  soil_patch_cache.cpp
  strip_experiment.cpp
  strip_report.cpp
  strip_twin.cpp
  throw_ensemble.cpp
  throwing_experiment.cpp
  sweep/grid.cpp
  sweep/grid_file.cpp
  sweep/local_sweep.cpp
  sweep/mpi_sweep.cpp
  validation/paper_values.cpp
  validation/validation.cpp
  validation/validation_report.cpp
  validation/validation_runs.cpp
  ${built_in_configs_cpp}
  ${version_info_cpp}
)
add_dependencies(seedtwin_twin seedtwin_version_info)
add_library(seedtwin::twin ALIAS seedtwin_twin)
target_include_directories(seedtwin_twin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seedtwin_twin
  PUBLIC seedtwin::machines yaml-cpp spdlog::spdlog fmt::fmt CLI11::CLI11
  PRIVATE seedtwin_warnings PkgConfig::CAIRO OpenMP::OpenMP_CXX)

# Boost.Math (header-only) for the F and t distributions of twin/doe.
target_link_libraries(seedtwin_twin PRIVATE Boost::headers)

# MPI is seen by sweep/mpi_sweep.cpp only (no MPI header in any other file).
if(SEEDTWIN_WITH_MPI)
  target_link_libraries(seedtwin_twin PRIVATE MPI::MPI_C)
endif()
set_source_files_properties(sweep/mpi_sweep.cpp PROPERTIES
  COMPILE_DEFINITIONS "SEEDTWIN_WITH_MPI=$<BOOL:${SEEDTWIN_WITH_MPI}>")

add_executable(seedtwin
  cli/calibrate_command.cpp
  cli/diagnose_command.cpp
  cli/doe_command.cpp
  cli/interrupt.cpp
  cli/layout_commands.cpp
  cli/main.cpp
  cli/run_command.cpp
  cli/run_support.cpp
  cli/run_throwing.cpp
  cli/run_piling.cpp
  cli/sweep_command.cpp
  cli/seeds_command.cpp
  cli/validate_command.cpp
)
target_link_libraries(seedtwin PRIVATE seedtwin::twin seedtwin_warnings)
