# A project of someone else's that reuses shoal's algorithm from an installed
# tree: find_package(shoal), link shoal::agent, nothing from shoal's sources.
cmake_minimum_required(VERSION 3.25)
project(shoal_consumer LANGUAGES CXX)
set(SHOAL_WANTED 0.1 CACHE STRING "the shoal version asked for")
find_package(shoal ${SHOAL_WANTED} REQUIRED)
add_executable(step_controller step_controller.cpp)
target_link_libraries(step_controller PRIVATE shoal::agent)
