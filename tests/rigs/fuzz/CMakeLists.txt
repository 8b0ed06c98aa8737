# Fuzz targets: the agent controller driven by random SensorViews,
# the scenario loader and the parameters loader.
#  - shoal_fuzz_targets + shoal-fuzz-replay: any compiler; runs corpus files
#    and generated inputs (CI without clang).
#  - shoal-fuzz-{controller,scenario,params}: libFuzzer executables, only with
#    SHOAL_BUILD_FUZZERS=ON and clang; configure the whole build with
#    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link" so the
#    libraries are instrumented too (tests/integration/faults/fuzz_build.sh).
add_library(shoal_fuzz_targets STATIC
  byte_reader.cpp
  controller_target.cpp
  scenario_target.cpp
  targets.cpp)
target_include_directories(shoal_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_fuzz_targets PUBLIC shoal::agent shoal::world shoal::contract)
shoal_warnings(shoal_fuzz_targets)

add_executable(shoal-fuzz-replay replay_main.cpp)
target_link_libraries(shoal-fuzz-replay PRIVATE shoal_fuzz_targets shoal::cli_support)
shoal_warnings(shoal-fuzz-replay)

if(SHOAL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHOAL_BUILD_FUZZERS needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(name controller scenario params)
    add_executable(shoal-fuzz-${name} ${name}_fuzzer.cpp)
    target_link_libraries(shoal-fuzz-${name} PRIVATE shoal_fuzz_targets)
    target_compile_options(shoal-fuzz-${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(shoal-fuzz-${name} PRIVATE -fsanitize=fuzzer)
    shoal_warnings(shoal-fuzz-${name})
  endforeach()
endif()
