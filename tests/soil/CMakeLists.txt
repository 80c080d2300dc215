# Tests of seedtwin::soil (one executable, mirroring soil/).
add_executable(soil_tests
  contact/eepa_test.cpp
  contact/elastic_pair_test.cpp
  contact/hertz_mindlin_test.cpp
  contact/restitution_damping_test.cpp
  contact/tangential_spring_test.cpp
  bed/bed_file_test.cpp
  bed/clump_test.cpp
  bed/neighbour_search_test.cpp
  bed/soil_bed_external_test.cpp
  bed/soil_bed_settings_test.cpp
  bed/soil_bed_test.cpp
  bed/time_step_test.cpp
)
target_link_libraries(soil_tests PRIVATE seedtwin::soil GTest::gtest_main seedtwin_warnings)
# Where tests write the curves they produce (e.g. the EEPA loop CSV).
target_compile_definitions(soil_tests PRIVATE SEEDTWIN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(soil_tests DISCOVERY_TIMEOUT 60)

if(SEEDTWIN_BUILD_SLOW_TESTS)
  # Settle-based bed tests (seconds each): label `slow`, left out of the sanitizer pass.
  add_executable(soil_slow_tests
    bed/bed_builder_test.cpp
  )
  target_link_libraries(soil_slow_tests PRIVATE seedtwin::soil GTest::gtest_main seedtwin_warnings)
  gtest_discover_tests(soil_slow_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
endif()
