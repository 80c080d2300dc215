# seedtwin::soil: EEPA and Hertz-Mindlin contact laws and the DEM soil bed.
# Free of Bullet and YAML.
add_library(seedtwin_soil STATIC
  contact/contact.h
  contact/eepa.cpp
  contact/eepa.h
  contact/eepa_parameters.cpp
  contact/eepa_parameters.h
  contact/elastic_pair.cpp
  contact/elastic_pair.h
  contact/hertz_mindlin.cpp
  contact/hertz_mindlin.h
  contact/parameter_check.h
  contact/power_law.h
  contact/restitution_damping.cpp
  contact/restitution_damping.h
  contact/tangential_spring.h
  contact/vector_clones.h
  bed/bed_builder.cpp
  bed/bed_builder.h
  bed/bed_contact_law.h
  bed/bed_file.cpp
  bed/bed_file.h
  bed/bed_rebuild.cpp
  bed/bed_state.h
  bed/clump.cpp
  bed/clump.h
  bed/external_forces.cpp
  bed/fnv_hash.h
  bed/integration.cpp
  bed/neighbour_search.cpp
  bed/neighbour_search.h
  bed/pair_forces.cpp
  bed/pair_histories.h
  bed/soil_bed.cpp
  bed/soil_bed.h
  bed/soil_bed_helpers.h
  bed/soil_bed_impl.h
  bed/soil_bed_settings.cpp
  bed/soil_bed_settings.h
  bed/time_step.cpp
  bed/time_step.h
)
add_library(seedtwin::soil ALIAS seedtwin_soil)
target_include_directories(seedtwin_soil PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seedtwin_soil PUBLIC Eigen3::Eigen PRIVATE seedtwin_warnings)
# The soil bed's force loop runs on OpenMP threads (the count is passed in per call).
find_package(OpenMP REQUIRED)
target_link_libraries(seedtwin_soil PRIVATE OpenMP::OpenMP_CXX)
# The force loop's batched stages (contact kinematics, Hertz-Mindlin) are vector loops: the
# compiler may vectorise sqrt and division only when they need not set errno or raise a trap
# in lanes whose result is discarded. Neither flag changes a single result (IEEE operations
# round the same; seedtwin never reads errno or the floating-point exception flags), and
# neither allows reassociation, so results stay bit for bit equal across machines and
# thread counts.
target_compile_options(seedtwin_soil PRIVATE -fno-math-errno -fno-trapping-math)
# One object per source even in a unity build (scripts/bootstrap): the force and integration
# loops are compiled exactly as they were benchmarked (docs/soil.md), not inside a batch whose
# other functions share the compiler's inlining budget.
set_target_properties(seedtwin_soil PROPERTIES UNITY_BUILD OFF)
