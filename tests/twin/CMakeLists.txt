add_executable(twin_tests
  strip_twin_belt_test.cpp
  rigid_soil_test.cpp
  strip_twin_soil_effects_test.cpp
  throwing_experiment_test.cpp
  piling_inputs_test.cpp
  analysis/angle_of_repose_test.cpp
  sweep/grid_file_test.cpp
  sweep/grid_test.cpp
  sweep/local_sweep_test.cpp
  sweep/sweep_command_test.cpp
  analysis/sowing_quality_test.cpp
  io/output_set_test.cpp
  io/vtk_files_test.cpp
  plots/scatter_map_test.cpp
  config/layered_config_test.cpp
  config/layout_config_test.cpp
  config/suggest_test.cpp
  config/configuration_docs_test.cpp
  config/variety_config_test.cpp
  diagnose/diagnose_command_test.cpp
  diagnose/diagnosis_test.cpp
  diagnose/diagnosis_report_test.cpp
  diagnose/measured_data_test.cpp
  progress_test.cpp
  soil_patch_cache_test.cpp
  cli_test.cpp
  seeds_command_test.cpp
  doe/analysis_test.cpp
  doe/anova_test.cpp
  doe/calibration_test.cpp
  doe/design_test.cpp
  doe/distributions_test.cpp
  doe/doe_command_test.cpp
  doe/optimise_test.cpp
  doe/regression_test.cpp
  doe/response_table_test.cpp
  doe/robustness_test.cpp
  plots/doe_charts_test.cpp
  validation/paper_values_test.cpp
  validation/validation_report_test.cpp
  validation/validation_test.cpp
)
target_link_libraries(twin_tests PRIVATE seedtwin::twin GTest::gtest_main GTest::gmock seedtwin_warnings PkgConfig::CAIRO)
target_compile_definitions(twin_tests PRIVATE
  SEEDTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEEDTWIN_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SEEDTWIN_EXECUTABLE="$<TARGET_FILE:seedtwin>")
