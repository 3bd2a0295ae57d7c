# Tactile frame cost (included from tests/benchmarks/CMakeLists.txt).
add_executable(slip_bench_tactile ${CMAKE_CURRENT_LIST_DIR}/tactile_frame_benchmark.cpp)
target_link_libraries(slip_bench_tactile PRIVATE slip_tactile benchmark::benchmark slip_options)
