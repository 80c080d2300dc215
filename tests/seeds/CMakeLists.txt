# Tests of seedtwin::seeds (one executable, mirroring seeds/).
add_executable(seeds_tests
  ellipsoid_test.cpp
  mass_properties_test.cpp
  mean_model_cache_test.cpp
  orientation_test.cpp
  random_test.cpp
  seed_lot_test.cpp
  seed_models_test.cpp
  variety_test.cpp
)
target_link_libraries(seeds_tests PRIVATE seedtwin::seeds GTest::gtest_main seedtwin_warnings)
gtest_discover_tests(seeds_tests DISCOVERY_TIMEOUT 60)
