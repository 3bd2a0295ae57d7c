# DPM inference latency (deterministic prediction, 500-pass MC belief, naive LibTorch).
add_executable(slip_bench_dpm ${CMAKE_CURRENT_LIST_DIR}/slip_bench_dpm.cpp)
target_link_libraries(slip_bench_dpm PRIVATE slip_dpm_training benchmark::benchmark slip_options)
