# The version every executable prints (--version): the project version from
# project(shoal VERSION ...) and, when the source is a git tree, `git describe`.
# Both go into one generated source file of the small library shoal::version
# (cmake/ShoalVersionFile.cmake), written at configure time and refreshed
# before every build: a new commit or tag recompiles that one file and
# relinks the programs, never more; an unchanged describe touches nothing.
find_package(Git QUIET)
set(SHOAL_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(SHOAL_PROJECT_VERSION ${PROJECT_VERSION})
set(SHOAL_VERSION_TEMPLATE ${CMAKE_CURRENT_LIST_DIR}/version.cpp.in)
set(SHOAL_VERSION_OUT ${PROJECT_BINARY_DIR}/generated/version.cpp)
include(${CMAKE_CURRENT_LIST_DIR}/ShoalVersionFile.cmake)
message(STATUS "shoal ${PROJECT_VERSION}, git describe: ${SHOAL_GIT_DESCRIBE}")

add_custom_target(shoal_version_file
  COMMAND ${CMAKE_COMMAND} "-DSHOAL_SOURCE_DIR=${SHOAL_SOURCE_DIR}" "-DSHOAL_PROJECT_VERSION=${PROJECT_VERSION}"
          "-DSHOAL_VERSION_TEMPLATE=${SHOAL_VERSION_TEMPLATE}" "-DSHOAL_VERSION_OUT=${SHOAL_VERSION_OUT}"
          "-DGIT_EXECUTABLE=${GIT_EXECUTABLE}" -P ${CMAKE_CURRENT_LIST_DIR}/ShoalVersionFile.cmake
  BYPRODUCTS ${SHOAL_VERSION_OUT}
  COMMENT "Checking git describe for --version"
  VERBATIM)
add_library(shoal_version STATIC ${SHOAL_VERSION_OUT})
add_dependencies(shoal_version shoal_version_file)
add_library(shoal::version ALIAS shoal_version)
target_include_directories(shoal_version PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/idl/cli/include>)
target_compile_features(shoal_version PUBLIC cxx_std_20)
set_target_properties(shoal_version PROPERTIES POSITION_INDEPENDENT_CODE ON)
