# shoal-plot: re-render a run directory's pictures (trajectory SVG/PNG, replay.html).
# Needs the viz sources in shoal::observer (trajectory_svg, replay_html, run_reader);
# skipped, not broken, while the observer library does not list them yet.
get_target_property(_plot_observer shoal::observer ALIASED_TARGET)
get_target_property(_plot_observer_sources ${_plot_observer} SOURCES)
list(FILTER _plot_observer_sources INCLUDE REGEX "trajectory_svg\\.cpp$")
if(NOT _plot_observer_sources)
  message(STATUS "tools/plot skipped: shoal::observer has no src/trajectory_svg.cpp yet")
  return()
endif()

add_executable(shoal-plot main.cpp plot_command.cpp)
target_link_libraries(shoal-plot PRIVATE shoal::observer shoal::cli_support spdlog::spdlog)
shoal_warnings(shoal-plot)

# shoal-plot-fixture: a scripted run directory for the viz tests (no simulator needed).
add_library(shoal_plot_fixture STATIC synthetic_run.cpp)
target_include_directories(shoal_plot_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_plot_fixture PUBLIC shoal::observer PRIVATE nlohmann_json::nlohmann_json)
shoal_warnings(shoal_plot_fixture)
add_executable(shoal-plot-fixture fixture_main.cpp)
target_link_libraries(shoal-plot-fixture PRIVATE shoal_plot_fixture shoal::cli_support spdlog::spdlog)
shoal_warnings(shoal-plot-fixture)
