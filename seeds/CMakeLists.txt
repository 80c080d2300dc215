# seedtwin::seeds: soybean varieties, multi-sphere seed models, mass properties, sampling.
# Free of Bullet and YAML.
add_library(seedtwin_seeds STATIC
  ellipsoid.cpp
  mass_properties.cpp
  mean_model_cache.cpp
  orientation.cpp
  random.cpp
  seed_lot.cpp
  seed_models.cpp
  sphere_body.cpp
  variety.cpp
)
add_library(seedtwin::seeds ALIAS seedtwin_seeds)
target_include_directories(seedtwin_seeds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seedtwin_seeds PUBLIC Eigen3::Eigen PRIVATE seedtwin_warnings)
