# shoal::observer — run directory, metrics, pictures. Reads only ground truth.
include(${CMAKE_CURRENT_SOURCE_DIR}/assets/assets.cmake)  # shoal::observer_assets: the embedded replay template
add_library(shoal_observer
  src/metrics.cpp
  src/summary_text.cpp
  src/sensing_groups.cpp
  src/run_writer.cpp
  src/pictures.cpp
  src/trajectory_svg.cpp
  src/replay_html.cpp
  src/run_reader.cpp
  src/cdr_writer.cpp
  src/mcap_writer.cpp
  src/shoal_msgs.cpp
  src/run_mcap.cpp
)
add_library(shoal::observer ALIAS shoal_observer)
target_include_directories(shoal_observer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(shoal_observer PUBLIC cxx_std_20)
target_compile_definitions(shoal_observer PRIVATE SHOAL_VERSION="${SHOAL_VERSION_STRING}")
target_link_libraries(shoal_observer PUBLIC shoal::contract PRIVATE shoal::world nlohmann_json::nlohmann_json fmt::fmt shoal::observer_assets)
shoal_warnings(shoal_observer)

if(SHOAL_BUILD_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
