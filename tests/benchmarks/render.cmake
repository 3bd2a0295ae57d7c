# The render benchmark (engine/render): headless EGL frames of the slip scene.
if(SLIP_RENDER_GL)
  add_executable(slip_bench_render slip_render_benchmark.cpp)
  target_link_libraries(slip_bench_render PRIVATE slip_render_world benchmark::benchmark slip_options)
endif()
