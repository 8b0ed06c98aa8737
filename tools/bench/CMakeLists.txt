# Benchmarks (deploy/bench.sh runs them and prints the table).
#   shoal-bench-binn     BINN kernel vs the scalar reference loop (Google Benchmark)
#   shoal-bench-sizes    mean serialized sample sizes of a run (for the bare DDS harness)
if(NOT SHOAL_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)

# The reference must stay scalar: no auto-vectorisation in its file.
add_library(shoal_bench_scalar_shunting STATIC scalar_shunting.cpp)
target_include_directories(shoal_bench_scalar_shunting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_bench_scalar_shunting PUBLIC shoal::agent)
set_source_files_properties(scalar_shunting.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize;-fno-tree-slp-vectorize")
shoal_warnings(shoal_bench_scalar_shunting)

# The division ceiling: divide_vector uses the kernel's clones, divide_scalar none.
add_library(shoal_bench_division_floor STATIC division_floor.cpp)
target_include_directories(shoal_bench_division_floor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
shoal_warnings(shoal_bench_division_floor)

add_executable(shoal-bench-binn binn_kernel_bench.cpp)
target_link_libraries(shoal-bench-binn PRIVATE shoal_bench_scalar_shunting shoal_bench_division_floor shoal::agent
                                               shoal::version benchmark::benchmark)
shoal_warnings(shoal-bench-binn)

if(SHOAL_BUILD_DDS)
  add_executable(shoal-bench-sizes wire_sizes.cpp)
  target_link_libraries(shoal-bench-sizes PRIVATE shoal::agent shoal::world shoal::contract_wire shoal::cli_support)
  shoal_warnings(shoal-bench-sizes)
endif()

# The controllers' CPU per robot-step, replayed from a run's views (no transport).
add_executable(shoal-bench-controller controller_replay.cpp)
target_link_libraries(shoal-bench-controller PRIVATE shoal::agent shoal::world shoal::cli_support)
shoal_warnings(shoal-bench-controller)
