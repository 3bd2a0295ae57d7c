# slip_render: the renderer-neutral scene, the orbit camera, images (PNG, strips, labels), the null
# backend and, with SLIP_RENDER_GL, the OpenGL 3.3 core backend with EGL (headless) and GLFW (window)
# contexts. GL, EGL and GLFW types stay in internal/ and the .cpp files.
option(SLIP_RENDER_GL "Build the OpenGL backends (EGL headless, GLFW window) and the viewer" ON)
add_library(slip_render
  camera.cpp
  frame_recorder.cpp
  headless_renderer.cpp
  image.cpp
  null_renderer.cpp
  render_primitives.cpp
  video_encoder.cpp
)
target_link_libraries(slip_render PUBLIC slip_core Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::STB)
if(SLIP_RENDER_GL)
  target_sources(slip_render PRIVATE egl_context.cpp gl_renderer.cpp glfw_window.cpp)
  target_link_libraries(slip_render PRIVATE PkgConfig::EPOXY PkgConfig::GLFW)
  target_compile_definitions(slip_render PRIVATE SLIP_RENDER_GL)
endif()

# slip_render_world: the adapter from a simulated World to draw items (the one part that sees engine/sim).
add_library(slip_render_world rig_camera.cpp world_render_adapter.cpp)
target_link_libraries(slip_render_world PUBLIC slip_render slip_sim)

# slip_scene_player: a scene stepped tick by tick for `slipsim render` and the viewer (experiments
# with the built-in controllers, slip scenes as experiments, plain physics scenes).
add_library(slip_scene_player scene_player.cpp)
target_link_libraries(slip_scene_player PUBLIC slip_render_world slip_scenario slip_controllers)

if(SLIP_RENDER_GL)
  add_subdirectory(viewer)
endif()
