# shoal-study: seeded cases, batch runs (threads calling the in-process
# runner), the paper's tables and figures, report.md/.html.
# NLopt (Debian libnlopt-dev): the derivative-free optimiser of `calibrate`
find_package(NLopt REQUIRED CONFIG)
add_library(shoal_study_core STATIC
  case_generator.cpp
  case_validity.cpp
  layout_families.cpp
  run_row.cpp
  aggregate.cpp
  run_plan.cpp
  progress.cpp
  study_io.cpp
  run_executor.cpp
  run_command.cpp
  svg_chart.cpp
  report_document.cpp
  clearance_scenario.cpp
  alpha_analysis.cpp
  failure_anatomy.cpp
  paper_plan.cpp
  paper_report.cpp
  paper_command.cpp
  seed_sets.cpp
  generated_case.cpp
  generalize_report.cpp
  generalize_command.cpp
  calibration_space.cpp
  calibration_objective.cpp
  calibration_log.cpp
  calibration_search.cpp
  calibration_report.cpp
  calibrate_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/engine_fingerprint.cpp
)
target_include_directories(shoal_study_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# the fingerprint of the simulation engine, regenerated whenever one of its libraries is rebuilt
set(_engine_libs shoal_agent shoal_world shoal_observer shoal_sim_runner)
set(_engine_files "")
foreach(_lib ${_engine_libs})
  list(APPEND _engine_files "$<TARGET_FILE:${_lib}>")
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/engine_fingerprint.cpp
  COMMAND ${CMAKE_COMMAND} "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/engine_fingerprint.cpp" "-DLIBS=${_engine_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_fingerprint.cmake
  DEPENDS ${_engine_libs} ${CMAKE_CURRENT_SOURCE_DIR}/engine_fingerprint.cmake
  COMMENT "Fingerprinting the simulation engine for shoal-study"
  VERBATIM)
target_compile_features(shoal_study_core PUBLIC cxx_std_20)
target_link_libraries(shoal_study_core
  PUBLIC shoal::world shoal::agent shoal::observer shoal::sim_runner
  PRIVATE fmt::fmt spdlog::spdlog yaml-cpp nlohmann_json::nlohmann_json Threads::Threads NLopt::nlopt CLI11::CLI11)
shoal_warnings(shoal_study_core)

add_executable(shoal-study main.cpp)
target_link_libraries(shoal-study PRIVATE shoal_study_core shoal::cli_support fmt::fmt spdlog::spdlog)
shoal_warnings(shoal-study)
