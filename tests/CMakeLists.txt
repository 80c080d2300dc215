# One GoogleTest executable per module, mirroring the source tree. Tests that take more
# than a few seconds carry the ctest label `slow` (left out of the sanitizer pass).
add_subdirectory(seeds)
add_subdirectory(soil)
add_subdirectory(machines)
add_subdirectory(twin)
add_subdirectory(bench)
