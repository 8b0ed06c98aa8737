add_executable(shoal-binn main.cpp landscape_svg.cpp)
target_link_libraries(shoal-binn PRIVATE shoal::agent shoal::cli_support yaml-cpp fmt::fmt)
shoal_warnings(shoal-binn)
