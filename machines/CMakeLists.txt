# seedtwin::machines: bench components (metering wheel, seedbed belt, soil tray) on Bullet.
# The only module that sees Bullet; no bt* type leaves its public headers.
add_library(seedtwin_machines STATIC
  belt_motion.cpp
  height_field.cpp
  loading_box.cpp
  cell_wheel.cpp
  metering_wheel.cpp
  guard_edge_roll.cpp
  rigid_world.cpp
  soil_tray.cpp
  throwing_rig.cpp
)
add_library(seedtwin::machines ALIAS seedtwin_machines)
target_include_directories(seedtwin_machines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seedtwin_machines
  PUBLIC seedtwin::seeds seedtwin::soil Eigen3::Eigen
  PRIVATE seedtwin::bullet seedtwin_warnings)
# Bullet is private to this library, but its double-precision switch must reach anything that
# might include a Bullet header through it.
target_compile_definitions(seedtwin_machines PUBLIC BT_USE_DOUBLE_PRECISION)
