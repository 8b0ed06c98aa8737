add_library(shoal_sim_runner STATIC sim_runner.cpp)
add_library(shoal::sim_runner ALIAS shoal_sim_runner)
target_include_directories(shoal_sim_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_sim_runner PUBLIC shoal::agent shoal::world shoal::observer PRIVATE fmt::fmt)
shoal_warnings(shoal_sim_runner)

add_executable(shoal-sim main.cpp)
target_link_libraries(shoal-sim PRIVATE shoal::sim_runner shoal::cli_support spdlog::spdlog)
shoal_warnings(shoal-sim)
