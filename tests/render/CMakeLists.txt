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
slip_add_test(slip_scene_player_tests scene SOURCES scene_player_test.cpp LIBS slip_scene_player)
if(SLIP_RENDER_GL)
  # the CLI end to end: `slipsim render` (EGL) and `slipsim view` under Xvfb
  add_test(NAME slipsim_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_command_test.sh
    $<TARGET_FILE:slipsim> ${CMAKE_SOURCE_DIR})
  add_test(NAME slipsim_view COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_command_test.sh
    $<TARGET_FILE:slipsim> ${CMAKE_SOURCE_DIR})
  set_tests_properties(slipsim_render slipsim_view PROPERTIES LABELS scene TIMEOUT 240)
endif()
if(SLIP_RENDER_GL)
  slip_add_test(slip_viewer_tests scene SOURCES viewer/viewer_test.cpp LIBS slip_viewer PkgConfig::GLFW)
endif()
