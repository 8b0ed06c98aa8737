# The version every executable prints (--version): the project version from
# project(shoal VERSION ...) and, when the source is a git tree, `git describe`.
# Both are fixed at configure time into one generated source file of the small
# library shoal::version, so a new commit recompiles one file (after a
# re-configure), never every program.
set(SHOAL_GIT_DESCRIBE "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(
    COMMAND ${GIT_EXECUTABLE} describe --tags --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE SHOAL_GIT_DESCRIBE
    OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET)
endif()
message(STATUS "shoal ${PROJECT_VERSION}, git describe: ${SHOAL_GIT_DESCRIBE}")

# configure_file rewrites the file only when its text changes.
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.cpp.in ${PROJECT_BINARY_DIR}/generated/version.cpp @ONLY)
add_library(shoal_version STATIC ${PROJECT_BINARY_DIR}/generated/version.cpp)
add_library(shoal::version ALIAS shoal_version)
target_include_directories(shoal_version PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/idl/cli/include>)
target_compile_features(shoal_version PUBLIC cxx_std_20)
set_target_properties(shoal_version PROPERTIES POSITION_INDEPENDENT_CODE ON)
