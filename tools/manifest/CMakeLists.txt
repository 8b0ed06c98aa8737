# shoal-manifest: the swarm manifest of a run across hosts (deploy/hosts/):
# its checks (shoal_swarm_manifest, unit-tested) and the program that prints
# one host's share for launch-host.sh --manifest.
add_library(shoal_swarm_manifest STATIC swarm_manifest.cpp)
target_include_directories(shoal_swarm_manifest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_swarm_manifest PUBLIC shoal::contract PRIVATE yaml-cpp fmt::fmt)
target_compile_features(shoal_swarm_manifest PUBLIC cxx_std_20)
shoal_warnings(shoal_swarm_manifest)

add_executable(shoal-manifest main.cpp)
target_link_libraries(shoal-manifest PRIVATE shoal_swarm_manifest shoal::world shoal::cli_support fmt::fmt)
shoal_warnings(shoal-manifest)
