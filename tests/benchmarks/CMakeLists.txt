# Google Benchmark programs, run by `tools/run bench` (never by ctest).
add_executable(slip_bench_world world_step_benchmark.cpp)
target_link_libraries(slip_bench_world PRIVATE slip_scenario benchmark::benchmark slip_options)
include(${CMAKE_CURRENT_SOURCE_DIR}/tactile.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/dpm.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
add_executable(slip_bench_slip_rig slip_rig_benchmark.cpp)
target_link_libraries(slip_bench_slip_rig PRIVATE slip_scenario benchmark::benchmark slip_options)
include(${CMAKE_CURRENT_SOURCE_DIR}/peer.cmake)
