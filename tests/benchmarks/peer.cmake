# The MuJoCo peer of the pinch pivot (included from tests/benchmarks/CMakeLists.txt): the model
# library, the side-by-side benchmark and its physics test (label peer).
# Debian's libmujoco-dev ships a CMake config whose target names /usr/include/libqhull_r, which the
# package does not install, so the header and library are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(slip_mujoco_peer STATIC
  ${CMAKE_CURRENT_LIST_DIR}/mujoco_pinch_pivot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/peer_pivot_runs.cpp)
target_include_directories(slip_mujoco_peer SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(slip_mujoco_peer PUBLIC slip_sim slip_core ${MUJOCO_LIBRARY} PRIVATE slip_options)
add_executable(slip_bench_peer ${CMAKE_CURRENT_LIST_DIR}/slip_bench_peer.cpp)
target_link_libraries(slip_bench_peer PRIVATE slip_mujoco_peer slip_scenario benchmark::benchmark
  nlohmann_json::nlohmann_json slip_options)
slip_add_test(slip_mujoco_peer_test peer
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/mujoco_pinch_pivot_test.cpp
  LIBS slip_mujoco_peer)
