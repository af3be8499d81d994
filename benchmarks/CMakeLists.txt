# Benchmarks (configured with -DMESHFRAC_BENCHMARKS=ON; not part of ctest).
# The explicit-throughput benchmark is a script around the meshfrac
# executable (explicit_throughput/run.sh); the EFG shape-function benchmark
# is a program of its own.
add_executable(meshfrac-benchmark-efg-shape-functions
  ${CMAKE_CURRENT_SOURCE_DIR}/efg_shape_functions/efg_shape_functions.cc)
target_link_libraries(meshfrac-benchmark-efg-shape-functions meshfrac_library)
deal_ii_setup_target(meshfrac-benchmark-efg-shape-functions)
