# shoal::world — the truth: scenarios, kinematics, obstacles, sensing, events.
add_library(shoal_world
  src/scenario_loader.cpp
  src/random_placement.cpp
  src/spatial_grid.cpp
  src/threat_placement.cpp
  src/world.cpp
  src/shape.cpp
)
add_library(shoal::world ALIAS shoal_world)
target_include_directories(shoal_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(shoal_world PUBLIC cxx_std_20)
target_link_libraries(shoal_world PUBLIC shoal::contract PRIVATE shoal::cli_support yaml-cpp fmt::fmt)
shoal_warnings(shoal_world)

if(SHOAL_BUILD_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
