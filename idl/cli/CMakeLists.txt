# shoal::cli_support: the command-line conventions shared by every executable
# (a bad command line prints what is wrong and a usage line, exit code 2;
# --version prints the name and shoal::version); the
# DDS programs get it through shoal::dds_runtime (common_options.hpp).
add_library(shoal_cli_support INTERFACE)
add_library(shoal::cli_support ALIAS shoal_cli_support)
target_include_directories(shoal_cli_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shoal_cli_support INTERFACE shoal::contract shoal::version CLI11::CLI11)
target_compile_features(shoal_cli_support INTERFACE cxx_std_20)
