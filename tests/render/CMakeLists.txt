# Camera maths, images, primitives and the null backend (no GL); the headless EGL pixel tests; the
# viewer under Xvfb (a window, N frames, a screenshot, a clean exit).
slip_add_test(slip_render_tests unit
  SOURCES camera_test.cpp image_test.cpp null_renderer_test.cpp render_primitives_test.cpp
  LIBS slip_render PkgConfig::STB)
if(SLIP_RENDER_GL)
  slip_add_test(slip_render_gl_tests sim
    SOURCES headless_renderer_test.cpp world_render_adapter_test.cpp
    LIBS slip_render_world slip_scenario PkgConfig::STB)
endif()
