# Files embedded into the observer library at build time (included from
# observer/CMakeLists.txt). Defines shoal::observer_assets, a static library
# whose generated header <shoal/observer/generated/replay_template.hpp> gives
# std::string_view shoal::observer::assets::replay_template().
# Link it PRIVATE into the observer library.
set(_shoal_assets_dir ${CMAKE_CURRENT_LIST_DIR})
set(_shoal_assets_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_shoal_assets_hpp ${_shoal_assets_out}/shoal/observer/generated/replay_template.hpp)
set(_shoal_assets_cpp ${_shoal_assets_out}/replay_template.cpp)

add_custom_command(
  OUTPUT ${_shoal_assets_hpp} ${_shoal_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_shoal_assets_out}/shoal/observer/generated
  COMMAND ${CMAKE_COMMAND}
          -DINPUT=${_shoal_assets_dir}/replay_template.html
          -DOUTPUT_HPP=${_shoal_assets_hpp}
          -DOUTPUT_CPP=${_shoal_assets_cpp}
          -DNAME=replay_template
          -P ${_shoal_assets_dir}/embed_file.cmake
  DEPENDS ${_shoal_assets_dir}/replay_template.html ${_shoal_assets_dir}/embed_file.cmake
  COMMENT "Embedding observer/assets/replay_template.html"
  VERBATIM)

add_library(shoal_observer_assets STATIC ${_shoal_assets_cpp} ${_shoal_assets_hpp})
add_library(shoal::observer_assets ALIAS shoal_observer_assets)
target_include_directories(shoal_observer_assets PUBLIC ${_shoal_assets_out})
target_compile_features(shoal_observer_assets PUBLIC cxx_std_20)
set_target_properties(shoal_observer_assets PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The shoal_msgs ROS 2 interface definitions (ros2/shoal_msgs/msg), joined and
# embedded: <shoal/observer/generated/shoal_msgs.hpp> gives
# shoal::observer::assets::shoal_msgs(), the MCAP recordings' ros2msg schemas.
set(_shoal_msg_dir ${PROJECT_SOURCE_DIR}/ros2/shoal_msgs/msg)
file(GLOB _shoal_msg_files CONFIGURE_DEPENDS ${_shoal_msg_dir}/*.msg)
set(_shoal_msgs_txt ${_shoal_assets_out}/shoal_msgs.txt)
set(_shoal_msgs_hpp ${_shoal_assets_out}/shoal/observer/generated/shoal_msgs.hpp)
set(_shoal_msgs_cpp ${_shoal_assets_out}/shoal_msgs.cpp)
add_custom_command(
  OUTPUT ${_shoal_msgs_hpp} ${_shoal_msgs_cpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_shoal_assets_out}/shoal/observer/generated
  COMMAND ${CMAKE_COMMAND} -DMSG_DIR=${_shoal_msg_dir} -DOUTPUT=${_shoal_msgs_txt}
          -P ${_shoal_assets_dir}/concat_msgs.cmake
  COMMAND ${CMAKE_COMMAND}
          -DINPUT=${_shoal_msgs_txt}
          -DOUTPUT_HPP=${_shoal_msgs_hpp}
          -DOUTPUT_CPP=${_shoal_msgs_cpp}
          -DNAME=shoal_msgs
          -P ${_shoal_assets_dir}/embed_file.cmake
  DEPENDS ${_shoal_msg_files} ${_shoal_assets_dir}/concat_msgs.cmake ${_shoal_assets_dir}/embed_file.cmake
  COMMENT "Embedding the shoal_msgs interface definitions"
  VERBATIM)
target_sources(shoal_observer_assets PRIVATE ${_shoal_msgs_cpp} ${_shoal_msgs_hpp})
