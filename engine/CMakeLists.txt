add_subdirectory(core)
add_subdirectory(tactile)
add_subdirectory(sim)
add_subdirectory(scenario)
