# Tests of seedtwin::machines (one executable, mirroring machines/).
add_executable(machines_tests
  cell_wheel_test.cpp
  height_field_test.cpp
  metering_wheel_test.cpp
  guard_edge_roll_test.cpp
  rigid_world_test.cpp
  soil_tray_test.cpp
)
target_link_libraries(machines_tests PRIVATE seedtwin::machines GTest::gtest_main seedtwin_warnings)
gtest_discover_tests(machines_tests DISCOVERY_TIMEOUT 60)
