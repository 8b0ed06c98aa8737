# shoal::agent — the algorithm (BINN, modes, hierarchy, forces, self-adaptive
# rule, baseline controllers). No transport code: only std, Eigen, yaml-cpp.
add_library(shoal_agent
  src/shunting_grid.cpp
  src/neural_map.cpp
  src/command_neuron.cpp
  src/mode_machine.cpp
  src/hierarchy.cpp
  src/adaptive_ratio.cpp
  src/threat_memory.cpp
  src/binn_controller.cpp
  src/mode_observer.cpp
  src/follower_memory.cpp
  src/escape_trail.cpp
  src/map_inputs.cpp
  src/safe_ground.cpp
  src/speed_law.cpp
  src/controller.cpp
  src/param_registry.cpp
  src/params_io.cpp
  src/param_overrides.cpp
  src/params_docs.cpp
  src/world_agreement.cpp
  src/baseline_params.cpp
  src/neighbour_motion.cpp
  src/novak_controller.cpp
  src/berlinger_controller.cpp
)
add_library(shoal::agent ALIAS shoal_agent)
target_include_directories(shoal_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(shoal_agent PUBLIC cxx_std_20)
target_link_libraries(shoal_agent
  PUBLIC shoal::contract Eigen3::Eigen
  PRIVATE yaml-cpp OpenSSL::Crypto fmt::fmt)
shoal_warnings(shoal_agent)

if(SHOAL_BUILD_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