add_dependencies(twin_tests seedtwin)
# LSAN_OPTIONS reaches the tests and the seedtwin processes they start; it matters only in the
# sanitizer build (fontconfig's caches under cairo's text, see lsan_suppressions.txt).
gtest_discover_tests(twin_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt")


# Executables whose tests are all labelled slow or long (SEEDTWIN_BUILD_SLOW_TESTS; the
# sanitizer pass does not build them).
if(SEEDTWIN_BUILD_SLOW_TESTS)
  # `seedtwin sweep` under mpirun -n 1 and 2 against the serial sweep, when MPI is built in.
  # Label `slow` (six mpirun launches, 10-20 s): it also keeps them out of the sanitizer pass,
  # where Open MPI's allocations left at MPI_Finalize would be reported as leaks.
  if(SEEDTWIN_WITH_MPI AND MPIEXEC_EXECUTABLE)
    add_executable(twin_mpi_tests sweep/mpi_sweep_test.cpp)
    target_link_libraries(twin_mpi_tests PRIVATE GTest::gtest_main GTest::gmock seedtwin_warnings)
    target_compile_definitions(twin_mpi_tests PRIVATE
      SEEDTWIN_EXECUTABLE="$<TARGET_FILE:seedtwin>" SEEDTWIN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    add_dependencies(twin_mpi_tests seedtwin)
    gtest_discover_tests(twin_mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 300)
  endif()

  # The diagnosis on the twin: effects hidden in twin-made data must be found (a few minutes
  # per diagnosis on 2 cores at the screening fidelity), label `slow`.
  add_executable(twin_diagnose_tests diagnose/strip_diagnosis_test.cpp)
  target_link_libraries(twin_diagnose_tests PRIVATE seedtwin::twin GTest::gtest_main seedtwin_warnings)
  gtest_discover_tests(twin_diagnose_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 900)
  # A second hidden effect and the control on baseline data, kept out of CI's 20 minutes
  # (label long).
  add_executable(twin_diagnose_long_tests diagnose/strip_diagnosis_long_test.cpp)
  target_link_libraries(twin_diagnose_long_tests PRIVATE seedtwin::twin GTest::gtest_main
                                                         seedtwin_warnings)
  gtest_discover_tests(twin_diagnose_long_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long
                       TIMEOUT 900)
endif()

# The geometric metering wheel against the kinematic one (Bullet only, bare belt).
add_executable(twin_wheel_tests cell_wheel_ride_test.cpp)
target_link_libraries(twin_wheel_tests PRIVATE seedtwin::twin GTest::gtest_main seedtwin_warnings)
gtest_discover_tests(twin_wheel_tests DISCOVERY_TIMEOUT 60)

# Executables whose tests are all labelled slow or long (SEEDTWIN_BUILD_SLOW_TESTS; the
# sanitizer pass does not build them).
if(SEEDTWIN_BUILD_SLOW_TESTS)
  # The twin's acceptance tests on the EEPA soil bed. The straight-down drop (about 25 s) runs
  # in CI with label `slow`; the fully dynamic comparison bed and the 1-vs-2 thread soil rerun
  # take minutes each, carry label `long`, and run with `ctest --test-dir build -L long` (CI
  # leaves them out to stay under 20 minutes; README, Set-up). So does the throwing test on
  # both planes (five drops each on the rig's relief; 44 min on 2 shared cores), the
  # strip-width trend per variety (about an hour each on
  # 2 cores), the seed shape's direction on the grains (100 paired throws, about 2 hours) and
  # the active region against a fully dynamic window (100 paired throws, about 4 hours; hence
  # the 6-hour limit). The settled soil patch they share is built once, by a setup test.
  add_executable(twin_physics_tests strip_twin_test.cpp)
  add_executable(twin_physics_long_tests strip_twin_long_test.cpp strip_width_trend_test.cpp
                                         seed_shape_dem_test.cpp throwing_physics_test.cpp)
  foreach(physics_test twin_physics_tests twin_physics_long_tests)
    target_link_libraries(${physics_test} PRIVATE seedtwin::twin GTest::gtest_main seedtwin_warnings)
    target_compile_definitions(${physics_test} PRIVATE SEEDTWIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  endforeach()
  gtest_discover_tests(twin_physics_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS slow TIMEOUT 900 FIXTURES_REQUIRED twin_soil_patch)
  gtest_discover_tests(twin_physics_long_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS long TIMEOUT 21600 FIXTURES_REQUIRED twin_soil_patch)
  # Ctrl-C and SIGTERM during a DEM strip run (each about 10 s on the shared soil patch).
  add_executable(twin_interrupt_tests interrupt_test.cpp)
  target_link_libraries(twin_interrupt_tests PRIVATE GTest::gmock GTest::gtest_main seedtwin_warnings)
  target_compile_definitions(twin_interrupt_tests PRIVATE
    SEEDTWIN_EXECUTABLE="$<TARGET_FILE:seedtwin>" SEEDTWIN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(twin_interrupt_tests seedtwin)
  gtest_discover_tests(twin_interrupt_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS slow TIMEOUT 900 FIXTURES_REQUIRED twin_soil_patch)
  add_test(NAME twin_soil_patch_setup
    COMMAND seedtwin -q run --set seeds.max_count=1 --set seeds.variety=SN42 --set run.time_limit_s=0.01
            --cache ${PROJECT_BINARY_DIR}/test-soil-cache --out ${PROJECT_BINARY_DIR}/test-soil-patch-out)
  set_tests_properties(twin_soil_patch_setup PROPERTIES FIXTURES_SETUP twin_soil_patch LABELS slow TIMEOUT 900)

  # `seedtwin validate --quick` end to end (the twin on rigid soil, about 20 s) and one small
  # heap of `seedtwin run configs/piling_test.yaml` (about 35 CPU s): label slow.
  add_executable(twin_validate_tests validation/validate_command_test.cpp piling_command_test.cpp)
  target_link_libraries(twin_validate_tests PRIVATE GTest::gtest_main GTest::gmock yaml-cpp seedtwin_warnings)
  target_compile_definitions(twin_validate_tests PRIVATE
    SEEDTWIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEEDTWIN_EXECUTABLE="$<TARGET_FILE:seedtwin>")
  add_dependencies(twin_validate_tests seedtwin)
  gtest_discover_tests(twin_validate_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 600)
endif()
