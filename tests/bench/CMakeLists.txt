# The bench/ scripts that compute figures (not the benchmarks themselves, which never run as
# tests): bench/ensemble_stats against hand-worked numbers and the committed ensemble.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME bench_ensemble_stats
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ensemble_stats_test.py)
set_tests_properties(bench_ensemble_stats PROPERTIES
  ENVIRONMENT "SEEDTWIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
